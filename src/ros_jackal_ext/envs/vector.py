"""The native vector env: N robots of ``MotionControlContinuousLaser`` stepped in one call.

``gym.make_vec("ros_jackal_ext/MotionControlContinuousLaser-v0", num_envs=N,
vectorization_mode="vector_entry_point", **env_kwargs)`` builds
:class:`MotionControlContinuousLaserVector`. It returns what a ``gymnasium.vector.SyncVectorEnv``
over N single envs returns, step for step and bit for bit (test/envs/test_vector_env.py), but
drives the robots' simulators as one :class:`~ros_jackal_ext.sim.simulator.SimulatorBatch`:
the scans and the static collision checks of all robots are one numba call each, over all
cores, and the scan scaling of the observations is one numpy call.

Each robot is a single env, which keeps its own episode: its reset (world, task, moving
obstacles, seeds) is the single env's reset, and after the batch has driven it, its step is
scored by the single env's own ``_conclude`` (progress, reward, termination, truncation,
info) and its observation built by the same functions (envs/observation.py). A robot whose
episode drew imperfections (``domain_randomization``) steps through its single env whole: its
noise comes from generators the batch does not run.

Autoreset is gymnasium 1.x's ``NEXT_STEP`` (``SyncVectorEnv``'s default): the step after an
episode ended resets that robot (``reset()`` without a seed) and returns its first observation
with reward 0 and neither flag set. ``reset(seed=s)`` seeds robot i with ``s + i``.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, ClassVar

import numpy as np
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from ros_jackal_ext.envs.backends import SimBackend, Transition
from ros_jackal_ext.envs.motion_control import MotionControlContinuousLaser
from ros_jackal_ext.envs.observation import OBS_SIZE, fill_goal_action, scale_scans
from ros_jackal_ext.errors import ConfigError, WorldError
from ros_jackal_ext.paths import resolve_world
from ros_jackal_ext.sim.lidar import LidarConfig
from ros_jackal_ext.sim.simulator import SimulatorBatch

__all__ = ["MotionControlContinuousLaserVector", "batch_infos"]

_WHERE = "MotionControlContinuousLaserVector"
_SINGLE_ONLY = ("backend", "ros_options")
"""Single-env keywords the vector env refuses: it drives the in-process simulator only."""


class MotionControlContinuousLaserVector(VectorEnv[np.ndarray, np.ndarray, np.ndarray]):
    """``num_envs`` robots of ``MotionControlContinuousLaser``, stepped together (module doc).

    Args:
        num_envs: number of robots (>= 1).
        render_mode: only None (the vector env does not render).
        **kwargs: every :class:`~.env_config.EnvConfig` field, as for the single env; all
            robots share them.

    Raises:
        ConfigError: ``num_envs`` < 1 or not an int, an unknown or invalid keyword, a
            rendering or ROS keyword, or a world that is neither shipped nor a file.
    """

    metadata: ClassVar[dict[str, Any]] = {  # type: ignore[misc]
        "autoreset_mode": AutoresetMode.NEXT_STEP, "render_modes": []}

    def __init__(self, num_envs: int = 1, render_mode: str | None = None,
                 **kwargs: Any) -> None:
        if isinstance(num_envs, bool) or not isinstance(num_envs, int) or num_envs < 1:
            msg = f"expected an int >= 1, got {num_envs!r}"
            raise ConfigError(msg, where=_WHERE, field="num_envs")
        if render_mode is not None:
            msg = f"expected None (the vector env does not render), got {render_mode!r}"
            raise ConfigError(msg, where=_WHERE, field="render_mode")
        for key in _SINGLE_ONLY:
            if key in kwargs:
                msg = ("expected no such keyword: the vector env runs the in-process simulator "
                       "(use SyncVectorEnv for other backends)")
                raise ConfigError(msg, where=_WHERE, field=key)
        self.envs = [MotionControlContinuousLaser(**kwargs)]  # validates the keywords
        config = self.envs[0].config
        _check_worlds(config.world_list, "worlds" if config.worlds else "world_name")
        self.envs += [MotionControlContinuousLaser(**kwargs) for _ in range(num_envs - 1)]
        self.config = config
        self.num_envs = num_envs
        self.render_mode = None
        self.single_observation_space = self.envs[0].observation_space
        self.single_action_space = self.envs[0].action_space
        self.observation_space = batch_space(self.single_observation_space, num_envs)
        self.action_space = batch_space(self.single_action_space, num_envs)
        self._batch = SimulatorBatch(num_envs, LidarConfig())  # SimBackend's laser
        self._batched = np.zeros(num_envs, dtype=np.bool_)
        """Robots whose episode the batch drives (the others step through their env)."""
        self._elapsed = [0.0] * num_envs  # each episode's clock, as SimBackend keeps it
        self._obs = np.zeros((num_envs, OBS_SIZE), dtype=np.float32)
        self._rewards = np.zeros(num_envs, dtype=np.float64)
        self._terminations = np.zeros(num_envs, dtype=np.bool_)
        self._truncations = np.zeros(num_envs, dtype=np.bool_)
        self._autoreset = np.zeros(num_envs, dtype=np.bool_)

    def reset(self, *, seed: int | Sequence[int | None] | None = None,
              options: dict[str, Any] | None = None) -> tuple[np.ndarray, dict[str, Any]]:
        """Reset every robot; ``seed`` s seeds robot i with s + i (a list: one seed each).

        ``options`` go to every robot's reset (the single env's keys).
        """
        super().reset(seed=seed if isinstance(seed, int) else None)
        if seed is None or isinstance(seed, int):
            seeds = [None if seed is None else seed + i for i in range(self.num_envs)]
        else:
            seeds = list(seed)
            if len(seeds) != self.num_envs:
                msg = f"expected {self.num_envs} seeds, got {len(seeds)}"
                raise ConfigError(msg, where=f"{_WHERE}.reset", field="seed")
        infos = []
        for i, env in enumerate(self.envs):
            obs, info = env.reset(seed=seeds[i], options=options)
            self._start_episode(i, obs)
            infos.append(info)
        self._autoreset[:] = False
        self._terminations[:] = False
        self._truncations[:] = False
        return self._obs.copy(), batch_infos(infos)

    def step(self, actions: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray,
                                                 np.ndarray, dict[str, Any]]:
        """Step every robot: robots whose episode ended last step reset instead (NEXT_STEP)."""
        actions = np.asarray(actions)
        if actions.shape != self.action_space.shape:
            msg = f"expected an array of shape {self.action_space.shape}, got {actions.shape}"
            raise ConfigError(msg, where=f"{_WHERE}.step", field="actions")
        resetting = self._autoreset
        driven = self._batched & ~resetting
        commands = np.zeros((2, self.num_envs))
        for k in np.flatnonzero(driven):
            commands[:, k] = self.envs[k]._command(actions[k])
        batch, dt = self._batch, self.config.time_step
        batch.step(commands[0], commands[1], dt, driven)
        scale_scans(self.config, batch.scans, self._obs)  # other robots' rows are rewritten
        infos = []
        for i, env in enumerate(self.envs):
            if resetting[i]:
                obs, info = env.reset()
                self._start_episode(i, obs)
                reward, terminated, truncated = 0.0, False, False
            elif driven[i]:
                reward, terminated, truncated, info = self._conclude(i, commands[:, i])
            else:
                obs, reward, terminated, truncated, info = env.step(actions[i])
                self._obs[i] = obs
            self._rewards[i] = reward
            self._terminations[i], self._truncations[i] = terminated, truncated
            infos.append(info)
        self._autoreset = self._terminations | self._truncations
        return (self._obs.copy(), self._rewards.copy(), self._terminations.copy(),
                self._truncations.copy(), batch_infos(infos))

    def close_extras(self, **kwargs: Any) -> None:
        """Close every robot's env (and so its simulators)."""
        for env in self.envs:
            env.close()

    # -- internals -----------------------------------------------------------------------------

    def _start_episode(self, i: int, obs: np.ndarray) -> None:
        """Robot ``i`` was reset: take its first observation and bind its simulator."""
        self._obs[i] = obs
        self._elapsed[i] = 0.0
        backend = self.envs[i].backend
        assert isinstance(backend, SimBackend)  # __init__ refuses other backends
        sim = backend.simulator
        self._batched[i] = SimulatorBatch.batchable(sim)
        if self._batched[i]:
            self._batch.bind(i, sim)

    def _conclude(self, i: int, command: np.ndarray) -> tuple[float, bool, bool, dict[str, Any]]:
        """Robot ``i``'s step after the batch drove it: its env scores it, as in its own step."""
        env, batch = self.envs[i], self._batch
        backend = env.backend
        assert isinstance(backend, SimBackend)
        sim = backend.simulator
        self._elapsed[i] += self.config.time_step
        transition = Transition(batch.scans[i].copy(), sim.pose, bool(batch.collided[i]),
                                sim.collision_count, self._elapsed[i], None,
                                dynamic_collision=sim.last_contact_dynamic,
                                dynamic_collision_count=sim.dynamic_collision_count)
        reward, terminated, truncated, info = env._conclude(transition)
        v, w = (float(c) for c in command)
        fill_goal_action(self.config, self._obs[i], *env._believed(transition), v, w)
        return reward, terminated, truncated, info


