"""``EnvConfig``: the env's keyword arguments, ros_jackal's names and meanings plus the task's.

Defaults are the thesis's extended run (``model/config.yaml`` of Extended-ROS-Jackal-Environment,
see extended_notes.md §7), which are also ros_jackal's ``configs/e2e_default_TD3.yaml`` values
except max_step (400 there). Keyword arguments are validated with :func:`ros_jackal_ext.config.
from_dict`, so a typo is an error that names the key and suggests the nearest one.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from ros_jackal_ext.config import from_dict, spec
from ros_jackal_ext.envs.dynamic_obstacles import DynamicObstaclesSpec, parse_dynamic_obstacles
from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.sim.randomization import DomainRandomization, parse_randomization

__all__ = ["EnvConfig", "env_config"]


@dataclass(frozen=True)
class EnvConfig:
    """Arguments of ``MotionControlContinuousLaser`` (units: m, s, rad, m/s, rad/s)."""

    world_name: str = spec("world_0.world", doc="world used when ``worlds`` is empty")
    """A name in worlds/ (``world_3``, ``barn/world_7.world``) or a .world path."""
    init_position: tuple[float, float, float] = spec(
        (-2.0, 3.0, 1.57), doc="fixed task's start (x, y, yaw), world frame")
    goal_position: tuple[float, float, float] = spec(
        (0.0, 10.0, 0.0), doc="fixed task's goal, relative to init_position (x, y); yaw as given")
    """Upstream's BARN task: (-2, 3, 1.57) -> the world point (-2, 13)."""
    max_step: int = spec(420, doc="steps before the episode is truncated", low=1,
                         high=1_000_000)
    """At most a million steps (55 h at 5 Hz): past that a value is a typo, not an episode."""
    time_step: float = spec(0.2, doc="simulated seconds each action is applied (5 Hz)",
                            low=1e-3, high=10.0)
    slack_reward: float = spec(0.0, doc="reward added every step")
    failure_reward: float = spec(0.0, doc="reward when an episode ends without success")
    success_reward: float = spec(20.0, doc="reward on reaching the goal")
    collision_reward: float = spec(-1.0, doc="reward on a step that touched an obstacle")
    goal_reward: float = spec(1.0, doc="reward per metre of progress towards the goal")
    clearance_reward: float = spec(0.0, doc="reward per step at zero laser range, growing "
                                   "linearly from 0 at clearance_distance (0: eq. 4.1 as is)",
                                   high=0.0)
    clearance_distance: float = spec(0.3, doc="laser range below which clearance_reward is "
                                     "charged (m)", low=0.0, low_open=True)
    safety_margin: float = spec(0.0, doc="m: a step whose scan shows a return this close to "
                                "the footprint ends the episode as a contact would (0: off)",
                                low=0.0)
    """Training only (the evaluation env never sets it): the BARN model's failures clip a
    cylinder at speed, and a contact that ends the episode at a margin teaches it to keep one."""
    max_collision: int = spec(1, doc="contact events that terminate the episode", low=1)
    laser_clip: float = spec(5.0, doc="ranges beyond this read as this (m)", low=0.0,
                             low_open=True)
    min_v: float = spec(-1.0, doc="least linear velocity command (m/s)", low=-10.0, high=10.0)
    max_v: float = spec(2.0, doc="greatest linear velocity command (m/s)", low=-10.0, high=10.0)
    """Velocity bounds within 10 m/s and 10 rad/s: five times a Jackal's limits (2 m/s, 4 rad/s
    in jackal_control's control.yaml), far past any ground robot this env models."""
    min_w: float = spec(-3.14, doc="least angular velocity command (rad/s)", low=-10.0,
                        high=10.0)
    max_w: float = spec(3.14, doc="greatest angular velocity command (rad/s)", low=-10.0,
                        high=10.0)
    task: str = spec("randomized", doc="start/goal per episode", choices=("randomized", "fixed"))
    """``randomized``: thesis §3.1.1 pair drawn at every reset ("extended"); ``fixed``:
    init_position -> init_position + goal_position every episode ("non-extended")."""
    worlds: tuple[str, ...] = spec((), doc="worlds drawn uniformly at each reset")
    success_radius: float = spec(0.5, doc="distance to the goal that counts as arrival (m)",
                                 low=0.0, low_open=True)
    """0.5 m is the thesis text; the thesis's code used 2.0 m and ros_jackal uses 0.4 m."""
    task_min_distance: float = spec(8.0, doc="randomized task: least |start - goal| (m)", low=0.0)
    task_max_distance: float = spec(11.0, doc="randomized task: greatest |start - goal| (m)",
                                    low=0.0)
    task_clearance: float = spec(1.7, doc="randomized task: least distance from start and goal "
                                 "to every obstacle surface, walls included (m)", low=0.0)
    task_path_radius: float = spec(0.215, doc="randomized task: radius of the disk that must "
                                   "fit along a start-goal path (m)", low=0.0)
    """Half the Jackal's 0.43 m width: the inscribed disk of the footprint (see envs/tasks.py)."""
    task_max_tries: int = spec(100_000, doc="randomized task: candidate pairs before giving up",
                               low=1)
    domain_randomization: str | dict[str, Any] | None = spec(  # noqa: RUF009 (a field)
        None, doc="sim-to-real imperfections drawn per episode: a preset (none, mild, "
        "realistic, harsh) or a dict of ranges (sim/randomization.py)")
    """None and ``none`` keep the perfect simulator. A dict may start from a ``preset`` and set
    dotted or nested keys (``{"preset": "realistic", "lidar": {"dropout": 0.05}}``), each a
    number or ``[low, high]``; see :func:`~ros_jackal_ext.sim.randomization.parse_randomization`.
    """
    dynamic_obstacles: int | dict[str, Any] | None = spec(  # noqa: RUF009 (a field)
        None, doc="moving obstacles drawn at every reset: a count or a dict with keys count, "
        "radius, speed, motion, appear_rate, disappear_rate (envs/dynamic_obstacles.py)")
    """None (and 0) keep the static env. Each number is a value or ``[lo, hi]``; see
    :func:`~ros_jackal_ext.envs.dynamic_obstacles.parse_dynamic_obstacles` for the defaults."""

    def __post_init__(self) -> None:
        parse_dynamic_obstacles(self.dynamic_obstacles)  # errors name the key
        parse_randomization(self.domain_randomization)  # errors name the key
        for low, high, equal_ok in (("min_v", "max_v", False), ("min_w", "max_w", False),
                                    ("task_min_distance", "task_max_distance", True)):
            lo, hi = getattr(self, low), getattr(self, high)
            if hi < lo or (hi == lo and not equal_ok):
                relation = ">=" if equal_ok else ">"
                msg = f"expected a value {relation} {low} ({lo:g}), got {hi!r}"
                raise ConfigError(msg, where="EnvConfig", field=high)

    @property
    def randomization(self) -> DomainRandomization:
        """``domain_randomization``, validated (no imperfection when it is None)."""
        return parse_randomization(self.domain_randomization)

    @property
    def dynamic(self) -> DynamicObstaclesSpec | None:
        """``dynamic_obstacles``, validated (None: no moving obstacles)."""
        return parse_dynamic_obstacles(self.dynamic_obstacles)

    @property
    def world_list(self) -> tuple[str, ...]:
        """The worlds an episode may use: ``worlds``, or just ``world_name``."""
        return self.worlds or (self.world_name,)


def env_config(kwargs: dict[str, Any], where: str = "MotionControlContinuousLaser") -> EnvConfig:
    """Validate the env's keyword arguments into an :class:`EnvConfig`.

    Raises:
        ConfigError: an unknown key, a mistyped value or a value out of range (named).
    """
    return from_dict(EnvConfig, kwargs, where=where)
