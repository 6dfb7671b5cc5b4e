"""Model cards: what a shipped actor in models/ is, how it was trained, and how well it drives.

``models/<name>.safetensors`` is the deployable actor (``rl_algos.serialize.save_policy``, weights
optionally stored as fp16/bf16) and ``models/<name>.yaml`` its card::

    name: extended
    weights: extended.safetensors   # file beside the card
    dtype: fp16                     # storage dtype of the weights (loaded as fp32)
    sha256: 3f2a...                 # of the weights file: card and file cannot drift apart
    training:                       # from LOGDIR/progress.json and the newest checkpoint
      config: configs/td3_extended.yaml
      commit: 8ec46bd...            # git commit of the code that trained it
      seed: 14
      env_steps: 1430000
      wall_time_s: 5550.0
      success: 0.907                # training success at the stop (stats window)
      collision: 0.050
    evaluation:                     # `evaluate` on one test set; the card test reruns it
      paths: configs/paths/heldout_worlds.yaml
      preset: thesis
      planner: none
      n_tasks: 100
      successes: 80
      success: 0.800
      success_ci95: [0.711, 0.867]  # Wilson 95 %
      mean_score: 78.21             # thesis score (eqs. 4.3-4.7), mean over tasks
      collisions: 0.120             # contact events per task

:func:`load_card` validates a card (unknown keys, types, sha256, internal consistency) with
errors that name the file and the field; :func:`summarize` turns ``evaluate``'s rows into the
``evaluation`` section, so writing a card and checking one share the same arithmetic.

Shipping (``ros_jackal_ext model card``, :func:`ship_model`) copies a run's actor into models/,
checks and evaluates it and writes its card. Smaller weights (fp16 / bf16) are accepted only if
they change nothing a reader sees: the stored actor's actions on seeded random observations must
stay within :data:`ACTION_TOLERANCE` of the fp32 actor's, and evaluating both on the card's test
set must give the same success, score and collisions on every task. Otherwise the command removes
the file and says so.
"""

from __future__ import annotations

import csv
import hashlib
import json
import math
import subprocess
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import safetensors
import safetensors.torch
import torch

from ros_jackal_ext.atomic import atomic_write_bytes, atomic_write_text
from ros_jackal_ext.config import from_dict, load_yaml, spec, to_dict
from ros_jackal_ext.envs.env_config import env_config
from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.evaluation.evaluate import EvalSettings, evaluate
from ros_jackal_ext.evaluation.machine import cpu_name
from ros_jackal_ext.evaluation.statistics import wilson_interval
from ros_jackal_ext.files import read_json
from ros_jackal_ext.paths import MODEL_SUFFIX, is_model_name, models_dir, package_root
from ros_jackal_ext.rl_algos.serialize import META_KEY, load_policy
from ros_jackal_ext.training.checkpoints import latest_checkpoint
from ros_jackal_ext.training.config import load_run_config

__all__ = ["ACTION_TOLERANCE", "DTYPES", "EvaluationSummary", "ModelCard", "ShipSettings",
           "TrainingFacts", "card_path", "cast_policy_file", "check_card", "evaluate_model",
           "file_sha256", "format_card", "git_commit", "load_card", "max_action_error",
           "repo_relative", "result_differences", "run_config_file", "ship_model",
           "shipped_cards", "summarize", "trained_time_step", "training_facts"]

DTYPES = ("fp32", "fp16", "bf16")
"""Storage dtypes of shipped weights; fp16 halves the file, bf16 keeps fp32's range."""


@dataclass(frozen=True)
class TrainingFacts:
    """How the model was trained: read from the run's logdir and config, not typed by hand."""

    config: str = spec(doc="run config file, relative to the package root")
    commit: str = spec(doc="git commit of the code that trained the model")
    seed: int = spec(low=0, doc="td3.seed of the run (train --seed N sets it)")
    env_steps: int = spec(low=0, doc="env steps at the stop (progress.json)")
    wall_time_s: float = spec(low=0.0, doc="training wall time (s, newest checkpoint's wall_s)")
    success: float = spec(low=0.0, high=1.0, doc="training success rate at the stop")
    collision: float = spec(low=0.0, high=1.0, doc="training collision rate at the stop")
    thresholds: dict[str, Any] = spec(  # noqa: RUF009  (spec builds a field)
        default_factory=dict, doc="first full-window crossing of each success level: "
        "{level: {env_steps, wall_s} or null} (progress.json)")


