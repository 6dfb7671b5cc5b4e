"""What a real driver's scan can hold (inf, NaN, -inf) never reaches the network as NaN or inf."""

from __future__ import annotations

import numpy as np
import pytest

from ros_jackal_ext.envs.env_config import EnvConfig
from ros_jackal_ext.envs.observation import NUM_BEAMS, build_observation
from ros_jackal_ext.sim.geometry import Pose2D


@pytest.mark.parametrize("clip", [5.0, 2.5])
def test_inf_and_nan_read_as_laser_clip_and_minus_inf_as_zero(clip):
    config = EnvConfig(laser_clip=clip)
    scan = np.full(NUM_BEAMS, 1.0, dtype=np.float32)
    scan[0], scan[1], scan[2], scan[3], scan[4] = np.inf, np.nan, -np.inf, 30.0, -0.5
    obs = build_observation(config, scan, Pose2D(0.0, 0.0, 0.3), 4.0, -2.0, 0.5, -1.0)
    assert np.isfinite(obs).all()
    assert obs[0] == obs[1] == obs[3] == 1.0  # laser_clip -> +1
    assert obs[2] == obs[4] == -1.0  # 0 m -> -1
    assert obs[5] == pytest.approx(2.0 / clip - 1.0)


def test_random_broken_scans_stay_finite_and_in_range():
    rng = np.random.default_rng(0)
    config = EnvConfig()
    specials = np.array([np.inf, -np.inf, np.nan, 0.0, 1e30, -1e30], dtype=np.float32)
    for _ in range(200):
        scan = rng.uniform(0.0, 30.0, NUM_BEAMS).astype(np.float32)
        pick = rng.random(NUM_BEAMS) < 0.3
        scan[pick] = rng.choice(specials, pick.sum())
        obs = build_observation(config, scan, Pose2D(0.0, 0.0, 0.0), 1.0, 1.0, 0.0, 0.0)
        assert np.isfinite(obs).all()
        assert obs[:NUM_BEAMS].min() >= -1.0
        assert obs[:NUM_BEAMS].max() <= 1.0