def _check_worlds(worlds: Sequence[str], field: str) -> None:
    """Every world must exist now: a vector env would otherwise fail at some later reset."""
    for world in worlds:
        try:
            resolve_world(world)
        except WorldError as err:
            msg = f"expected a shipped world name (world list) or a .world file, got {world!r}"
            raise ConfigError(msg, where=_WHERE, field=field) from err



def batch_infos(infos: Sequence[dict[str, Any]]) -> dict[str, Any]:
    """The vector info of per-robot infos, as ``SyncVectorEnv`` builds it robot by robot.

    Every key becomes an array over the robots, with a bool mask ``_key`` of the robots that
    have it: ints, floats, bools and numpy numbers an array of the first value's type (0 where
    missing), numpy arrays a stacked array, dicts a vector info of their own, anything else an
    object array (None where missing). Built a key at a time: gymnasium's ``_add_info`` costs
    about as much per robot as the batched step itself.
    """
    size = len(infos)
    out: dict[str, Any] = {}
    for key in dict.fromkeys(k for info in infos for k in info):  # first-seen order
        have = [i for i, info in enumerate(infos) if key in info]
        values = [infos[i][key] for i in have]
        first = values[0]
        array: Any
        if isinstance(first, dict):
            subs: list[dict[str, Any]] = [{} for _ in range(size)]
            for i, value in zip(have, values, strict=True):
                subs[i] = value
            array = batch_infos(subs)
        else:
            if type(first) in (int, float, bool) or isinstance(first, np.number):
                array = np.zeros(size, dtype=type(first))
            elif isinstance(first, np.ndarray):
                array = np.zeros((size, *first.shape), dtype=first.dtype)
            else:
                array = np.full(size, fill_value=None, dtype=object)
            for i, value in zip(have, values, strict=True):
                array[i] = value
        mask = np.zeros(size, dtype=np.bool_)
        mask[have] = True
        out[key], out[f"_{key}"] = array, mask
    return out
