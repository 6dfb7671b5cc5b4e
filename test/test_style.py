"""The style rules, enforced: ``ruff check`` and strict ``mypy`` pass (settings: pyproject.toml).

They run here so that the README's test command (and CI, which runs it) checks them; a failure
shows the tool's own report.
"""

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _run(*argv: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", *argv], cwd=ROOT, capture_output=True,
                          text=True, timeout=600, check=False)


def test_ruff_passes():
    done = _run("ruff", "check", "src", "test", "bench", "scripts/make_results",
                "scripts/draw_layers")
    assert done.returncode == 0, done.stdout + done.stderr


def test_mypy_strict_passes():
    done = _run("mypy")  # files and strictness from [tool.mypy]
    assert done.returncode == 0, done.stdout + done.stderr
    # a second extension-less script is a second "__main__": checked on its own
    done = _run("mypy", "scripts/draw_layers")
    assert done.returncode == 0, done.stdout + done.stderr
