"""The navigation stack: the one object ``barn``/``evaluate`` measure and the nav node runs."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from ros_jackal_ext.envs.backends import SimBackend
from ros_jackal_ext.envs.env_config import EnvConfig
from ros_jackal_ext.envs.motion_control import MotionControlContinuousLaser
from ros_jackal_ext.envs.wrappers import StackFrame
from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.evaluation.barn import (
    BARN_GOAL,
    SUCCESS_RADIUS_M,
    BarnSettings,
    ProtocolClock,
    load_barn_worlds,
    run_barn,
    start_pose,
)
from ros_jackal_ext.evaluation.results import read_result_dir
from ros_jackal_ext.evaluation.runner import Tap
from ros_jackal_ext.navigation.dwa import load_driver
from ros_jackal_ext.navigation.planner import PlannerConfig
from ros_jackal_ext.navigation.stack import (
    DRIVER,
    RECOVERY,
    NavigationStack,
    RecoveryConfig,
    planner_mode,
)
from ros_jackal_ext.rl_algos.nets import NetSizes
from ros_jackal_ext.sim.geometry import Pose2D

BARN_CHALLENGE = Path(__file__).resolve().parents[3] / "shared/reference_worlds/barn_challenge"


class _Scripted:
    """A driver that sends ``commands`` in turn and keeps every observation it was shown."""

    time_step = 0.2

    def __init__(self, commands: list[tuple[float, float]], stack_frame: int = 1) -> None:
        self.sizes = NetSizes(stack_frame=stack_frame)
        self.commands = list(commands)
        self.seen: list[np.ndarray] = []

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        self.seen.append(obs)
        return np.array(self.commands[len(self.seen) - 1], dtype=np.float32)


def test_it_shows_the_driver_the_envs_stacked_observations_and_clips_as_the_env():
    commands = [(3.0, 0.5), (0.8, -9.0), (-2.0, 1.0), (0.5, 0.2)]  # outside the box too
    tap = Tap(SimBackend())
    env = StackFrame(MotionControlContinuousLaser(backend=tap, task="fixed"), 3)
    driver = _Scripted(commands, stack_frame=3)
    stack = NavigationStack(driver, EnvConfig())
    expected, _ = env.reset(seed=0, options={"world": "world_3", "start": (0.0, 3.0, 0.0),
                                             "goal": (-1.5, 4.2, 0.0)})
    sent = []
    try:
        stack.reset(tap.last.pose, (-1.5, 4.2))
        for _ in commands:
            last = tap.last
            sent.append(stack.command(last.scan, last.believed, last.time))
            np.testing.assert_array_equal(driver.seen[-1], expected)  # the last command too
            expected, *_ = env.step(np.array(sent[-1]))
            assert tap.command == sent[-1]  # what the env applied: its own clip changes nothing
    finally:
        env.close()
        tap.close()
    assert driver.seen[0].shape == (3, 724)
    f32 = lambda x: float(np.float32(x))  # noqa: E731  (what a float32 driver output reads)
    assert sent == [(2.0, 0.5), (f32(0.8), -3.14), (-1.0, 1.0), (0.5, f32(0.2))]


def test_a_reset_forgets_the_run():
    driver = _Scripted([(1.0, 0.0)] * 3)
    stack = NavigationStack(driver, EnvConfig(), PlannerConfig(), RecoveryConfig(window_s=0.1))
    scan = np.full(720, 3.0, dtype=np.float32)
    stack.reset(Pose2D(0.0, 0.0, 0.0), (5.0, 0.0))
    stack.command(scan, Pose2D(0.0, 0.0, 0.0), 0.0)
    stack.command(scan, Pose2D(0.0, 0.0, 0.0), 1.0)  # no progress for 1 s > 0.1 s: stuck
    assert stack.mode == RECOVERY
    assert stack.stalled_s == 1.0
    stack.reset(Pose2D(0.0, 0.0, 0.0), (5.0, 0.0))
    assert (stack.mode, stack.stalled_s) == (DRIVER, 0.0)
    assert stack.plan().shape == (0, 2)  # a fresh planner's
    stack.command(scan, Pose2D(0.0, 0.0, 0.0), 0.0)
    assert driver.seen[-1][-2:].tolist() == pytest.approx([-1 / 3, 0.0])  # last command 0


def test_a_recovery_needs_a_planner():
    with pytest.raises(ConfigError, match="planner: expected a planner config"):
        NavigationStack(_Scripted([]), EnvConfig(), None, RecoveryConfig())


@pytest.mark.slow  # over 9 s on 2 cores: the slow tier
@pytest.mark.shared
def test_driven_by_hand_it_reproduces_barn_on_three_challenge_worlds(tmp_path):
    """barn+dwa --planner recovery: the stack stepped by hand over the in-process backend.

    On worlds 66 and 99 the shielded policy gets stuck and the recovery takes it to the goal; on
    63 the policy drives all the way. Every pose of every run and every outcome equals the
    sweep's.
    """
    ids = (63, 66, 99)
    out = tmp_path / "out"
    run_barn(BarnSettings("barn+dwa", BARN_CHALLENGE, out, ids="63,66,99",
                          planner="recovery"), log=lambda _: None)
    lines = (out / "runs.jsonl").read_text().splitlines()[1:]
    swept = {entry["world_idx"]: entry for entry in map(json.loads, lines)}
    outcomes = {int(row["world_idx"]): row["status"] for row in read_result_dir(out).rows}
    driver = load_driver("barn+dwa")
    stack = NavigationStack(driver, EnvConfig(), *planner_mode("recovery", None, "test"))
    backend = SimBackend()
    modes, statuses = {}, {}
    for world in load_barn_worlds(BARN_CHALLENGE, ids):
        backend.load_world(str(world.world))
        last = backend.reset(Pose2D(*start_pose(0, world.idx, 0, 1)))
        stack.reset(last.pose, BARN_GOAL)
        clock = ProtocolClock()
        clock(last)
        poses = [tuple(last.pose)]
        while True:  # until the protocol ends the run, or the env would (success radius 1 m)
            last = backend.step(*stack.command(last.scan, last.believed, last.time),
                                driver.time_step)
            poses.append(tuple(last.pose))
            if clock(last) or math.dist(last.pose[:2], BARN_GOAL) < SUCCESS_RADIUS_M:
                break
        np.testing.assert_array_equal(np.array(poses), np.array(swept[world.idx]["poses"]))
        modes[world.idx], statuses[world.idx] = stack.mode, clock.status
    assert statuses == outcomes
    assert modes == {63: DRIVER, 66: RECOVERY, 99: RECOVERY}
    backend.close()