@dataclass(frozen=True)
class EvaluationSummary:
    """One ``evaluate`` run of the model on a test set (one run per task)."""

    paths: str = spec(doc="path file, relative to the package root")
    n_tasks: int = spec(low=1, doc="tasks (runs) evaluated")
    successes: int = spec(low=0, doc="tasks with success (thesis score > 0)")
    success: float = spec(low=0.0, high=1.0, doc="successes / n_tasks")
    success_ci95: tuple[float, float] = spec(doc="Wilson 95 % interval of the success rate")
    mean_score: float = spec(low=0.0, high=100.0, doc="mean thesis score (eqs. 4.3-4.7)")
    collisions: float = spec(low=0.0, doc="mean contact events per task")
    preset: str = spec("thesis", doc="score preset: thesis | movebase")
    planner: str = spec("none", choices=("none", "global"), doc="evaluate --planner")
    cpu: str = spec("", doc="CPU the evaluation ran on (machine.cpu_name); '' = not recorded")


@dataclass(frozen=True)
class ModelCard:
    """A shipped model's card (see the module docstring)."""

    name: str = spec(doc="model name: models/<name>.safetensors")
    weights: str = spec(doc="weights file name, beside the card")
    dtype: str = spec(choices=DTYPES, doc="storage dtype of the weights")
    sha256: str = spec(doc="SHA-256 of the weights file")
    training: TrainingFacts = spec(doc="training facts")  # noqa: RUF009  (spec builds a field)
    evaluation: EvaluationSummary = spec(doc="summary the card test rechecks")  # noqa: RUF009
    description: str = spec("", doc="one line: what the model is for")
    cast_max_action_error: float = spec(0.0, low=0.0, doc="largest |pi_stored - pi_fp32| over "
                                        "the check observations (normalised action units)")


def card_path(name: str, folder: Path | None = None) -> Path:
    """``models/<name>.yaml`` (or in ``folder``).

    Raises:
        ConfigError: ``name`` is no bare model name (``../../x`` would read a file outside
            models/).
    """
    if not is_model_name(name) or name in (".", ".."):
        msg = f"expected a bare model name (see `model list`), got {name!r}"
        raise ConfigError(msg, where="models", field="name")
    return (folder or models_dir()) / f"{name}.yaml"


def file_sha256(path: str | Path) -> str:
    """Hex SHA-256 of a file's bytes."""
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def repo_relative(path: str | Path) -> str:
    """``path`` relative to the package root when inside it (cards must not name /home/...)."""
    resolved = Path(path).resolve()
    try:
        return resolved.relative_to(package_root()).as_posix()
    except ValueError:
        return str(path)


def git_commit(root: Path | None = None) -> str:
    """HEAD of the repository at ``root`` (default: the package root), or ``unknown``."""
    try:
        out = subprocess.run(["git", "rev-parse", "HEAD"], cwd=root or package_root(),
                             capture_output=True, text=True, check=True, timeout=10)
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return out.stdout.strip() or "unknown"


def load_card(path: str | Path, *, check_weights: bool = True) -> ModelCard:
    """Read and validate a card; ``check_weights`` also checks the weights file's SHA-256.

    Raises:
        ConfigError: unknown key, bad type or range, a name that is not the file's stem,
            numbers that contradict each other, or a missing or changed weights file
            (each error names the file and the field).
    """
    file = Path(path)
    card = from_dict(ModelCard, load_yaml(file), where=file)
    if card.name != file.stem or not is_model_name(card.name):
        msg = f"expected the file's stem {file.stem!r} (a bare name), got {card.name!r}"
        raise ConfigError(msg, where=file, field="name")
    if card.weights != f"{card.name}{MODEL_SUFFIX}":
        msg = f"expected {card.name}{MODEL_SUFFIX}, got {card.weights!r}"
        raise ConfigError(msg, where=file, field="weights")
    ev = card.evaluation
    if ev.successes > ev.n_tasks:
        msg = f"expected at most n_tasks = {ev.n_tasks}, got {ev.successes}"
        raise ConfigError(msg, where=file, field="evaluation.successes")
    _close(file, "evaluation.success", ev.success, ev.successes / ev.n_tasks, 5e-4)
    for i, (got, want) in enumerate(zip(ev.success_ci95, wilson_interval(ev.successes,
                                                                         ev.n_tasks),
                                        strict=True)):
        _close(file, f"evaluation.success_ci95[{i}]", got, want, 5e-4)
    if check_weights:
        weights = file.with_name(card.weights)
        if not weights.is_file():
            msg = f"expected the weights file {weights}, got none"
            raise ConfigError(msg, where=file, field="weights")
        digest = file_sha256(weights)
        if digest != card.sha256:
            msg = f"expected the SHA-256 of {weights.name} ({digest}), got {card.sha256}"
            raise ConfigError(msg, where=file, field="sha256")
    return card


