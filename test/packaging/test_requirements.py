"""requirements.txt (what setup.sh installs) and pyproject.toml (what pip reads) cannot drift.

requirements.txt is pyproject.toml's requirements in sections headed by the table they come
from: ``# [project] dependencies`` and ``# [project.optional-dependencies] <extra>``.
"""

import tomllib
from pathlib import Path

from packaging.requirements import Requirement

ROOT = Path(__file__).resolve().parents[2]
DEPENDENCIES = "[project] dependencies"
EXTRA = "[project.optional-dependencies] "


def _sections() -> dict[str, list[str]]:
    """requirements.txt: section header (the comment) -> its requirements, normalised."""
    sections: dict[str, list[str]] = {}
    current = None
    for line in (ROOT / "requirements.txt").read_text(encoding="utf-8").splitlines():
        if line.startswith("# ["):
            current = sections.setdefault(line.removeprefix("# "), [])
        elif line.strip() and not line.startswith("#"):
            assert current is not None, f"requirement {line!r} before any section header"
            current.append(str(Requirement(line)))
    return sections


def _pyproject() -> dict[str, list[str]]:
    """pyproject.toml's requirements under the same headers."""
    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    tables = {DEPENDENCIES: project["dependencies"]}
    tables |= {EXTRA + name: reqs for name, reqs in project["optional-dependencies"].items()}
    return {header: [str(Requirement(r)) for r in reqs] for header, reqs in tables.items()}


def test_requirements_txt_lists_exactly_pyprojects_requirements():
    assert _sections() == _pyproject()


def test_torch_is_pinned_to_the_cpu_release_the_readme_names():
    assert "torch==2.13.0" in _pyproject()[DEPENDENCIES]


def test_there_are_test_and_bench_extras():
    assert {EXTRA + "test", EXTRA + "bench"} <= _pyproject().keys()
