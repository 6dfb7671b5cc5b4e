import json
import subprocess
import sys
from pathlib import Path

import pytest

from ros_jackal_ext.cli import main
from ros_jackal_ext.paths import worlds_dir

ROOT = Path(__file__).resolve().parents[1]
EXECUTABLE = Path(sys.executable).parent / "ros_jackal_ext"


def test_info_counts_and_exact_free_area(capsys: pytest.CaptureFixture[str],
                                         tmp_path: Path) -> None:
    # one 2 x 1 box and one r = 0.5 cylinder apart: free area = bounds - 2 - pi/4
    world = tmp_path / "two.world"
    world.write_text(
        "<sdf version='1.6'><world name='default'>"
        "<model name='b'><static>1</static><pose>0 0 0.5 0 0 0</pose><link name='link'>"
        "<collision name='c'><geometry><box><size>2 1 1</size></box></geometry></collision>"
        "</link></model><model name='c'><pose>3 0 0.5 0 0 0</pose><link name='link'>"
        "<collision name='c'><geometry><cylinder><radius>0.5</radius><length>1</length>"
        "</cylinder></geometry></collision></link></model></world></sdf>")
    assert main(["world", "info", str(world)]) == 0
    info = json.loads(capsys.readouterr().out)
    assert info["obstacles"] == 2
    assert info["counts"] == {"box": 1, "cylinder": 1, "static": 1, "dynamic": 1}
    assert info["bounds"] == {"x_min": -1.0, "y_min": -0.5, "x_max": 3.5, "y_max": 0.5}
    assert info["free_area"] == pytest.approx(4.5 * 1.0 - 2.0 - 3.14159265 / 4, abs=1e-3)
    assert info["source"] == str(world)


def test_list_and_unknown_world(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["world", "list", "--names"]) == 0
    names = capsys.readouterr().out.split()
    assert {"world_0", "world_15", "barn/world_59", "race"} <= set(names)
    assert main(["world", "list"]) == 0
    grouped = capsys.readouterr().out.splitlines()
    assert len(grouped) < 20  # one line per folder, not 288 names
    assert any(line.startswith("barn/ (") and "world_0-59" in line for line in grouped)
    top = next(line for line in grouped if line.startswith("worlds/ ("))
    assert "world_0-15" in top
    assert "race" in top
    assert main(["world", "info", "no_such_world"]) == 2
    assert "no_such_world: no such world" in capsys.readouterr().err


def test_render_with_scan(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "scan.png"
    assert main(["world", "render", "world_3", "-o", str(out), "--pose", "-5", "-6", "0.8",
                 "--scan"]) == 0
    assert out.read_bytes()[:4] == b"\x89PNG"
    assert main(["world", "render", "world_3", "-o", str(out), "--scan"]) == 2
    assert "--scan: expected --pose" in capsys.readouterr().err


def test_generate_into_a_folder(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["world", "generate", "--out", str(tmp_path)]) == 0
    assert "world_15.world" in capsys.readouterr().out
    assert (tmp_path / "race.world").read_bytes() == (worlds_dir() / "race.world").read_bytes()


@pytest.mark.skipif(not EXECUTABLE.is_file(), reason="console script not installed")
def test_real_executable() -> None:
    done = subprocess.run([str(EXECUTABLE), "world", "info", "race"], capture_output=True,
                          text=True, check=True, cwd=ROOT, timeout=120)
    assert json.loads(done.stdout)["counts"]["box"] > 60


def test_render_contact_sheet(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "sheet.png"
    assert main(["world", "render", "world_0", "barn/world_1", "race", "-o", str(out),
                 "--columns", "3"]) == 0
    assert out.read_bytes()[:4] == b"\x89PNG"
    assert main(["world", "render", "world_0", "race", "-o", str(out), "--scan"]) == 2
    assert "expected one WORLD" in capsys.readouterr().err


DYNABARN = ROOT.parent / "shared" / "reference_worlds" / "dynabarn"
needs_dynabarn = pytest.mark.skipif(not (DYNABARN / "plugins").is_dir(),
                                    reason=f"no DynaBARN reference worlds at {DYNABARN}")


@needs_dynabarn
def test_info_places_dynabarn_obstacles_at_the_time(capsys: pytest.CaptureFixture[str]) -> None:
    from ros_jackal_ext.sim.gazebo_plugins import read_plugin

    world, plugins = DYNABARN / "world_0.world", DYNABARN / "plugins"
    animation = read_plugin(plugins / "easylibobs_0.so")
    key = animation.keyframes[2]
    for t in (key.time, key.time + animation.length):  # a keyframe, and one loop later
        assert main(["world", "info", str(world), "--plugins", str(plugins),
                     "--time", repr(t)]) == 0
        info = json.loads(capsys.readouterr().out)
        assert info["time"] == t
        assert info["counts"] == {"box": 3, "cylinder": 0, "static": 3, "dynamic": 0}
        moving = {m["name"]: m for m in info["moving"]}
        assert len(moving) == 11
        assert all(name.startswith("easylibobs_") for name in moving)
        assert (moving["easylibobs_0"]["x"], moving["easylibobs_0"]["y"]) == pytest.approx(
            (key.x, key.y), abs=1e-9)
    assert main(["world", "info", str(world), "--plugins", str(plugins), "--time", "-1"]) == 2
    assert "--time: expected a finite time >= 0 s" in capsys.readouterr().err


@needs_dynabarn
def test_render_dynabarn_and_bad_plugins(tmp_path: Path,
                                         capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "dynabarn.png"
    world = str(DYNABARN / "world_1.world")
    assert main(["world", "render", world, "--plugins", str(DYNABARN / "plugins"),
                 "--time", "20", "-o", str(out)]) == 0
    assert out.read_bytes()[:4] == b"\x89PNG"
    assert main(["world", "render", world, "--plugins", str(tmp_path), "-o", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1
    assert f"model[easylibobs_66]: plugin {tmp_path}/easylibobs_66.so: expected an existing" \
        in err[0]
    assert main(["world", "info", world]) == 2
    assert "--plugins DIR" in capsys.readouterr().err
