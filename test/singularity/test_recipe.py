"""The Apptainer recipe, checked without apptainer: parse it, and hold every reference to account.

spython parses the standard sections; it folds SCIF app sections (%apprun, %apphelp) into comments,
so those are read from the raw text. Every path the recipe copies or names must exist, %post must be
the README's ./setup.sh and nothing else that installs, and every CLI command the image runs must
answer --help in this checkout. ``make container-check`` builds the recipe for real
(docs/cluster.md).
"""

from __future__ import annotations

import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest
from spython.main.parse.parsers import SingularityParser

REPO = Path(__file__).resolve().parents[2]
RECIPE = REPO / "singularity" / "ros_jackal_ext.def"
IMAGE_ROOT = "/opt/ros_jackal_ext"
CLI = REPO / ".venv" / "bin" / "ros_jackal_ext"
APPS = ("learner", "actor", "evaluate")
NOT_IN_IMAGE = {
    ".ci": "CI configuration",
    ".gitignore": "git metadata",
    "Makefile": "developer shortcuts (container-check runs on the host)",
    "README.md": "documentation",
    "BENCHMARKS.md": "documentation",
    "docs": "documentation",
    "test": "the test suite runs on the host; the image runs %test",
    "bench": "benchmarks run on the host",
    "singularity": "recipe and launchers run on the host (smoke_test.py is copied on its own)",
    "MANIFEST.in": "what a source distribution holds; the image installs from the tree",
    "examples": "stand-alone scripts for users without ROS, run on the host",
    "barn_challenge": "the jackal_helper shim for the BARN Challenge's own container",
}
"""Tracked top-level entries the image deliberately leaves out, and why."""


def sections(text: str) -> dict[str, str]:
    """``{"post": body, "apprun actor": body, ...}`` from the raw recipe (header excluded)."""
    found: dict[str, list[str]] = {}
    current: list[str] | None = None
    for line in text.splitlines():
        match = re.match(r"^%(\w+)(?:\s+(\S+))?\s*$", line)
        if match:
            name = " ".join(part for part in match.groups() if part)
            assert name not in found, f"{RECIPE.name}: %{name}: expected once, got it twice"
            current = found[name] = []
        elif current is not None:
            current.append(line)
    return {name: "\n".join(body).strip() for name, body in found.items()}


@pytest.fixture(scope="module")
def raw() -> dict[str, str]:
    return sections(RECIPE.read_text(encoding="utf-8"))


@pytest.fixture(scope="module")
def parsed() -> SingularityParser:
    return SingularityParser(str(RECIPE))


def commands_of(body: str) -> list[list[str]]:
    """The ``ros_jackal_ext`` command lines in a script body, as argv lists."""
    argvs = []
    for line in body.splitlines():
        words = shlex.split(line, comments=True)
        if words[:1] == ["exec"]:
            words = words[1:]
        if words[:1] == ["ros_jackal_ext"]:
            argvs.append(words)
    return argvs


def test_header_and_standard_sections(parsed: SingularityParser) -> None:
    text = RECIPE.read_text(encoding="utf-8")
    assert re.search(r"^Bootstrap:\s*docker\s*$", text, re.MULTILINE)
    layer = parsed.recipe["spython-base"]
    assert layer.fromHeader == "debian:bookworm-slim"
    env = dict(item.split("=", 1) for item in layer.environ)
    assert env["ROS_HOSTNAME"] == "localhost"
    assert env["ROS_MASTER_URI"] == "http://localhost:11311"
    assert env["PATH"].startswith(f"{IMAGE_ROOT}/.venv/bin:")
    assert layer.cmd == 'exec ros_jackal_ext train "$@"'
    assert layer.labels, "%labels: expected image labels, got none"
    assert layer.test, "%test: expected a smoke test, got none"


def test_environment_sources_the_workspace(raw: dict[str, str]) -> None:
    assert f". {IMAGE_ROOT}/catkin_ws/devel/setup.sh" in raw["environment"].splitlines()[-1]


def test_post_is_the_readme_setup_script_and_nothing_else_installs(raw: dict[str, str]) -> None:
    post = raw["post"].splitlines()
    assert f"cd {IMAGE_ROOT}" in [line.strip() for line in post]
    assert "./setup.sh" in [line.strip() for line in post]
    for line in post:
        assert not re.search(r"\b(apt-get|apt|pip|pip3|catkin_make|rosdep)\s+install\b|"
                             r"\bcatkin_make\b", line), f"%post: second install path: {line!r}"
    readme = REPO / "README.md"
    if readme.exists():  # the README documents the same command
        assert "./setup.sh" in readme.read_text(encoding="utf-8")


