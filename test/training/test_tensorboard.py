from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.training.curves import load_scalar, plot_curves, steps_to_reach
from ros_jackal_ext.training.tensorboard import EpisodeStats, TrainLogger, world_tag


def _info(success: bool) -> dict[str, float]:
    return {"success": float(success), "collision": float(not success), "time": 3.0,
            "length": 15.0, "return": 20.0 if success else -1.0, "distance": 2.0}


def test_windows_are_300_overall_and_20_per_world() -> None:
    stats = EpisodeStats()
    for i in range(400):  # 100 failures, then 300 successes
        stats.add(f"world_{i % 2}.world", _info(i >= 100))
    scalars = stats.scalars()
    assert scalars["train/Success"] == 1.0
    assert scalars["train/Collision"] == 0.0
    assert scalars["world_0.world/Success"] == 1.0
    stats.add("world_3", _info(False))
    assert stats.scalars()["train/Success"] == pytest.approx(299 / 300)
    assert stats.scalars()["world_3.world/Success"] == 0.0
    for _ in range(19):
        stats.add("world_3", _info(True))
    assert stats.scalars()["world_3.world/Success"] == pytest.approx(19 / 20)
    stats.add("world_3", _info(True))
    assert stats.scalars()["world_3.world/Success"] == 1.0  # the 21st pushed the failure out
    restored = EpisodeStats()
    restored.load_state(stats.state())
    assert restored.scalars() == stats.scalars()
    assert restored.episodes == stats.episodes == 421


def test_world_tag_matches_upstream() -> None:
    assert world_tag("world_3") == world_tag("world_3.world") == "world_3.world"
    assert world_tag("barn/world_7.world") == "world_7.world"


def _fake_run(logdir: Path, rise_at: int) -> None:
    logger = TrainLogger(logdir)
    logger.log_config({"td3": {"actor_lr": 1e-5, "hidden": 512}, "env": {"worlds": ["a", "b"]}})
    for step in range(0, 200_001, 10_000):
        success = min(1.0, max(0.0, (step - rise_at) / 100_000))
        logger.log(step, {"train/Success": success, "train/Collision": 1.0 - success})
    logger.close()


def test_events_round_trip_and_curves_png(tmp_path: Path) -> None:
    _fake_run(tmp_path / "a", 0)
    _fake_run(tmp_path / "b", 50_000)
    steps, values = load_scalar(tmp_path / "a", "train/Success")
    assert steps[0] == 0
    assert steps[-1] == 200_000
    assert values[-1] == pytest.approx(1.0)
    assert steps_to_reach(tmp_path / "a", 0.9) == 90_000
    assert steps_to_reach(tmp_path / "b", 0.9) == 140_000
    assert steps_to_reach(tmp_path / "b", 1.5) is None
    out = plot_curves([tmp_path / "a", tmp_path / "b"], tmp_path / "c.png", ["fast", "slow"])
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    with pytest.raises(ConfigError, match="--labels: expected 2 labels"):
        plot_curves([tmp_path / "a", tmp_path / "b"], tmp_path / "d.png", ["one"])
    with pytest.raises(ConfigError, match="expected TensorBoard event files"):
        load_scalar(tmp_path / "nothing", "train/Success")
    with pytest.raises(ConfigError, match="expected scalar tag 'train/Nope'"):
        load_scalar(tmp_path / "a", "train/Nope")
    assert np.all(np.diff(steps) > 0)


def test_plot_curves_cli(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from ros_jackal_ext.cli import main

    _fake_run(tmp_path / "run", 0)
    assert main(["plot-curves", str(tmp_path / "run"), "-o", str(tmp_path / "x.png")]) == 0
    out = capsys.readouterr().out
    assert "| run | 90% | 90.0 ± 0.0k (1/1) | - (0/1) |" in out  # no wall time logged
    assert "| run | 95% | 100.0 ± 0.0k (1/1) |" in out
    assert (tmp_path / "x.png").is_file()


def _seed_run(logdir: Path, rise_at: int, *, wall_per_step: float, recorded: bool) -> None:
    """A fake run with train/Wall_time, and (if recorded) the learner's progress.json."""
    logger = TrainLogger(logdir)
    for step in range(0, 200_001, 10_000):
        success = min(1.0, max(0.0, (step - rise_at) / 100_000))
        logger.log(step, {"train/Success": success, "train/Collision": 1.0 - success,
                          "train/Wall_time": step * wall_per_step})
    logger.close()
    if recorded:
        at = rise_at + 90_000
        (logdir / "progress.json").write_text(json.dumps({"thresholds": {
            "0.5": {"env_steps": rise_at + 50_000, "wall_s": 1.0}, "0.8": None,
            "0.9": {"env_steps": at, "wall_s": at * wall_per_step}, "0.95": None}}))


def test_seeds_of_one_config_form_one_group_with_mean_and_sd(tmp_path: Path) -> None:
    from ros_jackal_ext.training.curves import group_runs, run_label, threshold_rows

    for seed, rise in ((1, 0), (2, 20_000), (3, 40_000)):
        _seed_run(tmp_path / "fast" / f"seed_{seed}" / "logs", rise, wall_per_step=0.01,
                  recorded=True)
    _seed_run(tmp_path / "thesis" / "seed_14" / "logs", 50_000, wall_per_step=0.02,
              recorded=False)
    assert run_label(tmp_path / "fast" / "seed_2" / "logs") == "fast"
    groups = group_runs([tmp_path / "fast", tmp_path / "thesis" / "seed_14" / "logs"])
    assert [(g.label, len(g.logdirs)) for g in groups] == [("fast", 3), ("thesis", 1)]
    assert [p.parent.name for p in groups[0].logdirs] == ["seed_1", "seed_2", "seed_3"]
    rows = {(r["config"], r["success"]): r for r in threshold_rows(groups)}
    # recorded crossings at 90k, 110k, 130k steps: mean 110k, sample SD 20k; wall 0.01 s/step
    assert rows["fast", "90%"]["steps"] == "110.0 ± 20.0k (3/3)"
    assert rows["fast", "90%"]["min"] == "18.3 ± 3.3 (3/3)"
    assert rows["fast", "80%"]["steps"] == "- (0/3)"
    # the unrecorded run is read off its curve, wall time from train/Wall_time
    assert rows["thesis", "90%"]["steps"] == "140.0 ± 0.0k (1/1)"
    assert rows["thesis", "90%"]["min"] == "46.7 ± 0.0 (1/1)"
    out = plot_curves([tmp_path / "fast", tmp_path / "thesis"], tmp_path / "g.png",
                      axes=("steps", "wall"))
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    with pytest.raises(ConfigError, match="--labels: expected 2 labels"):
        group_runs([tmp_path / "fast", tmp_path / "thesis"], ["one"])
    with pytest.raises(ConfigError, match="--x"):
        plot_curves([tmp_path / "fast"], tmp_path / "h.png", axes=("time",))
