"""Through the catkin devel space the package's modules load from their real files.

catkin_ws/src reaches the sources through links; numba keys its cache by each source file's
path, so a sim node that imported through the links compiled every kernel again, cold, in its
first seconds (the setup's warm-up had filled the cache for the real paths).
"""

from __future__ import annotations

import subprocess

import pytest
from rosutil import DEVEL_SETUP, REPO


def test_the_devel_space_imports_the_real_source_files() -> None:
    if not DEVEL_SETUP.is_file():
        pytest.skip("catkin workspace not built (run ./setup.sh)")
    code = "import ros_jackal_ext.sim.lidar as m; print(m.__file__)"
    done = subprocess.run(["bash", "-c", f"source {DEVEL_SETUP} && {REPO}/.venv/bin/python -c "
                           f"'{code}'"], capture_output=True, text=True, timeout=120, check=True)
    assert done.stdout.strip() == str(REPO / "src/ros_jackal_ext/sim/lidar.py")
