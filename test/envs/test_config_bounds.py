"""Physically absurd env values are refused before any work, naming the file and the key."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
import yaml

from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.training.config import check_run, load_run_config


@pytest.mark.timeout(30)
@pytest.mark.parametrize(("kwargs", "field", "expected"), [
    ({"max_step": 1e11}, "max_step", "in [1, 1e+06]"),
    ({"time_step": 1e-300}, "time_step", "in [0.001, 10]"),
    ({"max_v": 1e9}, "max_v", "in [-10, 10]"),
    ({"dynamic_obstacles": 10**9}, "dynamic_obstacles", "a count in [0, 500]"),
    ({"dynamic_obstacles": {"count": 200_000}}, "dynamic_obstacles.count", "at most 500"),
    ({"dynamic_obstacles": {"speed": 1e9}}, "dynamic_obstacles.speed", "at most 10"),
    ({"dynamic_obstacles": {"radius": 1e6}}, "dynamic_obstacles.radius", "at most 5"),
    ({"dynamic_obstacles": {"appear_rate": 1e12}}, "dynamic_obstacles.appear_rate",
     "at most 100"),
    ({"min_v": 3.0}, "max_v", "expected a value > min_v"),
])
def test_an_absurd_env_value_names_the_file_and_key(tmp_path: Path, kwargs: dict[str, Any],
                                                     field: str, expected: str) -> None:
    path = tmp_path / "run.yaml"
    path.write_text(yaml.safe_dump({"env": {"worlds": ["world_0.world"], "kwargs": kwargs}}))
    with pytest.raises(ConfigError) as err:
        check_run(load_run_config(path), where=path)
    assert str(err.value).startswith(f"{path}: env.kwargs.{field}: ")
    assert expected in str(err.value)


def test_the_largest_sensible_values_still_load(tmp_path: Path) -> None:
    path = tmp_path / "run.yaml"
    kwargs = {"max_step": 1_000_000, "dynamic_obstacles": {"count": 500, "speed": [0.5, 10.0]}}
    path.write_text(yaml.safe_dump({"env": {"worlds": ["world_0.world"], "kwargs": kwargs}}))
    config = load_run_config(path)
    check_run(config, where=path)
    assert config.env.kwargs["max_step"] == 1_000_000
