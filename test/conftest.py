"""Fixtures shared across test packages, and the ``shared`` marker's deselection.

Tests that read ``../shared/reference_worlds`` (the thesis's and BARN's original worlds, kept
beside the repository on CI machines) carry ``@pytest.mark.shared``. Where that folder is absent
they are *deselected* (reported as such), never skipped-as-passed; the behaviours they guard are
also covered by the small worlds under test/data/, so a fresh clone tests them anyway.
"""

import os
from pathlib import Path

import pytest
import torch

from ros_jackal_ext.rl_algos.nets import Actor, NetSizes
from ros_jackal_ext.rl_algos.serialize import save_policy

SHARED = Path(os.environ.get("ROS_JACKAL_EXT_SHARED")
              or Path(__file__).resolve().parents[2] / "shared")
"""../shared beside the repository (ROS_JACKAL_EXT_SHARED overrides it, for the marker's test)."""
REFERENCE_WORLDS = SHARED / "reference_worlds"


INTEGRATION = Path(__file__).resolve().parent / "integration"
"""Every test here starts a real roscore or roslaunch: the ``ros`` tier, marked or not."""


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """Put test/integration in the ``ros`` tier; deselect ``shared`` tests without the folder."""
    for item in items:
        if INTEGRATION in Path(item.path).parents:
            item.add_marker(pytest.mark.ros)
    if REFERENCE_WORLDS.is_dir():
        return
    shared = [item for item in items if item.get_closest_marker("shared") is not None]
    if shared:
        config.hook.pytest_deselected(items=shared)
        items[:] = [item for item in items if item.get_closest_marker("shared") is None]


@pytest.fixture(scope="session")
def random_policy(tmp_path_factory):
    """``random_policy(seed=, hidden=, time_step=)``: a seeded random actor, saved as trained."""

    def write(*, seed: int = 0, hidden: int = 32, time_step: float = 0.2) -> Path:
        torch.manual_seed(seed)
        path = tmp_path_factory.mktemp("policy") / "actor.safetensors"
        save_policy(path, Actor(NetSizes(hidden=hidden)), [-1.0, -3.14], [2.0, 3.14], time_step)
        return path

    return write


@pytest.fixture(scope="session")
def still_policy(tmp_path_factory):
    """An actor whose every weight is 0: tanh(0), the middle of its symmetric box, (0, 0)."""
    actor = Actor(NetSizes(hidden=32))
    with torch.no_grad():
        for param in actor.parameters():
            param.zero_()
    path = tmp_path_factory.mktemp("policy") / "still.safetensors"
    save_policy(path, actor, [-1.0, -3.14], [1.0, 3.14], 0.2)
    return path


@pytest.fixture(scope="session")
def tiny_policy(random_policy):
    """A random-initialised actor (seed 0) of the 5 Hz every model before time_step had."""
    return random_policy()
