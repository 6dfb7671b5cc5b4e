"""The entry point itself: a closed output pipe ends a command quietly, as Unix tools do; a
ROS-only option without ROS and a bare path-set name that is not shipped are one error line."""

import subprocess
import sys

from ros_jackal_ext.cli import EXIT_BROKEN_PIPE, main
from ros_jackal_ext.paths import path_set_names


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



def test_a_ros_only_option_without_rospy_is_one_line_naming_the_set_up(tmp_path):
    """As in a pip install without ROS: rospy hidden, ``--backend ros`` fails in one line."""
    argv = ["evaluate", "--model", "extended_fast", "--paths", "race_thesis", "--backend", "ros",
            "--out", str(tmp_path / "out")]
    script = ("import sys; sys.modules['rospy'] = None\n"  # find_spec('rospy') is then None
              "from ros_jackal_ext.cli import main\n"
              f"sys.exit(main({argv!r}))")
    proc = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                          timeout=120, check=False)
    assert proc.returncode == 2
    assert proc.stdout == ""
    lines = proc.stderr.splitlines()
    assert len(lines) == 1, proc.stderr
    assert "expected ROS 1 (rospy)" in lines[0]
    assert "./setup.sh" in lines[0]
    assert not (tmp_path / "out").exists()


def test_paths_list_names_every_shipped_path_set(capsys):
    assert main(["paths", "list"]) == 0
    listed = [line.split()[0] for line in capsys.readouterr().out.splitlines()]
    assert listed == path_set_names()
    assert "race_thesis" in listed


def test_an_unknown_path_set_name_lists_the_shipped_ones(tmp_path, capsys):
    code = main(["evaluate", "--model", "extended_fast", "--paths", "race_thesiz",
                 "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err
    assert code == 2
    assert len(err.splitlines()) == 1
    assert "'race_thesiz'" in err
    assert "race_thesis" in err.replace("'race_thesiz'", "")
