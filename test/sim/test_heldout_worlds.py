"""Held-out worlds: regenerated as committed, new styles, and never named by a training config."""

from pathlib import Path

import pytest
import yaml

from ros_jackal_ext.errors import WorldError
from ros_jackal_ext.paths import configs_dir, resolve_world, worlds_dir
from ros_jackal_ext.sim.sdf import load_world
from ros_jackal_ext.sim.worldgen.custom import LAYOUTS, custom_world, interior
from ros_jackal_ext.sim.worldgen.generate import generate_heldout
from ros_jackal_ext.sim.worldgen.heldout import (
    HELDOUT_LAYOUTS,
    HELDOUT_SEED,
    NEW_STYLES,
    heldout_world,
)
from ros_jackal_ext.sim.worldgen.raster import task_stats

TRAINING_GENERATOR_SEED = 0  # generate_all's default: worlds/world_<k>.world


def test_committed_heldout_worlds_match_the_generator(tmp_path: Path) -> None:
    generate_heldout(tmp_path)
    for file in sorted((tmp_path / "heldout").iterdir()):
        assert file.read_bytes() == (worlds_dir() / "heldout" / file.name).read_bytes(), file.name
    manifest = yaml.safe_load((worlds_dir() / "heldout" / "worlds.yaml").read_text())
    assert manifest["seed"] == HELDOUT_SEED != TRAINING_GENERATOR_SEED
    assert len(manifest["worlds"]) >= 8


def test_heldout_worlds_have_new_styles_and_admit_the_training_task() -> None:
    training_styles = {name for name, _ in LAYOUTS}
    styles = [style for style, _ in HELDOUT_LAYOUTS]
    new = set(styles) - training_styles
    assert len(new) >= 2
    assert new == set(NEW_STYLES)
    for index in range(len(HELDOUT_LAYOUTS)):
        world = heldout_world(index)
        stats = task_stats(world, interior(), seed=index)
        assert stats.clear_fraction >= 0.08, index
        assert stats.pair_fraction >= 0.05, index
        bounds = world.bounds
        assert bounds.width == pytest.approx(17.2, abs=0.01)  # 16 x 16 m inside the C5 ring
        assert bounds.height == pytest.approx(17.2, abs=0.01)


def test_heldout_worlds_differ_from_every_training_world() -> None:
    def layout(world):
        return tuple(sorted((round(s.x, 2), round(s.y, 2)) for s in world.shapes))

    training = {layout(custom_world(i)) for i in range(len(LAYOUTS))}
    heldout = [layout(heldout_world(i)) for i in range(len(HELDOUT_LAYOUTS))]
    assert not training & set(heldout)
    assert len(set(heldout)) == len(heldout)


def _world_files(value, found):
    if isinstance(value, dict):
        for v in value.values():
            _world_files(v, found)
    elif isinstance(value, list):
        for v in value:
            _world_files(v, found)
    elif isinstance(value, str) and (value.endswith(".world") or "world" in value):
        found.append(value)
    return found


@pytest.mark.parametrize("config", sorted(configs_dir().glob("*.yaml")), ids=lambda p: p.name)
def test_no_training_config_names_a_heldout_world_or_seed(config: Path) -> None:
    text = config.read_text()
    data = yaml.safe_load(text)
    assert "heldout" not in text.lower(), config
    assert str(HELDOUT_SEED) not in text, config
    heldout_files = {p.resolve() for p in (worlds_dir() / "heldout").glob("*.world")}
    for name in _world_files(data, []):
        try:
            path = resolve_world(name)
        except WorldError:  # not a world name: any other string
            continue
        assert path.resolve() not in heldout_files, (config, name)


@pytest.mark.parametrize("config", sorted(configs_dir().glob("*.yaml")), ids=lambda p: p.name)
def test_no_training_config_uses_a_dynamic_test_set(config: Path) -> None:
    """Issue 15's dynamic test sets: their world, files, seeds and exact obstacle parameters."""
    import re

    from ros_jackal_ext.envs.dynamic_obstacles import parse_dynamic_obstacles
    from ros_jackal_ext.evaluation.path_sets import CORRIDOR_SPEC, HELDOUT_SPEC, load_paths

    text = config.read_text()
    for name in ("dynamic/corridor", "dynamic_corridor", "dynamic_heldout"):
        assert name not in text, (config, name)
    for tasks in ("dynamic_corridor", "dynamic_heldout"):
        for p in load_paths(tasks).paths:
            assert not re.search(rf"\b{p.seed}\b", text), (config, p.seed)
    kwargs = (yaml.safe_load(text).get("env") or {}).get("kwargs") or {}
    spec = parse_dynamic_obstacles(kwargs.get("dynamic_obstacles"))
    assert spec not in (parse_dynamic_obstacles(CORRIDOR_SPEC),
                        parse_dynamic_obstacles(HELDOUT_SPEC)), config


def test_heldout_world_files_load_with_their_names() -> None:
    world = load_world(resolve_world("heldout/heldout_3"))
    assert world.name == "heldout_3"
    assert world == heldout_world(3)
