"""Without ../shared, the reference-world tests are deselected, not skipped, and the rest run."""

import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_reference_world_tests_are_deselected_without_shared(tmp_path):
    env = {**os.environ, "ROS_JACKAL_EXT_SHARED": str(tmp_path / "no_shared")}
    done = subprocess.run(
        [sys.executable, "-m", "pytest", "test/sim/test_sdf.py", "test/sim/test_sdf_fixtures.py",
         "-q", "-rs", "-p", "no:cacheprovider"],
        cwd=ROOT, env=env, capture_output=True, text=True, timeout=300, check=False)
    tail = done.stdout.strip().splitlines()[-1]
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    assert "deselected" in tail, tail
    assert "skipped" not in tail, tail  # nothing is counted as run that did not run
    assert "SKIPPED" not in done.stdout
