"""Model cards: every shipped model still earns its card; the card round trip on a tiny model."""

import json
import subprocess
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import yaml

from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.evaluation.model_card import (
    EvaluationSummary,
    ModelCard,
    ShipSettings,
    cast_policy_file,
    check_card,
    evaluate_model,
    format_card,
    load_card,
    max_action_error,
    result_differences,
    ship_model,
    shipped_cards,
    summarize,
)
from ros_jackal_ext.evaluation.statistics import wilson_interval
from ros_jackal_ext.paths import models_dir, package_root, resolve_model

SHIPPED = shipped_cards()


@pytest.mark.parametrize("card_file", SHIPPED, ids=lambda p: p.stem)
def test_shipped_card_is_valid_and_names_its_weights(card_file):
    card = load_card(card_file)  # schema, consistency and the weights' SHA-256
    assert (package_root() / card.evaluation.paths).is_file()
    assert (package_root() / card.training.config).is_file()


HEADLINE = {"extended_fast", "non_extended_fast", "extended_dr", "dynamic", "barn"}
"""The models the README and the launch files name: CI re-evaluates their cards every run; the
other seeds' and ablations' cards (6-11 s each, two minutes in all) run with ``-m long``."""


@pytest.mark.slow  # one evaluate per shipped model (seconds per task; 10-path sets keep it short)
@pytest.mark.parametrize("card_file", [
    card if card.stem in HEADLINE else pytest.param(card, marks=pytest.mark.long)
    for card in SHIPPED], ids=lambda p: p.stem)
def test_shipped_model_matches_its_card(card_file, tmp_path):
    card = load_card(card_file)
    ev = card.evaluation
    paths = package_root() / ev.paths
    rows = evaluate_model(card_file.with_name(card.weights), paths, ev.preset, ev.planner,
                          out=tmp_path)
    assert check_card(card, summarize(rows, paths, ev.preset, ev.planner)) == []


def test_every_shipped_weights_file_has_a_card():
    weights = sorted(p.stem for p in models_dir().glob("*.safetensors")) if models_dir().is_dir() \
        else []
    assert weights == sorted(p.stem for p in SHIPPED)


PATHS = """world: world_0
clearance: 0.333
paths:
  - name: near
    start: [-3.0, -5.0, 0.0]
    goal: [-1.5, -5.0]
    optimal_distance: 1.5
  - name: far
    start: [5.172, -1.731, -0.129]
    goal: [1.730, 5.681]
    optimal_distance: 8.172
"""


@pytest.fixture(scope="module")
def run_logdir(tiny_policy, tmp_path_factory):
    """A finished run's logdir as the learner leaves it (actor, progress, one checkpoint)."""
    logdir = tmp_path_factory.mktemp("run") / "logs"
    (logdir / "checkpoints" / "ckpt_0000012288").mkdir(parents=True)
    (logdir / "policy.safetensors").write_bytes(tiny_policy.read_bytes())
    (logdir / "progress.json").write_text(json.dumps(
        {"phase": "finished", "env_steps": 12288, "success": 0.25, "collision": 0.5,
         "wall_s": 70.0, "thresholds": {"0.5": None, "0.2": {"env_steps": 8192, "wall_s": 40.5}}}))
    (logdir / "checkpoints" / "ckpt_0000012288" / "state.json").write_text(json.dumps(
        {"checkpoint_version": 1, "learner": {"env_steps": 12288, "wall_s": 61.34}}))
    paths = logdir.parent / "tiny_paths.yaml"
    paths.write_text(PATHS)
    return logdir, paths


