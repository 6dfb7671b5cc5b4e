"""A pip install without ROS, as an RL researcher makes one (issue 28).

The working tree's files go to a temporary copy (the build writes nothing into the checkout),
which builds an sdist and from it the wheel (so MANIFEST.in is tested too). The wheel goes into
a fresh venv without system site packages, hence without rospy, run from a directory outside
the checkout: every shipped world, path set and model must come from the installed package.
torch is constrained to this environment's own build (``2.13.0+cpu``), so pip takes the local
CPU file and can never start a CUDA download.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from collections.abc import Iterator
from importlib import metadata
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
INSTALL_TIMEOUT_S = 1200
COMMAND_TIMEOUT_S = 600

pytestmark = [pytest.mark.slow, pytest.mark.timeout(INSTALL_TIMEOUT_S + 4 * COMMAND_TIMEOUT_S)]


def _clean_env() -> dict[str, str]:
    """This environment without what would let the venv see ROS or the checkout."""
    return {key: value for key, value in os.environ.items()
            if not key.startswith(("ROS", "PYTHON", "CMAKE_PREFIX_PATH", "CATKIN"))}


def _run(*argv: str | Path, cwd: Path, timeout: float = COMMAND_TIMEOUT_S
         ) -> subprocess.CompletedProcess[str]:
    return subprocess.run([str(a) for a in argv], cwd=cwd, env=_clean_env(), capture_output=True,
                          text=True, timeout=timeout, check=False)


def _ok(*argv: str | Path, cwd: Path, timeout: float = COMMAND_TIMEOUT_S) -> str:
    proc = _run(*argv, cwd=cwd, timeout=timeout)
    assert proc.returncode == 0, f"{argv}:\n{proc.stdout}\n{proc.stderr}"
    return proc.stdout


def _snapshot(target: Path) -> Path:
    """Copy the working tree's tracked and unignored files (as they are now) to ``target``."""
    listed = subprocess.run(["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
                            cwd=ROOT, capture_output=True, check=True).stdout
    for name in filter(None, listed.decode().split("\0")):
        source = ROOT / name
        if source.is_file():  # listed but deleted in the working tree: skip
            (target / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(source, target / name)
    return target


@pytest.fixture(scope="session")
def venv(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Path]:
    """A venv holding the built wheel and its requirements, removed afterwards."""
    base = tmp_path_factory.mktemp("wheel_install")
    try:
        source = _snapshot(base / "source")
        dist = base / "dist"
        _ok(sys.executable, "-c", "import sys; from setuptools import build_meta; "
            "build_meta.build_sdist(sys.argv[1])", dist, cwd=source)
        (sdist,) = dist.glob("*.tar.gz")
        _ok(sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-w", dist,
            sdist, cwd=base)
        (wheel,) = dist.glob("*.whl")
        constraints = base / "constraints.txt"
        constraints.write_text(f"torch=={metadata.version('torch')}\n", encoding="utf-8")
        env = base / "venv"
        _ok(sys.executable, "-m", "venv", env, cwd=base)
        _ok(env / "bin/python", "-m", "pip", "install", "-q", "-c", constraints, wheel, cwd=base,
            timeout=INSTALL_TIMEOUT_S)
        (base / "work").mkdir()
        yield env
    finally:
        shutil.rmtree(base, ignore_errors=True)


@pytest.fixture
def work(venv: Path) -> Path:
    """The directory commands run in: outside the checkout, beside the venv."""
    return venv.parent / "work"


def _readme_example() -> str:
    """The Python block of README's "Without ROS" section."""
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    section = text.split("\n## Without ROS\n", 1)[1].split("\n## ", 1)[0]
    match = re.search(r"```python\n(.*?)```", section, re.S)
    assert match, "expected a ```python block in README's Without ROS section"
    return match.group(1)


def test_the_venv_has_no_ros_and_the_data_is_the_installed_packages(venv, work):
    out = _ok(venv / "bin/python", "-c", "import importlib.util, ros_jackal_ext.paths as p; "
              "print(importlib.util.find_spec('rospy')); print(p.package_root())", cwd=work)
    spec, root = out.splitlines()
    assert spec == "None"
    assert Path(root) == next(venv.glob("lib/python3*/site-packages")) / "ros_jackal_ext/_data"


def test_the_readme_example_runs_without_importing_ros(venv, work):
    script = _readme_example() + (
        "\nimport sys\n"
        "ros = sorted(m for m in sys.modules if m.partition('.')[0] in "
        "{'rospy', 'rosgraph', 'genpy', 'rosbag'} or m.startswith('ros_jackal_ext.ros.'))\n"
        "assert not ros, ros\n"
        "print(obs.shape)\n")
    out = _ok(venv / "bin/python", "-c", script, cwd=work)
    assert out.split()[0] == "(724,)"


def test_world_paths_and_model_lists_show_the_shipped_files(venv, work):
    worlds = _ok(venv / "bin/ros_jackal_ext", "world", "list", "--names", cwd=work).split()
    assert {"world_0", "world_15", "race", "barn/world_0"} <= set(worlds)
    path_sets = [line.split()[0] for line in
                 _ok(venv / "bin/ros_jackal_ext", "paths", "list", cwd=work).splitlines()]
    assert "race_thesis" in path_sets
    assert "extended_fast" in _ok(venv / "bin/ros_jackal_ext", "model", "list", cwd=work)


def test_a_two_path_evaluate_of_a_shipped_model(venv, work):
    """Two paths of the shipped ``race_thesis`` set (by its bare name) with ``extended_fast``."""
    two = work / "two_paths.yaml"
    _ok(venv / "bin/python", "-c", "import sys; from dataclasses import replace; "
        "from ros_jackal_ext.evaluation.path_sets import format_paths, load_paths; "
        "s = load_paths('race_thesis'); "
        "open(sys.argv[1], 'w').write(format_paths(replace(s, paths=s.paths[:2]), ''))", two,
        cwd=work)
    out = work / "eval"
    _ok(venv / "bin/ros_jackal_ext", "evaluate", "--model", "extended_fast", "--paths", two,
        "--out", out, cwd=work)
    rows = (out / "results.csv").read_text(encoding="utf-8").splitlines()
    assert len(rows) == 3  # header + 2 paths


BARN_FOLDER = """
import shutil, sys, numpy as np
from pathlib import Path
from ros_jackal_ext.paths import resolve_world
folder = Path(sys.argv[1])
(folder / "path_files").mkdir(parents=True)
shutil.copy(resolve_world("barn_challenge_like/world_0"), folder / "world_0.world")
np.save(folder / "path_files/path_0.npy", np.array([[15, 0], [15, 30]]))
"""
"""A BARN-layout folder (world_<i>.world, path_files/path_<i>.npy) of one shipped world."""


def test_barn_runs_a_shipped_model_on_a_barn_folder(venv, work):
    folder = work / "barn_worlds"
    _ok(venv / "bin/python", "-c", BARN_FOLDER, folder, cwd=work)
    _ok(venv / "bin/ros_jackal_ext", "barn", "--model", "barn", "--worlds", folder, "--ids", "0",
        "--out", work / "barn", cwd=work)
    assert (work / "barn/summary.json").is_file()


def test_a_ros_only_option_fails_in_one_line_without_a_traceback(venv, work):
    proc = _run(venv / "bin/ros_jackal_ext", "evaluate", "--model", "extended_fast", "--paths",
                "race_thesis", "--backend", "ros", "--out", work / "ros_only", cwd=work)
    assert proc.returncode != 0
    assert "Traceback" not in proc.stderr + proc.stdout
    (line,) = proc.stderr.splitlines()
    assert "expected ROS 1 (rospy)" in line
    assert "./setup.sh" in line


def test_the_ros_backend_of_the_env_raises_the_same_error(venv, work):
    script = ("import gymnasium as gym, ros_jackal_ext\n"
              "from ros_jackal_ext.errors import RosJackalExtError\n"
              "try:\n"
              "    gym.make('ros_jackal_ext/MotionControlContinuousLaser-v0', backend='ros')\n"
              "except RosJackalExtError as err:\n"
              "    print(err)\n")
    assert "expected ROS 1 (rospy)" in _ok(venv / "bin/python", "-c", script, cwd=work)
