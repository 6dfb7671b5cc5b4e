"""The native vector env: N robots of ``MotionControlContinuousLaser`` stepped in one call.

``gym.make_vec("ros_jackal_ext/MotionControlContinuousLaser-v0", num_envs=N,
vectorization_mode="vector_entry_point", **env_kwargs)`` builds
:class:`MotionControlContinuousLaserVector`. It returns what a ``gymnasium.vector.SyncVectorEnv``
over N single envs returns, step for step and bit for bit (test/envs/test_vector_env.py), but
drives the robots' simulators as one :class:`~ros_jackal_ext.sim.simulator.SimulatorBatch`
(the motion, collision checks and scans of all robots, and the scans' entries of their
observations, are one numba call over all cores) and scores them with numpy operations over
the robots.

Each robot is a single env, which keeps its own episode: its reset (world, task, moving
obstacles, seeds) is the single env's reset. During an episode the batch drives, the vector env
keeps the episode's bookkeeping (pose, distance to the goal, distance travelled, steps, contact
events, clock) in arrays over the robots, and scores a step with the single env's operations on
them: the same float64 operations in the same order (``math.hypot``, ``math.cos`` and
``math.sin`` per robot, as there), :meth:`~.reward.Reward.batch` for the reward and
:func:`~.observation.fill_goal_actions` for the observation. The single env's own step state is
then its reset's; its next reset starts afresh. The batch's scans see no farther than the
observation, the reward and the safety margin need (:func:`scan_reach`): a range beyond changes
none of them. A robot whose episode drew imperfections (``domain_randomization``) steps through
its single env whole: its noise comes from generators the batch does not run.

Infos are built a key at a time, as ``SyncVectorEnv`` lays them out (:func:`batch_infos`): the
batched robots' values come from the arrays, the others' (resets, unbatched robots) from their
single env's info.

Autoreset is gymnasium 1.x's ``NEXT_STEP`` (``SyncVectorEnv``'s default): the step after an
episode ended resets that robot (``reset()`` without a seed) and returns its first observation
with reward 0 and neither flag set. ``reset(seed=s)`` seeds robot i with ``s + i``.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Iterable, Sequence
from typing import Any, ClassVar

import numpy as np
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from ros_jackal_ext.envs.backends import SimBackend
from ros_jackal_ext.envs.motion_control import MotionControlContinuousLaser
from ros_jackal_ext.envs.observation import OBS_SIZE, fill_goal_actions
from ros_jackal_ext.envs.reward import nearest_ranges
from ros_jackal_ext.errors import ConfigError, WorldError
from ros_jackal_ext.paths import resolve_world
from ros_jackal_ext.sim.geometry import Pose2D
from ros_jackal_ext.sim.lidar import LidarConfig
from ros_jackal_ext.sim.simulator import SimulatorBatch

__all__ = ["MotionControlContinuousLaserVector", "batch_infos", "scan_reach"]

_WHERE = "MotionControlContinuousLaserVector"
_SINGLE_ONLY = ("backend", "ros_options")
"""Single-env keywords the vector env refuses: it drives the in-process simulator only."""
_INFO_KEYS = ("collision", "collided", "time", "success", "goal_position", "world",
              "distance_traveled", "start", "goal", "pose")
"""The keys of a step's info, in the single env's order (``_info``; the test checks it)."""
_DYNAMIC_KEYS = ("dynamic_collision", "dynamic_collision_count")
"""The keys ``_info`` adds after those with moving obstacles."""
_MARGIN_KEY = "margin_breach"
"""The key ``_conclude`` adds last with a safety margin."""
_REACH_GUARD = 0.1
"""m the batch's scans see beyond the farthest range a step compares (:func:`scan_reach`)."""
_new_pose = functools.partial(tuple.__new__, Pose2D)  # Pose2D from an (x, y, yaw) sequence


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
        self._reward = self.envs[0]._reward
        n = num_envs
        self._obs = np.zeros((n, OBS_SIZE), dtype=np.float32)
        # The batch writes the beam entries of the batched robots' observations (scale_scans').
        self._batch = SimulatorBatch(n, LidarConfig(), reach=scan_reach(self.envs[0]),
                                     clip=config.laser_clip, scaled=self._obs)
        self._batched = np.zeros(n, dtype=np.bool_)
        """Robots whose episode the batch drives (the others step through their env)."""
        # The batched episodes' bookkeeping: the single env's _conclude state, over the robots.
        self._xy = np.zeros((n, 2))  # pose (x, y) after the last step
        self._goal_xy = np.zeros((n, 2))
        self._distance = np.zeros(n)  # to the goal, after the last step
        self._traveled = np.zeros(n)
        self._steps = np.zeros(n, dtype=np.int64)
        self._contacts = np.zeros(n, dtype=np.int64)  # contact events (sim.collision_count)
        self._elapsed = np.zeros(n)  # each episode's clock, as SimBackend keeps it
        self._dynamic = np.zeros(n, dtype=np.bool_)  # the info has the moving-obstacle keys
        self._labels = np.full(n, None, dtype=object)  # info["world"], ["start"], ["goal"]
        self._starts = np.full(n, None, dtype=object)
        self._goals = np.full(n, None, dtype=object)
        self._rewards = np.zeros(n, dtype=np.float64)
        self._terminations = np.zeros(n, dtype=np.bool_)
        self._truncations = np.zeros(n, dtype=np.bool_)
        self._autoreset = np.zeros(n, dtype=np.bool_)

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
        cfg = self.config
        resetting = self._autoreset
        driven = self._batched & ~resetting
        # the single env's _command: float(action[k]) clipped to the twist limits
        commands = actions.astype(np.float64)
        v = _clip(commands[:, 0], cfg.min_v, cfg.max_v)
        w = _clip(commands[:, 1], cfg.min_w, cfg.max_w)
        self._batch.step(v, w, cfg.time_step, driven)  # and the driven rows' beam entries
        fast = self._conclude(driven, v, w) if driven.any() else {}
        slow: list[tuple[int, dict[str, Any]]] = []  # the infos of the other robots
        for i in np.flatnonzero(~driven).tolist():
            env = self.envs[i]
            if resetting[i]:
                obs, info = env.reset()
                self._start_episode(i, obs)
                reward, terminated, truncated = 0.0, False, False
            else:
                obs, reward, terminated, truncated, info = env.step(actions[i])
                self._obs[i] = obs
            self._rewards[i] = reward
            self._terminations[i], self._truncations[i] = terminated, truncated
            slow.append((i, info))
        self._autoreset = self._terminations | self._truncations
        return (self._obs.copy(), self._rewards.copy(), self._terminations.copy(),
                self._truncations.copy(), self._infos(driven, fast, slow))

    def close_extras(self, **kwargs: Any) -> None:
        """Close every robot's env (and so its simulators)."""
        for env in self.envs:
            env.close()

    # -- internals -----------------------------------------------------------------------------

    def _start_episode(self, i: int, obs: np.ndarray) -> None:
        """Robot ``i`` was reset: take its first observation, its episode state and its sim."""
        env = self.envs[i]
        self._obs[i] = obs
        backend = env.backend
        assert isinstance(backend, SimBackend)  # __init__ refuses other backends
        sim = backend.simulator
        self._batched[i] = SimulatorBatch.batchable(sim)
        if self._batched[i]:
            self._batch.bind(i, sim)
        pose, goal = env._pose, env._goal
        self._xy[i] = pose.x, pose.y
        self._goal_xy[i] = goal.x, goal.y
        self._distance[i] = env._distance
        self._traveled[i] = env._traveled
        self._steps[i] = env._steps
        self._contacts[i] = 0  # a reset's set_pose clears the simulator's count
        self._elapsed[i] = 0.0
        world = env._world
        self._dynamic[i] = bool(env.scenario.dynamic_obstacles
                                or (world is not None and world.actors))
        self._labels[i] = env._world_label(env._world_name)
        self._starts[i], self._goals[i] = env._start, env._goal

    def _conclude(self, driven: np.ndarray, v: np.ndarray, w: np.ndarray
                  ) -> dict[str, tuple[np.ndarray, np.ndarray]]:
        """Score the batched robots (``driven``) after the batch drove them with (v, w).

        The single env's ``_conclude`` and observation, on arrays over all robots: the
        driven robots' rewards, flags, observation entries and bookkeeping are written; the
        other robots' entries are left to be overwritten (each of them resets or steps its env
        after this, and a reset starts its bookkeeping afresh). Returns the driven robots'
        info values, ``key -> (robots that have the key, values over all robots)``, each
        value array of the type ``SyncVectorEnv`` gives that key when a driven robot has it
        first.
        """
        cfg, batch = self.config, self._batch
        poses = batch.poses
        x, y, yaw = poses[:, 0], poses[:, 1], poses[:, 2]
        moved = _hypot(x - self._xy[:, 0], y - self._xy[:, 1])
        self._xy[:] = poses[:, :2]
        self._traveled += moved
        dx, dy = self._goal_xy[:, 0] - x, self._goal_xy[:, 1] - y
        distance = _hypot(dx, dy)
        progress = self._distance - distance
        self._distance = distance
        self._steps += 1
        self._contacts += batch.new_contacts
        self._elapsed += cfg.time_step
        collided = batch.collided.copy()
        success = distance < cfg.success_radius
        margin = cfg.safety_margin > 0.0
        breach = np.zeros(self.num_envs, dtype=np.bool_)
        if margin:
            for i in np.flatnonzero(driven).tolist():
                breach[i] = self.envs[i]._breaches_margin(batch.scans[i])
        terminated = success | breach | (self._contacts >= cfg.max_collision)
        truncated = ~terminated & (self._steps >= cfg.max_step)
        nearest = nearest_ranges(batch.scans) if self._reward.clearance else None
        self._rewards[:] = self._reward.batch(progress, collided | breach, success,
                                              terminated | truncated, nearest)
        self._terminations[:], self._truncations[:] = terminated, truncated
        fill_goal_actions(cfg, self._obs, slice(None), yaw, dx, dy, v, w)
        size = self.num_envs
        values = (self._contacts.copy(), collided, self._elapsed.copy(), success,
                  _objects(zip(dx.tolist(), dy.tolist(), strict=True), size),
                  self._labels.copy(), self._traveled.copy(), self._starts.copy(),
                  self._goals.copy(), _objects(map(_new_pose, poses.tolist()), size))
        fast = {key: (driven, value) for key, value in zip(_INFO_KEYS, values, strict=True)}
        moving = driven & self._dynamic
        if moving.any():
            hits = np.zeros(size, dtype=np.bool_)
            counts = np.zeros(size, dtype=np.int64)
            for i in np.flatnonzero(moving).tolist():
                sim = self._simulator(i)
                hits[i], counts[i] = sim.last_contact_dynamic, sim.dynamic_collision_count
            fast[_DYNAMIC_KEYS[0]] = (moving, hits)
            fast[_DYNAMIC_KEYS[1]] = (moving, counts)
        if margin:
            fast[_MARGIN_KEY] = (driven, breach)
        return fast

    def _simulator(self, i: int) -> Any:
        backend = self.envs[i].backend
        assert isinstance(backend, SimBackend)  # __init__ refuses other backends
        return backend.simulator

    def _infos(self, driven: np.ndarray, fast: dict[str, tuple[np.ndarray, np.ndarray]],
               slow: list[tuple[int, dict[str, Any]]]) -> dict[str, Any]:
        """The step's vector info, as ``SyncVectorEnv`` builds it from the robots' infos.

        ``fast``: the driven robots' values (:meth:`_conclude`); ``slow``: the other robots'
        infos. Keys in first-seen order over the robots, each array typed by the robot that
        has the key first (:func:`batch_infos`' rules), 0 (None) where a robot lacks it.
        """
        size = self.num_envs
        firsts: list[tuple[int, Iterable[str]]] = list(slow)
        tail = (_MARGIN_KEY,) if _MARGIN_KEY in fast else ()
        for robots, keys in ((driven & ~self._dynamic, _INFO_KEYS + tail),
                             (driven & self._dynamic, _INFO_KEYS + _DYNAMIC_KEYS + tail)):
            if robots.any():
                firsts.append((int(robots.argmax()), keys))
        firsts.sort(key=lambda item: item[0])
        shared: dict[int, tuple[int, np.ndarray, int]] = {}  # per have mask: first, missing
        out: dict[str, Any] = {}
        for key in dict.fromkeys(k for _, keys in firsts for k in keys):
            have_slow = [(i, info[key]) for i, info in slow if key in info]
            have, values = fast.get(key, (None, None))
            first_fast, missing, lacking = size, driven, 0
            if have is not None:
                if id(have) not in shared:
                    missing = ~have
                    shared[id(have)] = (int(have.argmax()) if have.any() else size, missing,
                                        int(np.count_nonzero(missing)))
                first_fast, missing, lacking = shared[id(have)]
            array: Any
            if have_slow and have_slow[0][0] < first_fast:
                first = have_slow[0][1]
                if isinstance(first, dict):  # a nested info: a vector info of its own
                    subs: list[dict[str, Any]] = [{} for _ in range(size)]
                    for i, value in have_slow:
                        subs[i] = value
                    array = batch_infos(subs)
                else:
                    array = _empty(first, size)
                    if have is not None and values is not None:
                        array[have] = values[have]
            else:
                array = values  # _conclude's own array, typed as the driven robots' values
                if lacking > len(have_slow):  # robots with no value for the key: 0 (None)
                    array[missing] = None if array.dtype == object else 0
            if not isinstance(array, dict):
                for i, value in have_slow:
                    array[i] = value
            mask = np.zeros(size, dtype=np.bool_) if have is None else have.copy()
            mask[[i for i, _ in have_slow]] = True
            out[key], out[f"_{key}"] = array, mask
        return out