def test_files_sources_exist_and_keep_their_paths(parsed: SingularityParser) -> None:
    files = parsed.recipe["spython-base"].files
    assert files, "%files: expected the repository's files, got none"
    for line in files:
        source, dest = line.split()
        assert (REPO / source).exists(), f"%files: {source}: expected a path in the repo"
        assert dest == f"{IMAGE_ROOT}/{source}", f"%files: {source}: copied to {dest}"


def test_every_tracked_top_level_entry_is_copied_or_left_out_on_purpose(
        parsed: SingularityParser) -> None:
    listed = subprocess.run(["git", "ls-files"], cwd=REPO, capture_output=True, text=True,
                            check=False)
    if listed.returncode != 0:
        pytest.skip("not a git checkout")
    top = {path.split("/", 1)[0] for path in listed.stdout.splitlines()}
    copied = {line.split()[0].split("/", 1)[0] for line in parsed.recipe["spython-base"].files}
    forgotten = sorted(top - copied - set(NOT_IN_IMAGE))
    assert not forgotten, (f"{RECIPE.name}: %files: add {forgotten} (or list them in "
                           f"NOT_IN_IMAGE with a reason)")


def test_every_image_path_the_recipe_names_exists_here(raw: dict[str, str]) -> None:
    # After ./setup.sh the checkout has the image's layout: .venv/ and catkin_ws/ included.
    text = "\n".join(body for name, body in raw.items() if name != "files")
    paths = set(re.findall(rf"{IMAGE_ROOT}/([\w./-]+)", text))
    assert paths
    for rel in sorted(paths):
        assert (REPO / rel.rstrip("/")).exists(), f"{RECIPE.name}: {IMAGE_ROOT}/{rel}: missing"


def test_scif_apps_run_their_cli_command(raw: dict[str, str]) -> None:
    for app in APPS:
        assert f"apphelp {app}" in raw, f"%apphelp {app}: missing"
        argvs = commands_of(raw[f"apprun {app}"])
        assert argvs == [["ros_jackal_ext", app, "$@"]], f"%apprun {app}: got {argvs}"


def test_smoke_test_covers_exactly_the_recipe_commands(raw: dict[str, str]) -> None:
    sys.path.insert(0, str(REPO / "singularity"))
    try:
        import smoke_test
    finally:
        sys.path.pop(0)
    run = [argv[1] for argv in commands_of(raw["runscript"])]
    assert set(smoke_test.COMMANDS) == {*run, *APPS}
    assert "smoke_test.py" in raw["test"]


@pytest.mark.parametrize("command", ["train", *APPS])
def test_cli_commands_the_image_runs_exist(command: str) -> None:
    assert CLI.exists(), f"{CLI}: run ./setup.sh first"
    result = subprocess.run([str(CLI), command, "--help"], capture_output=True, text=True,
                            check=False, timeout=120)
    assert result.returncode == 0, result.stderr
    if command == "actor":
        assert "--id" in result.stdout


def test_launchers_parse_and_isolate_actors() -> None:
    run_parallel = REPO / "singularity" / "run_parallel.sh"
    sbatch = REPO / "singularity" / "slurm" / "train.sbatch"
    submit = REPO / "singularity" / "slurm" / "submit.sh"
    for script in (run_parallel, sbatch, submit, REPO / "singularity" / "check_build.sh"):
        subprocess.run(["bash", "-n", str(script)], check=True)
        assert os.access(script, os.X_OK), f"{script}: expected executable"
    for script in (run_parallel, sbatch):
        assert "-n --network=none -p -i" in script.read_text(encoding="utf-8"), script
    header = [line for line in sbatch.read_text(encoding="utf-8").splitlines()
              if line.startswith("#SBATCH")]
    assert "#SBATCH --requeue" in header


def test_run_parallel_says_clearly_when_no_container_runtime_is_installed(tmp_path: Path) -> None:
    image = tmp_path / "fake.sif"
    image.write_bytes(b"")
    env = {"PATH": "/usr/bin:/bin", "HOME": str(tmp_path)}
    result = subprocess.run([str(REPO / "singularity" / "run_parallel.sh"), str(image),
                             str(tmp_path / "buffer"), "2"], env=env, capture_output=True,
                            text=True, check=False)
    assert result.returncode == 2
    assert "neither apptainer nor singularity is on PATH" in result.stderr


def test_run_parallel_rejects_bad_arguments(tmp_path: Path) -> None:
    script = str(REPO / "singularity" / "run_parallel.sh")
    usage = subprocess.run([script], capture_output=True, text=True, check=False)
    assert usage.returncode == 2
    assert "usage:" in usage.stderr
    bad = subprocess.run([script, str(tmp_path / "none.sif"), str(tmp_path), "six"],
                         capture_output=True, text=True, check=False)
    assert bad.returncode == 2
    assert "N_ACTORS: expected a whole number, got 'six'" in bad.stderr
