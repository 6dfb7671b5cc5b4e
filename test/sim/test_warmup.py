"""sim/warmup.py: after it, the env's every simulator path runs without compiling a kernel.

Each step runs in a fresh process, as setup.sh and a sim node do, on the cache they use:
``$NUMBA_CACHE_DIR`` where it is set (CI keeps one, which setup.sh has warmed: then the warm-up
here only loads), else an empty one of the test's own (a cold compile, about 25 s). numba
writes one cache file per compiled signature, so a path the warm-up missed (a kernel, a branch,
an argument type) shows up as a new file in the cache.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

EPISODES = """
import gymnasium as gym
import numpy as np
import ros_jackal_ext  # registers the envs
ENV = "ros_jackal_ext/MotionControlContinuousLaser-v0"
kw = dict(worlds=["world_0", "world_3"], max_step=30, task_min_distance=2.0,
          task_max_distance=4.0)
rng = np.random.default_rng(0)
for extra in ({}, {"domain_randomization": "harsh"},
              {"dynamic_obstacles": {"count": [3, 5],
                                     "motion": ["bounce", "random_walk", "waypoints"]}}):
    env = gym.make(ENV, **kw, **extra)
    env.reset(seed=1)
    for _ in range(30):
        env.step(rng.uniform(-1, 1, 2).astype(np.float32))
vec = gym.make_vec(ENV, num_envs=2, vectorization_mode="vector_entry_point", **kw)
vec.reset(seed=2)
for _ in range(30):
    vec.step(rng.uniform(-1, 1, (2, 2)).astype(np.float32))
"""


def _run(code: list[str], cache: Path) -> None:
    env = {**os.environ, "NUMBA_CACHE_DIR": str(cache)}
    subprocess.run([sys.executable, *code], env=env, check=True, timeout=300,
                   capture_output=True)


def _files(cache: Path) -> dict[str, int]:
    return {str(p.relative_to(cache)): p.stat().st_mtime_ns for p in cache.rglob("*")
            if p.is_file()}


@pytest.mark.slow  # a cold compile where no cache is kept: about 25 s on 2 cores
def test_after_the_warmup_the_env_compiles_nothing(tmp_path: Path) -> None:
    kept = os.environ.get("NUMBA_CACHE_DIR")
    cache = Path(kept) if kept else tmp_path / "numba"
    _run(["-m", "ros_jackal_ext.sim.warmup"], cache)
    warmed = _files(cache)
    assert any(name.endswith(".nbc") for name in warmed)  # it did compile into the cache
    _run(["-c", EPISODES], cache)
    assert _files(cache) == warmed