@pytest.mark.slow  # over 9 s on 2 cores: the slow tier
def test_card_round_trip_on_a_tiny_model(run_logdir, tmp_path):
    logdir, paths = run_logdir
    settings = ShipSettings(logdir, package_root() / "configs/td3_smoke.yaml", "tiny", paths,
                            dtype="fp16", commit="abc123", out_dir=tmp_path,
                            description="random actor (test)")
    card, card_file = ship_model(settings)
    assert card_file == tmp_path / "tiny.yaml"
    weights = tmp_path / "tiny.safetensors"
    assert weights.stat().st_size < (logdir / "policy.safetensors").stat().st_size * 0.6
    loaded = load_card(card_file)
    assert loaded == card
    assert (loaded.training.env_steps, loaded.training.wall_time_s) == (12288, 61.3)
    assert (loaded.training.success, loaded.training.collision) == (0.25, 0.5)
    assert loaded.training.thresholds == {"0.5": None, "0.2": {"env_steps": 8192, "wall_s": 40.5}}
    from ros_jackal_ext.training.config import load_run_config  # no buffer/config.yaml here

    assert loaded.training.seed == load_run_config(package_root() / "configs/td3_smoke.yaml").seed
    assert loaded.training.commit == "abc123"
    assert loaded.training.config == "configs/td3_smoke.yaml"
    ev = loaded.evaluation
    assert ev.n_tasks == 2
    assert ev.paths == str(paths)
    # the card test's check: a fresh evaluation of the shipped file agrees, a changed one does not
    fresh = summarize(evaluate_model(weights, paths, ev.preset, ev.planner), paths, ev.preset,
                      ev.planner)
    assert check_card(loaded, fresh) == []
    stale = type(fresh)(**{**fresh.__dict__, "mean_score": fresh.mean_score + 1.0})
    assert ev.cpu == fresh.cpu != ""  # same machine: exact
    assert check_card(loaded, stale) == [f"evaluation.mean_score: card {ev.mean_score}, now "
                                         f"{stale.mean_score} (tolerance 0.015)"]
    with pytest.raises(ConfigError, match=r"tiny\.yaml: --name: refusing to overwrite|"
                                          r"tiny\.safetensors: --name: refusing to overwrite"):
        ship_model(settings)


def test_fp16_and_bf16_actors_act_like_fp32(tiny_policy, tmp_path):
    for dtype, tol in (("fp16", 5e-3), ("bf16", 3e-2)):
        stored = tmp_path / f"{dtype}.safetensors"
        cast_policy_file(tiny_policy, stored, dtype, 0.2)
        error = max_action_error(tiny_policy, stored)
        assert 0.0 < error <= tol, dtype
    cast_policy_file(tiny_policy, tmp_path / "fp32.safetensors", "fp32", 0.2)
    assert max_action_error(tiny_policy, tmp_path / "fp32.safetensors") == 0.0


def test_result_differences_name_the_task_and_column():
    a = [{"path": "p1", "success": "yes", "score": "100.00", "collisions": "0"}]
    b = [{"path": "p1", "success": "yes", "score": "99.00", "collisions": "0"}]
    assert result_differences(a, b) == ["p1: score 100.00 (fp32) vs 99.00"]
    assert result_differences(a, a) == []


def test_card_errors_name_the_file_and_field(run_logdir, tmp_path):
    logdir, paths = run_logdir
    card, card_file = ship_model(ShipSettings(
        logdir, package_root() / "configs/td3_smoke.yaml", "tiny", paths, dtype="fp32",
        commit="abc", out_dir=tmp_path))
    data = yaml.safe_load(card_file.read_text())
    bad = tmp_path / "tiny.yaml"
    data["evaluation"]["successes"] = data["evaluation"]["n_tasks"] + 1
    bad.write_text(yaml.safe_dump(data))
    with pytest.raises(ConfigError, match=r"tiny\.yaml: evaluation\.successes: expected at most"):
        load_card(bad)
    data = yaml.safe_load(format_card(card))
    data["evaluation"]["succes"] = 0.5
    bad.write_text(yaml.safe_dump(data))
    with pytest.raises(ConfigError, match=r"evaluation\.succes: unknown key \(did you mean"):
        load_card(bad)
    (tmp_path / "tiny.safetensors").write_bytes(b"changed")
    bad.write_text(format_card(card))
    with pytest.raises(ConfigError, match=r"tiny\.yaml: sha256: expected the SHA-256"):
        load_card(bad)


def test_missing_progress_is_named(tiny_policy, tmp_path):
    (tmp_path / "policy.safetensors").write_bytes(tiny_policy.read_bytes())
    with pytest.raises(ConfigError, match=r"progress\.json: file not found"):
        ship_model(ShipSettings(tmp_path, package_root() / "configs/td3_smoke.yaml", "x",
                                tmp_path / "p.yaml", out_dir=tmp_path / "m"))