def _close(file: Path, field: str, got: float, want: float, tol: float) -> None:
    if not math.isclose(got, want, abs_tol=tol):
        msg = f"expected {want:.4f} (from the other fields), got {got}"
        raise ConfigError(msg, where=file, field=field)


def shipped_cards(folder: Path | None = None) -> list[Path]:
    """Every card in models/ (``*.yaml``), sorted; empty when nothing is shipped yet."""
    root = folder or models_dir()
    return sorted(root.glob("*.yaml")) if root.is_dir() else []


def summarize(rows: Sequence[dict[str, str]], paths: str | Path, preset: str,
              planner: str) -> EvaluationSummary:
    """The card's evaluation section from ``evaluate``'s result rows (one row per task).

    Rounded as the card stores them, so a recomputed summary compares with ``==``.
    """
    n = len(rows)
    if n == 0:
        msg = "expected at least one result row, got none"
        raise ConfigError(msg, where=str(paths), field="evaluation")
    k = sum(r["success"] == "yes" for r in rows)
    low, high = wilson_interval(k, n)
    return EvaluationSummary(
        paths=repo_relative(paths), n_tasks=n, successes=k, success=round(k / n, 4),
        success_ci95=(round(low, 4), round(high, 4)),
        mean_score=round(sum(float(r["score"]) for r in rows) / n, 2),
        collisions=round(sum(int(r["collisions"]) for r in rows) / n, 4),
        preset=preset, planner=planner, cpu=cpu_name())


def check_card(card: ModelCard, fresh: EvaluationSummary) -> list[str]:
    """Fields where a fresh evaluation disagrees with the card (empty: the card is current).

    On the CPU the card was evaluated on, the evaluation must be the card's exactly (successes;
    score and collisions to their rounding). On another CPU (or a card that names none) floating
    point differs in the last bits and a few borderline runs may end otherwise
    (:mod:`ros_jackal_ext.evaluation.machine`), so the fresh result must only be consistent with
    the card: its success rate inside the card's Wilson 95 % interval and the mean score within
    two tasks' worth (200 / n points). Contacts are not compared there: one borderline run may
    add or drop several (``dynamic_s2`` went from 0.5 to 0.1 per task on race_thesis), and the
    score already charges them. A model that changed or lost its skill still fails.
    """
    stored = card.evaluation
    out = []
    for name in ("paths", "n_tasks", "preset", "planner"):
        if getattr(stored, name) != getattr(fresh, name):
            out.append(f"evaluation.{name}: card {getattr(stored, name)!r}, "
                       f"now {getattr(fresh, name)!r}")
    n = stored.n_tasks
    if stored.cpu and stored.cpu == fresh.cpu:
        if stored.successes != fresh.successes:
            out.append(f"evaluation.successes: card {stored.successes}, now {fresh.successes}")
        tolerances: tuple[tuple[str, float], ...] = (("mean_score", 0.015), ("collisions", 1e-3))
    else:
        low, high = stored.success_ci95
        if not low - 1e-9 <= fresh.successes / n <= high + 1e-9:
            out.append(f"evaluation.successes: card {stored.successes} (95 % CI {low}-{high}), "
                       f"now {fresh.successes} of {n} on {fresh.cpu!r} (card: "
                       f"{stored.cpu or 'CPU not recorded'!r})")
        tolerances = (("mean_score", 200 / n),)
    for name, tol in tolerances:
        if abs(getattr(stored, name) - getattr(fresh, name)) > tol:
            out.append(f"evaluation.{name}: card {getattr(stored, name)}, "
                       f"now {getattr(fresh, name)} (tolerance {tol:g})")
    return out


