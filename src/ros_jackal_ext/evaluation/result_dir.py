"""Who may write a result directory: a new or empty folder, or an earlier result with --force.

Kept apart from results.py (which imports matplotlib) so that commands can check ``--out``
before any heavy import or any run.
"""

from __future__ import annotations

import shutil
from pathlib import Path

from ros_jackal_ext.errors import ConfigError

__all__ = ["RESULT_MARKERS", "claim_result_dir"]
RESULT_MARKERS = ("meta.json", "runs.csv", "runs.jsonl")
"""Files that only a result directory of ours holds (evaluate/analyze, robustness, barn)."""


def claim_result_dir(out: Path, *, force: bool, command: str) -> None:
    """Make sure ``out`` is a new or empty folder before a command spends any time on runs.

    A reused folder would mix stale figures with new ones. ``--force`` replaces an earlier
    result directory, but only one that has a :data:`RESULT_MARKERS` file: never a folder
    that holds anything else (``--out .`` by mistake).

    Raises:
        ConfigError: naming ``out`` and ``--out`` (or ``--force``).
    """
    if out.exists() and not out.is_dir():
        msg = "expected a folder, got a file"
        raise ConfigError(msg, where=out, field="--out")
    if not out.is_dir() or not any(out.iterdir()):
        return
    ours = any((out / name).is_file() for name in RESULT_MARKERS)
    if not force:
        msg = (f"expected a new or empty folder, got one holding "
               f"{'an earlier result' if ours else 'other files'}; choose another --out"
               + (f" or pass --force to replace it ({command})" if ours else ""))
        raise ConfigError(msg, where=out, field="--out")
    if not ours:
        msg = (f"expected an earlier result directory to replace (one of "
               f"{', '.join(RESULT_MARKERS)}), got a folder holding other files")
        raise ConfigError(msg, where=out, field="--force")
    shutil.rmtree(out)