def test_model_names_resolve_to_models_dir(tmp_path, monkeypatch):
    from ros_jackal_ext import paths as paths_module

    root = tmp_path / "pkg"
    (root / "models").mkdir(parents=True)
    (root / "models" / "extended.safetensors").write_bytes(b"")
    monkeypatch.setattr(paths_module, "package_root", lambda: root)
    assert resolve_model("extended") == root / "models" / "extended.safetensors"
    assert resolve_model("runs/x/policy.safetensors") == Path("runs/x/policy.safetensors")
    assert resolve_model("actor.safetensors") == Path("actor.safetensors")
    with pytest.raises(ConfigError, match=r"models: model: expected a shipped model name "
                                          r"\(extended\) or a path.*got 'extendd'"):
        resolve_model("extendd")


def test_load_policy_accepts_a_model_name(tiny_policy, tmp_path, monkeypatch):
    from ros_jackal_ext import paths as paths_module
    from ros_jackal_ext.rl_algos.serialize import load_policy

    (tmp_path / "models").mkdir()
    (tmp_path / "models" / "tiny.safetensors").write_bytes(tiny_policy.read_bytes())
    monkeypatch.setattr(paths_module, "package_root", lambda: tmp_path)
    obs = np.zeros(724, dtype=np.float32)
    assert np.array_equal(load_policy("tiny")(obs), load_policy(tiny_policy)(obs))


DEVEL_SETUP = package_root() / "catkin_ws/devel/setup.bash"


@pytest.mark.skipif(not DEVEL_SETUP.is_file(), reason="catkin workspace not built")
@pytest.mark.parametrize(("launch", "model", "expected"), [
    ("policy.launch", None, "/models/extended_fast.safetensors"),
    ("bringup.launch", None, "/models/extended_fast.safetensors"),
    ("policy.launch", "non_extended", "/models/non_extended.safetensors"),
    ("policy.launch", "runs/x/policy.safetensors", "runs/x/policy.safetensors"),
])
def test_launch_files_turn_a_model_name_into_models_path(launch, model, expected):
    arg = f" model:={model}" if model else ""
    out = subprocess.run(["bash", "-c", f"source {DEVEL_SETUP} && roslaunch --dump-params "
                          f"ros_jackal_ext {launch}{arg}"], capture_output=True, text=True,
                         timeout=60, check=True).stdout
    params = yaml.safe_load(out)
    value = params["/policy_node/policy"]
    assert value.endswith(expected)
    assert value.startswith("/") == (model is None or "/" not in model)


def test_model_commands_from_the_cli(run_logdir, tmp_path, monkeypatch, capsys):
    from ros_jackal_ext import paths as paths_module
    from ros_jackal_ext.cli import main
    from ros_jackal_ext.evaluation import model_card

    logdir, paths = run_logdir
    models = tmp_path / "models"
    for module in (paths_module, model_card):
        monkeypatch.setattr(module, "models_dir", lambda: models)
    config = package_root() / "configs/td3_smoke.yaml"
    assert main(["model", "card", "--run-logdir", str(logdir), "--config", str(config),
                 "--name", "tiny", "--paths", str(paths), "--dtype", "bf16",
                 "--commit", "abc"]) == 0
    assert (models / "tiny.yaml").is_file()
    assert main(["model", "list"]) == 0
    assert "tiny" in capsys.readouterr().out
    assert yaml.safe_load((models / "tiny.yaml").read_text())["dtype"] == "bf16"
    assert main(["model", "check", "tiny"]) == 0
    assert "tiny.yaml: current" in capsys.readouterr().out
    assert main(["model", "card", "--run-logdir", str(logdir), "--config", str(config),
                 "--name", "a/b", "--paths", str(paths)]) == 2
    assert "--name: expected a bare name" in capsys.readouterr().err


def test_seed_comes_from_the_runs_own_config(run_logdir, tmp_path):
    from ros_jackal_ext.evaluation.model_card import training_facts

    logdir, _ = run_logdir
    run = tmp_path / "seed_3"
    (run / "buffer").mkdir(parents=True)
    (run / "logs").symlink_to(logdir, target_is_directory=True)
    config = package_root() / "configs/td3_smoke.yaml"
    data = yaml.safe_load(config.read_text())
    data["td3"]["seed"] = data["env"]["seed"] = 3  # what train --seed 3 writes
    (run / "buffer" / "config.yaml").write_text(yaml.safe_dump(data))
    facts = training_facts(run / "logs", config, commit="abc")
    assert facts.seed == 3
    assert training_facts(run / "logs", config, seed=7, commit="abc").seed == 7
    assert facts.wall_time_s == 61.3  # the stop's checkpoint wins over progress.json's 70.0