def training_facts(logdir: str | Path, config: str | Path, *, seed: int | None = None,
                   commit: str | None = None) -> TrainingFacts:
    """Training facts of a run, read rather than typed in.

    progress.json gives steps, success, collision and the 50/80/90/95 % crossings at the stop;
    the newest checkpoint (the one written at the stop) the wall time, else progress.json's.
    The seed is ``seed``, else the run's own config (``LOGDIR/../buffer/config.yaml``, where
    ``train`` keeps it, with ``--seed`` applied), else the config file's td3.seed; the commit is
    ``commit``, else git HEAD.

    Raises:
        ConfigError: a missing or malformed progress.json or checkpoint (named).
    """
    root = Path(logdir)
    progress = _read_json(root / "progress.json")
    ckpt = latest_checkpoint(root)
    state = _read_json(ckpt / "state.json").get("learner", {}) if ckpt is not None else {}
    try:
        steps = int(progress["env_steps"])
        wall = float(state["wall_s"] if "wall_s" in state else progress["wall_s"])
        success, collision = float(progress["success"]), float(progress["collision"])
    except (KeyError, TypeError, ValueError) as err:
        msg = (f"expected env_steps, success, collision and wall_s (here or in the newest "
               f"checkpoint), got no {err}")
        raise ConfigError(msg, where=root / "progress.json") from err
    if ckpt is not None and int(state.get("env_steps", steps)) != steps:
        # progress.json is rewritten at the stop, right after the final checkpoint
        msg = (f"expected the newest checkpoint at the stop ({steps} env steps), got "
               f"{state.get('env_steps')} in {ckpt.name}: was the run stopped cleanly?")
        raise ConfigError(msg, where=ckpt, field="env_steps")
    if seed is None:
        seed = load_run_config(run_config_file(root, config)).seed
    thresholds = progress.get("thresholds") or {}
    if not isinstance(thresholds, dict):
        msg = f"expected a mapping, got {thresholds!r}"
        raise ConfigError(msg, where=root / "progress.json", field="thresholds")
    return TrainingFacts(config=repo_relative(config), commit=commit or git_commit(), seed=seed,
                         env_steps=steps, wall_time_s=round(wall, 1),
                         success=round(success, 4), collision=round(collision, 4),
                         thresholds=thresholds)


MAX_RUN_JSON_BYTES = 16 << 20
"""progress.json and state.json are kilobytes; a run's folder may be shared, so bound them."""


def _read_json(path: Path) -> dict[str, Any]:
    """A run's JSON object (progress.json, a checkpoint's state.json): a regular file only."""
    try:
        data = read_json(path, limit=MAX_RUN_JSON_BYTES)
    except FileNotFoundError as err:
        msg = "file not found"
        raise ConfigError(msg, where=path) from err
    if not isinstance(data, dict):
        msg = f"expected a JSON object, got {type(data).__name__}"
        raise ConfigError(msg, where=path)
    return data


_COMMENTS = {
    "weights": "file beside this card", "dtype": "storage dtype of the weights (loaded as fp32)",
    "sha256": "of the weights file", "cast_max_action_error": "normalised action units, vs fp32",
    "config": "run config", "commit": "git commit of the code that trained it",
    "thresholds": "first crossing of each success level (300-episode window)",
    "seed": "td3.seed", "env_steps": "env steps at the stop", "wall_time_s": "s of training",
    "training.success": "training success rate at the stop (stats window)",
    "collision": "training collision rate at the stop",
    "evaluation.success": "successes / n_tasks",
    "paths": "test set (path file)", "n_tasks": "tasks, one run each",
    "successes": "tasks with success", "success_ci95": "Wilson 95 % interval",
    "mean_score": "thesis score (eqs. 4.3-4.7), mean over tasks",
    "collisions": "contact events per task", "preset": "score preset",
    "planner": "evaluate --planner", "cpu": "CPU of the evaluation (exact checks need the same)",
}


