"""The backend registry and SimBackend's errors (envs/backends.py)."""

import importlib

import pytest

from ros_jackal_ext.envs.backends import BACKENDS, Backend, SimBackend, make_backend
from ros_jackal_ext.errors import ConfigError, SimulatorError
from ros_jackal_ext.sim.geometry import Pose2D


@pytest.mark.parametrize("name", sorted(BACKENDS))
def test_every_registered_name_resolves_to_a_backend_class(name):
    module, _, cls = BACKENDS[name].partition(":")
    backend_class = getattr(importlib.import_module(module), cls)
    for method in ("load_world", "reset", "step", "close"):
        assert callable(getattr(backend_class, method)), method


def test_sim_is_built_from_its_name_and_an_instance_passes_through():
    backend = make_backend("sim")
    assert isinstance(backend, SimBackend)
    assert isinstance(backend, Backend)
    assert make_backend(backend) is backend


def test_bad_names_and_options_are_named():
    with pytest.raises(ConfigError, match=r"backend: expected 'sim' or 'ros', got 'gazebo'"):
        make_backend("gazebo")
    with pytest.raises(ConfigError, match="ros_options: expected no ros_options"):
        make_backend("sim", {"node": "/x"})


@pytest.mark.parametrize("call", [lambda b: b.reset(Pose2D(0, 0, 0)),
                                  lambda b: b.step(1.0, 0.0, 0.2)])
def test_driving_before_a_world_is_loaded_is_a_simulator_error(call):
    with pytest.raises(SimulatorError, match=r"SimBackend: world: expected load_world\(\)"):
        call(SimBackend())
