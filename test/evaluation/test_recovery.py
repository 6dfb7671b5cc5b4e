"""``--planner recovery``: the classical pair (mapless planner + DWA) takes over a stuck robot."""

import numpy as np
import pytest

from ros_jackal_ext.config import from_dict
from ros_jackal_ext.envs.backends import SimBackend
from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.evaluation.path_sets import load_paths
from ros_jackal_ext.evaluation.runner import make_eval_env, run_path
from ros_jackal_ext.evaluation.score import ScoreConfig
from ros_jackal_ext.navigation.dwa import DwaPolicy
from ros_jackal_ext.navigation.planner import PlannerConfig
from ros_jackal_ext.navigation.stack import (
    RECOVERY,
    NavigationStack,
    RecoveryConfig,
    planner_mode,
)
from ros_jackal_ext.rl_algos.nets import NetSizes

SCORE = ScoreConfig(reference_time_s=20.0, max_time_s=40.0)


def _barn_20():
    return next(p for p in load_paths("barn_test").paths if p.name == "barn_20")


class StandStill:
    """A driver that never moves: stuck from its first step."""

    sizes = NetSizes()
    time_step = 0.2

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        return np.zeros(2, dtype=np.float32)


def _drive(driver, recovery: RecoveryConfig | None):
    env, tap = make_eval_env(SimBackend(), SCORE)
    stack = NavigationStack(driver, env.config, PlannerConfig() if recovery else None, recovery)
    try:
        return run_path(env, tap, stack, _barn_20(), 0, SCORE, seed=0, success_radius=0.5), stack
    finally:
        env.close()


@pytest.mark.parametrize("window_s", [2.0, 5.0])
def test_a_robot_that_stands_still_is_taken_over_after_the_window_and_reaches_the_goal(window_s):
    record, stack = _drive(StandStill(), RecoveryConfig(window_s=window_s))
    assert record.metrics.reached
    assert record.metrics.collisions == 0
    poses, times = record.samples.poses, record.samples.times
    moved = np.flatnonzero(np.hypot(*(poses[:, :2] - poses[0, :2]).T) > 1e-6)
    # the first command that moves it is sent at the first step at least window_s in
    assert window_s <= times[moved[0]] <= window_s + 0.4 + 1e-9
    assert stack.mode == RECOVERY
    assert len(record.plan) > 2  # the planner's plan, as --planner global records it


def test_without_recovery_the_same_robot_never_moves():
    record, _ = _drive(StandStill(), None)
    assert not record.metrics.reached
    assert np.ptp(record.samples.poses[:, :2], axis=0).max() < 1e-9


def test_a_driver_that_makes_progress_keeps_the_wheel():
    # DWA reaches this goal without ever standing 5 s: the run is the one without the rule
    with_rule, stack = _drive(DwaPolicy(), RecoveryConfig())
    without, _ = _drive(DwaPolicy(), None)
    assert stack.mode != RECOVERY
    assert with_rule.metrics.reached
    np.testing.assert_array_equal(with_rule.samples.poses, without.samples.poses)


def test_progress_must_beat_the_best_distance_by_progress_m():
    # stuck means no new best by progress_m: a robot inching towards the goal is still stuck
    inch = RecoveryConfig(window_s=2.0, progress_m=5.0)
    record, stack = _drive(DwaPolicy(), inch)
    assert stack.mode == RECOVERY  # DWA drives all along, so the run still reaches the goal
    assert record.metrics.reached


def test_planner_mode_names_its_settings():
    assert planner_mode("none", None, "x") == (None, None)
    planner, recovery = planner_mode("global", 3.0, "x")
    assert planner == PlannerConfig(lookahead=3.0)
    assert recovery is None
    assert planner_mode("recovery", None, "x") == (PlannerConfig(), RecoveryConfig())
    with pytest.raises(ConfigError, match="--planner: expected one of none, global, recovery"):
        planner_mode("astar", None, "barn")
    with pytest.raises(ConfigError, match="--lookahead: expected --planner global or recovery"):
        planner_mode("none", 2.0, "barn")
    with pytest.raises(ConfigError, match="window_s"):
        from_dict(RecoveryConfig, {"window_s": 0.0}, where="x")