def format_card(card: ModelCard, header: str = "") -> str:
    """The card as YAML with a comment on every field (parsed back by :func:`load_card`)."""
    lines = [f"# {line}".rstrip() for line in header.strip().splitlines()]

    def emit(data: dict[str, object], indent: str, section: str) -> None:
        for key, value in data.items():
            name = key if key.isidentifier() else json.dumps(key)  # "0.5" stays a string key
            nested = section.count(".") > 0 and section not in ("training.", "evaluation.")
            comment = "" if nested else _COMMENTS.get(section + key, _COMMENTS.get(key, ""))
            if isinstance(value, dict) and value:
                lines.append(f"{indent}{name}:" + (f"  # {comment}" if comment else ""))
                emit(value, indent + "  ", f"{section}{key}.")
                continue
            text = json.dumps(value) if not isinstance(value, list | dict) else "{}" if (
                isinstance(value, dict)) else (
                "[" + ", ".join(json.dumps(v) for v in value) + "]")
            lines.append(f"{indent}{name}: {text}" + (f"  # {comment}" if comment else ""))

    emit(to_dict(card), "", "")
    return "\n".join(lines) + "\n"


# --- shipping: `ros_jackal_ext model card` -------------------------------------------------

ACTION_TOLERANCE = {"fp32": 0.0, "fp16": 5e-3, "bf16": 3e-2}
"""Largest |pi_stored(s) - pi_fp32(s)| allowed (normalised action units, [-1, 1]): fp16 keeps
11 significant bits, bf16 8; the eval-equality check decides in the end."""
COMPARED = ("success", "score", "collisions")
"""Result columns that must not change when the weights are cast (what cards and tables show)."""
CHECK_OBSERVATIONS = 1024


@dataclass(frozen=True)
class ShipSettings:
    """What ``model card`` was asked for."""

    logdir: Path
    config: Path
    name: str
    paths: Path
    dtype: str = "fp16"
    preset: str = "thesis"
    planner: str = "none"
    seed: int | None = None
    commit: str | None = None
    description: str = ""
    out_dir: Path | None = None
    """Where models go (default: the package's models/)."""
    force: bool = False
    """Overwrite an existing model of that name."""


def run_config_file(logdir: str | Path, config: str | Path) -> Path:
    """The run's own config if there is one, else ``config``.

    ``train`` keeps the config it ran, with ``--seed`` applied, at ``LOGDIR/../buffer/config.yaml``.
    """
    own = Path(logdir).parent / "buffer" / "config.yaml"
    return own if own.is_file() else Path(config)


def trained_time_step(logdir: Path, config: Path) -> float:
    """The env's seconds per action in the run's own config (:func:`run_config_file`)."""
    file = run_config_file(logdir, config)
    return env_config(load_run_config(file).env.kwargs, where=f"{file} env.kwargs").time_step


def cast_policy_file(source: Path, target: Path, dtype: str, time_step: float) -> None:
    """Copy an actor file with its floating-point tensors stored as ``dtype``.

    The metadata is kept, with ``time_step`` (s) recorded: actor files written before the field
    lack it, and a shipped model must say the period it was trained at.

    Raises:
        ConfigError: the source file records another period than ``time_step``.
    """
    load_policy(source)  # a file that is no actor file is an error naming it, before reading on
    torch_dtype = {"fp32": torch.float32, "fp16": torch.float16, "bf16": torch.bfloat16}[dtype]
    with safetensors.safe_open(str(source), framework="pt") as handle:
        metadata = handle.metadata()
        tensors = {k: handle.get_tensor(k) for k in handle.keys()}  # noqa: SIM118
    meta = json.loads(metadata[META_KEY])
    if abs(float(meta.get("time_step", time_step)) - time_step) > 1e-9:
        msg = f"expected the config's time_step {time_step} s, got {meta['time_step']}"
        raise ConfigError(msg, where=source, field="metadata.time_step")
    metadata = {**metadata, META_KEY: json.dumps({**meta, "time_step": time_step})}
    cast = {k: v.to(torch_dtype).contiguous() if v.is_floating_point() else v
            for k, v in tensors.items()}
    atomic_write_bytes(target, safetensors.torch.save(cast, metadata=metadata))


def max_action_error(reference: Path, stored: Path, seed: int = 0) -> float:
    """Largest normalised-action difference of two actor files on seeded random observations."""
    a, b = load_policy(reference), load_policy(stored)
    rng = np.random.default_rng(seed)
    obs = rng.uniform(-1.0, 1.0, size=(CHECK_OBSERVATIONS, a.sizes.stack_frame,
                                       a.sizes.obs_dim)).astype(np.float32)
    return float(np.abs(a.normalized(obs) - b.normalized(obs)).max())


