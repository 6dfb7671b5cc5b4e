"""configs/td3_extended_dr.yaml: the fast configuration with the realistic domain randomization."""

from __future__ import annotations

import numpy as np

from ros_jackal_ext.paths import configs_dir
from ros_jackal_ext.sim.randomization import parse_randomization
from ros_jackal_ext.training.actor import episode_seed, make_env
from ros_jackal_ext.training.config import load_run_config


def test_dr_config_is_the_fast_config_with_the_realistic_preset() -> None:
    fast = load_run_config(configs_dir() / "td3_extended_fast.yaml")
    dr = load_run_config(configs_dir() / "td3_extended_dr.yaml")
    assert (dr.td3, dr.training, dr.actors) == (fast.td3, fast.training, fast.actors)
    kwargs = dict(dr.env.kwargs)
    assert kwargs.pop("domain_randomization") == "realistic"
    assert kwargs == fast.env.kwargs
    assert (dr.env.worlds, dr.env.seed, dr.env.env_id) == (fast.env.worlds, fast.env.seed,
                                                          fast.env.env_id)
    assert parse_randomization("realistic").enabled


def test_dr_config_actors_draw_imperfections_per_episode() -> None:
    config = load_run_config(configs_dir() / "td3_extended_dr.yaml")
    env = make_env(config)
    try:
        draws = []
        for episode in range(3):
            obs, _ = env.reset(seed=episode_seed(config.env.seed, 0, episode),
                               options={"world": "world_0.world"})
            assert np.isfinite(obs).all()
            draws.append(env.unwrapped.imperfections)
            obs, *_ = env.step(env.action_space.sample())
            assert np.isfinite(obs).all()
        assert all(d is not None for d in draws)
        assert len(set(draws)) == 3
    finally:
        env.close()
