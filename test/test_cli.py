"""The entry point itself: a closed output pipe ends a command quietly, as Unix tools do."""

import subprocess
import sys

from ros_jackal_ext.cli import EXIT_BROKEN_PIPE


def _run_into_a_closed_pipe(*argv: str) -> tuple[int, str]:
    """Run ``ros_jackal_ext ARGV`` with stdout a pipe whose reader has gone (``| head`` done)."""
    proc = subprocess.Popen([sys.executable, "-m", "ros_jackal_ext.cli", *argv],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    assert proc.stdout is not None
    assert proc.stderr is not None
    proc.stdout.close()
    err = proc.stderr.read().decode()
    return proc.wait(timeout=120), err


def test_world_list_into_a_closed_pipe_exits_quietly():
    code, err = _run_into_a_closed_pipe("world", "list")
    assert err == ""  # no BrokenPipeError traceback, no "Exception ignored" at exit
    assert code == EXIT_BROKEN_PIPE


def test_score_into_a_closed_pipe_exits_quietly():
    code, err = _run_into_a_closed_pipe("score", "--distance", "1", "--time", "1",
                                        "--collisions", "0", "--optimal", "1")
    assert (code, err) == (EXIT_BROKEN_PIPE, "")

