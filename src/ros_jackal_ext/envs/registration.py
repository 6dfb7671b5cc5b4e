"""Registers the env ids with gymnasium on ``import ros_jackal_ext`` (string entry points only).

``gym.make_vec(id, num_envs=N, vectorization_mode="vector_entry_point")`` builds the native
vector env (envs/vector.py), which steps all N robots in one call; ``"sync"`` and ``"async"``
still wrap N single envs.

``ros_jackal_ext/MotionControlContinuousLaser-v0`` is the namespaced id; the suffix changes when
the semantics do. ``motion_control_continuous_laser-v0`` is ros_jackal's id, so its configs'
``env_config.env_id`` works unchanged. No ``max_episode_steps``: the env's own ``max_step``
truncates, so a TimeLimit wrapper would be a second, conflicting limit.
"""

from __future__ import annotations

import gymnasium

__all__ = ["ENTRY_POINT", "ENV_IDS", "VECTOR_ENTRY_POINT", "register_envs"]

ENTRY_POINT = "ros_jackal_ext.envs.motion_control:MotionControlContinuousLaser"
VECTOR_ENTRY_POINT = "ros_jackal_ext.envs.vector:MotionControlContinuousLaserVector"
ENV_IDS = ("ros_jackal_ext/MotionControlContinuousLaser-v0", "motion_control_continuous_laser-v0")


def register_envs() -> None:
    """Register every id in :data:`ENV_IDS` (idempotent)."""
    for env_id in ENV_IDS:
        if env_id not in gymnasium.registry:
            gymnasium.register(id=env_id, entry_point=ENTRY_POINT,
                               vector_entry_point=VECTOR_ENTRY_POINT)