def test_shipped_file_records_the_period_of_the_runs_config(run_logdir, tmp_path):
    """An actor file without time_step (older learners) ships with its run config's period."""
    import shutil

    import safetensors
    import safetensors.torch

    from ros_jackal_ext.rl_algos.serialize import META_KEY, load_policy

    logdir, paths = run_logdir
    run = tmp_path / "seed_0"
    shutil.copytree(logdir, run / "logs")
    (run / "buffer").mkdir()
    config = package_root() / "configs/td3_smoke.yaml"
    data = yaml.safe_load(config.read_text())
    data["env"]["kwargs"]["time_step"] = 0.1
    (run / "buffer" / "config.yaml").write_text(yaml.safe_dump(data))
    actor = run / "logs" / "policy.safetensors"
    with safetensors.safe_open(str(actor), framework="pt") as handle:
        meta = json.loads(handle.metadata()[META_KEY])
        tensors = {k: handle.get_tensor(k) for k in handle.keys()}  # noqa: SIM118
    assert meta.pop("time_step") == 0.2
    safetensors.torch.save_file(tensors, str(actor), metadata={META_KEY: json.dumps(meta)})
    ship_model(ShipSettings(run / "logs", config, "tenhz", paths, commit="abc",
                            out_dir=tmp_path / "models"))
    assert load_policy(tmp_path / "models" / "tenhz.safetensors").time_step == 0.1
    with pytest.raises(ConfigError, match=r"metadata.time_step: expected the config's "
                                          r"time_step 0.1 s, got 0.2"):
        cast_policy_file(logdir / "policy.safetensors", tmp_path / "x.safetensors", "fp32", 0.1)
    plain = tmp_path / "plain.safetensors"
    safetensors.torch.save_file(tensors, str(plain))  # weights without the actor metadata
    with pytest.raises(ConfigError, match=r"plain\.safetensors: metadata: expected JSON"):
        cast_policy_file(plain, tmp_path / "y.safetensors", "fp32", 0.2)


def _summary(successes: int, score: float, collisions: float, cpu: str) -> EvaluationSummary:
    low, high = wilson_interval(successes, 10)
    return EvaluationSummary(paths="configs/paths/race_thesis.yaml", n_tasks=10,
                             successes=successes, success=successes / 10,
                             success_ci95=(round(low, 4), round(high, 4)), mean_score=score,
                             collisions=collisions, cpu=cpu)


def test_card_check_is_exact_on_its_cpu_and_consistent_elsewhere():
    """Another CPU may move a borderline run (machine.py), a model that lost its skill may not."""
    card = ModelCard(name="m", weights="m.safetensors", dtype="fp32", sha256="0" * 64,
                     training=None, evaluation=_summary(7, 68.19, 0.3, "x86_64 Intel Xeon"))
    moved = _summary(6, 60.0, 0.4, "x86_64 AMD EPYC")  # seen between the two kinds
    assert check_card(card, moved) == []
    assert check_card(card, replace(moved, cpu="x86_64 Intel Xeon")) == [
        "evaluation.successes: card 7, now 6",
        "evaluation.mean_score: card 68.19, now 60.0 (tolerance 0.015)",
        "evaluation.collisions: card 0.3, now 0.4 (tolerance 0.001)"]
    assert check_card(card, replace(moved, collisions=0.0)) == []  # contacts: same CPU only
    broken = _summary(2, 20.0, 0.8, "x86_64 AMD EPYC")
    problems = check_card(card, broken)
    assert [p.split(":")[0] for p in problems] == ["evaluation.successes", "evaluation.mean_score"]
    unrecorded = replace(card, evaluation=replace(card.evaluation, cpu=""))
    assert check_card(unrecorded, moved) == []
    assert check_card(unrecorded, replace(moved, mean_score=47.0)) == [
        "evaluation.mean_score: card 68.19, now 47.0 (tolerance 20)"]
