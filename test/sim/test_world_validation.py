"""Hostile and broken world files are WorldErrors naming the model and field (issue 12, 10)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from ros_jackal_ext.errors import WorldError
from ros_jackal_ext.sim.sdf import load_world

BOX = """<?xml version="1.0"?>
<sdf version="1.6"><world name="default">
  <model name="{name}"><static>true</static><pose>{pose}</pose>
    <link name="link"><collision name="c"><geometry>{geometry}</geometry></collision></link>
  </model>
</world></sdf>
"""


def _world(tmp_path: Path, *, name: str = "crate", pose: str = "1 2 0 0 0 0",
           geometry: str = "<box><size>1 1 1</size></box>") -> Path:
    path = tmp_path / f"{name}.world"
    path.write_text(BOX.format(name=name, pose=pose, geometry=geometry))
    return path


def test_a_good_world_still_loads(tmp_path: Path) -> None:
    world = load_world(_world(tmp_path))
    assert len(world.boxes) == 1
    assert world.boxes[0].x == 1.0


@pytest.mark.parametrize("pose", ["nan 2 0 0 0 0", "1 inf 0 0 0 0", "1 2 0 0 0 -inf",
                                  "1e30 2 0 0 0 0"])
def test_a_non_finite_or_absurd_pose_names_the_model(tmp_path: Path, pose: str) -> None:
    with pytest.raises(WorldError, match=r"crate\.world: model\[crate\]/pose: expected 6 finite "
                                         r"numbers within \+-10000"):
        load_world(_world(tmp_path, pose=pose))


@pytest.mark.parametrize(("geometry", "field"), [
    ("<box><size>-1 1 1</size></box>", r"box/size\[x\]"),
    ("<box><size>1 0 1</size></box>", r"box/size\[y\]"),
    ("<box><size>1 1 nan</size></box>", "box/size"),
    ("<cylinder><radius>-0.5</radius><length>1</length></cylinder>", "cylinder/radius"),
    ("<cylinder><radius>0.5</radius><length>9e9</length></cylinder>", "cylinder/length"),
])
def test_negative_zero_or_absurd_sizes_name_the_model_and_field(tmp_path: Path, geometry: str,
                                                                field: str) -> None:
    with pytest.raises(WorldError, match=rf"model\[crate\]/link::c/{field}: expected"):
        load_world(_world(tmp_path, geometry=geometry))


def test_a_zero_scale_is_a_zero_size(tmp_path: Path) -> None:
    path = _world(tmp_path)
    text = path.read_text().replace(
        "</world>", "<state world_name='default'><model name='crate'><scale>0 1 1</scale>"
                    "</model></state></world>")
    path.write_text(text)
    with pytest.raises(WorldError, match=r"box/size\[x\]: expected a size in \(0, 10000\] m, "
                                         r"got 0\.0"):
        load_world(path)


XXE = """<?xml version="1.0"?>
<!DOCTYPE sdf [<!ENTITY secret SYSTEM "file:///etc/passwd">]>
<sdf version="1.6"><world name="default"><model name="m">&secret;</model></world></sdf>
"""
BOMB = """<?xml version="1.0"?>
<!DOCTYPE sdf [<!ENTITY a "aaaaaaaaaa"><!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;">
<!ENTITY c "&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;">]>
<sdf version="1.6"><world name="default"><model name="&c;"/></world></sdf>
"""


@pytest.mark.parametrize("text", [XXE, BOMB], ids=["xxe", "entity_expansion"])
def test_xxe_and_entity_bombs_are_refused_with_a_clear_error(tmp_path: Path, text: str) -> None:
    path = tmp_path / "evil.world"
    path.write_text(text)
    with pytest.raises(WorldError, match=r"evil\.world: expected SDF XML without DTD entities "
                                         r"or external references, got EntitiesForbidden"):
        load_world(path)
    done = subprocess.run([sys.executable, "-m", "ros_jackal_ext.cli", "world", "info",
                           str(path)],
                          capture_output=True, text=True, timeout=120, check=False)
    assert done.returncode != 0
    assert "Traceback" not in done.stderr
    assert "EntitiesForbidden" in done.stderr


@pytest.mark.timeout(60)
def test_a_fifo_world_is_refused_not_waited_on(tmp_path: Path) -> None:
    os.mkfifo(tmp_path / "fifo.world")
    with pytest.raises(WorldError, match=r"fifo\.world: expected a regular file, got a FIFO"):
        load_world(tmp_path / "fifo.world")


# ---------------------------------------------------------------- 11: path files
@pytest.mark.parametrize(("text", "message"), [
    ("world: race\npaths: []\n", r"paths\.yaml: paths: expected at least one path, got an "
                                 r"empty list"),
    ("world: race\npaths:\n  - {name: p1, start: [.nan, 0, 0], goal: [1, 1], "
     "optimal_distance: 2}\n", r"paths\.yaml: paths\[0\]\.start\[0\]: expected a finite float, "
                               r"got nan"),
    ("world: race\npaths:\n  - {name: p1, start: [0, 0, 0], goal: [1, .inf], "
     "optimal_distance: 2}\n", r"paths\[0\]\.goal\[1\]: expected a finite float, got inf"),
])
def test_path_files_name_the_file_and_path(tmp_path: Path, text: str, message: str) -> None:
    from ros_jackal_ext.errors import ConfigError
    from ros_jackal_ext.evaluation.path_sets import load_paths

    path = tmp_path / "paths.yaml"
    path.write_text(text)
    with pytest.raises(ConfigError, match=message):
        load_paths(path)


def test_evaluate_with_no_paths_exits_2_in_one_line(tmp_path: Path) -> None:
    path = tmp_path / "paths.yaml"
    path.write_text("world: race\npaths: []\n")
    done = subprocess.run([sys.executable, "-m", "ros_jackal_ext.cli", "evaluate", "--model",
                           "extended", "--paths", str(path), "--out", str(tmp_path / "out")],
                          capture_output=True, text=True, timeout=120, check=False)
    assert done.returncode == 2, done.stderr[-2000:]
    assert "Traceback" not in done.stderr
    assert "expected at least one path" in done.stderr
    assert not (tmp_path / "out").exists()
