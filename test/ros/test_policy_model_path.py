"""The policy node finds the README run's actor by a package-relative path, or says what to do."""

from __future__ import annotations

from pathlib import Path

import pytest

from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.paths import package_root
from ros_jackal_ext.ros.policy_node import _resolve_model


def test_relative_model_paths_start_at_the_package_root() -> None:
    assert _resolve_model("worlds/world_3.world") == package_root() / "worlds/world_3.world"


def test_absolute_paths_are_kept(tmp_path: Path) -> None:
    actor = tmp_path / "actor.safetensors"
    actor.write_bytes(b"")
    assert _resolve_model(str(actor)) == actor


def test_a_missing_actor_names_the_file_and_the_training_command(tmp_path: Path) -> None:
    missing = tmp_path / "nothing.safetensors"
    with pytest.raises(ConfigError, match=r"nothing\.safetensors: ~policy: no such actor file.*"
                                          r"ros_jackal_ext train"):
        _resolve_model(str(missing))


def test_a_model_name_resolves_to_the_shipped_file() -> None:
    assert _resolve_model("extended_fast") == package_root() / "models/extended_fast.safetensors"
    with pytest.raises(ConfigError, match="extended_fast"):  # an unknown name lists what exists
        _resolve_model("no_such_model")