def evaluate_model(model: Path, paths: Path, preset: str, planner: str,
                   out: Path | None = None) -> list[dict[str, str]]:
    """``evaluate`` one run per task; returns results.csv's rows (``out``: keep the directory)."""
    with tempfile.TemporaryDirectory(prefix="model_card_") as tmp:
        target = out or Path(tmp)
        evaluate(EvalSettings(model, paths, target, planner=planner, preset=preset,
                              label=model.stem))
        with (target / "results.csv").open(newline="", encoding="utf-8") as handle:
            return list(csv.DictReader(handle))


def result_differences(reference: Sequence[dict[str, str]],
                       stored: Sequence[dict[str, str]]) -> list[str]:
    """Tasks whose success, score or collisions differ between two result sets."""
    if [r["path"] for r in reference] != [r["path"] for r in stored]:
        return ["the two evaluations ran different tasks"]
    return [f"{a['path']}: {key} {a[key]} (fp32) vs {b[key]}"
            for a, b in zip(reference, stored, strict=True) for key in COMPARED
            if a[key] != b[key]]


def ship_model(settings: ShipSettings) -> tuple[ModelCard, Path]:
    """Write ``models/<name>.safetensors`` and ``models/<name>.yaml``; returns the card and path.

    Raises:
        ConfigError: a bad name or dtype, a missing actor or progress file, an existing model
            without ``force``, or a cast that changes actions or evaluation results.
    """
    name, dtype = settings.name, settings.dtype
    if not is_model_name(name):
        msg = f"expected a bare name (no '/', no suffix), got {name!r}"
        raise ConfigError(msg, where="model card", field="--name")
    if dtype not in ACTION_TOLERANCE:
        msg = f"expected one of {sorted(ACTION_TOLERANCE)}, got {dtype!r}"
        raise ConfigError(msg, where="model card", field="--dtype")
    source = settings.logdir / "policy.safetensors"
    if not source.is_file():
        msg = "expected the run's deployable actor (the learner writes it), got no file"
        raise ConfigError(msg, where=source, field="--run-logdir")
    facts = training_facts(settings.logdir, settings.config, seed=settings.seed,
                           commit=settings.commit)
    folder = settings.out_dir or models_dir()
    folder.mkdir(parents=True, exist_ok=True)
    weights, card_file = folder / f"{name}{MODEL_SUFFIX}", card_path(name, folder)
    if not settings.force and (weights.exists() or card_file.exists()):
        msg = "refusing to overwrite a shipped model; pass --force to replace it"
        raise ConfigError(msg, where=weights, field="--name")
    cast_policy_file(source, weights, dtype, trained_time_step(settings.logdir, settings.config))
    try:
        error = max_action_error(source, weights)
        if error > ACTION_TOLERANCE[dtype]:
            msg = (f"expected actions within {ACTION_TOLERANCE[dtype]:g} of fp32, got {error:.3g};"
                   " use --dtype fp32")
            raise ConfigError(msg, where=weights, field="--dtype")
        rows = evaluate_model(weights, settings.paths, settings.preset, settings.planner)
        if dtype != "fp32":
            changed = result_differences(evaluate_model(source, settings.paths, settings.preset,
                                                        settings.planner), rows)
            if changed:
                msg = (f"expected the {dtype} weights to give the fp32 results, got "
                       f"{len(changed)} differences ({'; '.join(changed[:3])}); use --dtype fp32")
                raise ConfigError(msg, where=weights, field="--dtype")
    except BaseException:
        weights.unlink(missing_ok=True)  # never leave weights without a card
        raise
    summary: EvaluationSummary = summarize(rows, settings.paths, settings.preset,
                                           settings.planner)
    card = ModelCard(name=name, weights=weights.name, dtype=dtype, sha256=file_sha256(weights),
                     training=facts, evaluation=summary, description=settings.description,
                     cast_max_action_error=float(f"{error:.3g}"))
    header = (f"Model card of {weights.name}, written by `ros_jackal_ext model card` from "
              f"{json.dumps(str(settings.logdir))}.\nThe card test "
              "(test/evaluation/test_model_cards.py) re-evaluates `evaluation` on its test set.")
    atomic_write_text(card_file, format_card(card, header))
    return card, card_file