def scan_reach(env: MotionControlContinuousLaser) -> float:
    """How far the vector env's scans must see for ``env``'s config (m).

    A step compares a range with laser_clip (the observation), clearance_distance (the
    clearance reward, when its weight is not 0) and the safety margin's reach (when set); a
    range beyond the largest changes no observation, reward, flag or info. The scans see
    ``_REACH_GUARD`` further, so that float32 rounding of a clipped range never crosses one.
    """
    cfg = env.config
    reach = cfg.laser_clip
    if cfg.clearance_reward:
        reach = max(reach, cfg.clearance_distance)
    if cfg.safety_margin > 0.0:
        reach = max(reach, env._margin_reach())
    return reach + _REACH_GUARD


def _clip(x: np.ndarray, low: float, high: float) -> np.ndarray:
    """``min(max(x, low), high)`` elementwise, as Python evaluates it (NaN and -0.0 included)."""
    floored = np.where(low > x, low, x)
    clipped: np.ndarray = np.where(high < floored, high, floored)
    return clipped


def _hypot(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """``math.hypot`` elementwise: ``np.hypot`` (the C library's) differs in the last bit."""
    return np.fromiter(map(math.hypot, x.tolist(), y.tolist()), dtype=np.float64,
                       count=len(x))


def _objects(items: Iterable[Any], count: int) -> np.ndarray:
    """An object array of ``count`` items (tuples stay items, not rows)."""
    return np.fromiter(items, dtype=object, count=count)


def _empty(first: Any, size: int) -> np.ndarray:
    """The array ``SyncVectorEnv`` starts an info key with when ``first`` is its first value."""
    if type(first) in (int, float, bool) or isinstance(first, np.number):
        return np.zeros(size, dtype=type(first))
    if isinstance(first, np.ndarray):
        return np.zeros((size, *first.shape), dtype=first.dtype)
    return np.full(size, fill_value=None, dtype=object)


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
            array = _empty(first, size)
            for i, value in zip(have, values, strict=True):
                array[i] = value
        mask = np.zeros(size, dtype=np.bool_)
        mask[have] = True
        out[key], out[f"_{key}"] = array, mask
    return out
