"""``ros_jackal_ext <command>``: one entry point for every user-facing tool.

Each area's subcommands live in its commands module (``sim/commands.py``,
``evaluation/commands.py``, ``training/commands.py``), which registers them through an
``add_parser(subparsers)`` function that sets ``func`` (a callable taking the parsed args and
returning an exit code). Only these modules are imported to build the parser: they import light
modules at their top, and each handler imports the domain module it drives (torch, numba,
matplotlib and rospy come with those), so ``--help`` stays fast.

Like a Unix tool, a command whose output pipe closes (``ros_jackal_ext world list | head``)
exits quietly with 141 (128 + SIGPIPE, what a shell reports for ``cat`` there), not with a
``BrokenPipeError`` traceback.
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys
from collections.abc import Sequence

from ros_jackal_ext.errors import RosJackalExtError

__all__ = ["build_parser", "main"]

# module path -> registers its area's subcommands, in the order --help lists them
COMMAND_MODULES: tuple[str, ...] = (
    "ros_jackal_ext.sim.commands",  # world
    # score, evaluate, compare, analyze, model, paths, barn, dynamic-sets, robustness
    "ros_jackal_ext.evaluation.commands",
    "ros_jackal_ext.training.commands",  # train, learner, actor, plot-curves, difficulty
)
EXIT_BROKEN_PIPE = 141
"""128 + SIGPIPE: the status a shell reports for a tool whose reader went away."""


def build_parser() -> argparse.ArgumentParser:
    """The top-level parser; each module in COMMAND_MODULES adds its own subcommands."""
    parser = argparse.ArgumentParser(
        prog="ros_jackal_ext",
        description="Mapless LiDAR navigation for the Jackal with TD3 (thesis reproduction).",
    )
    subparsers = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for module in COMMAND_MODULES:
        importlib.import_module(module).add_parser(subparsers)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run a subcommand; user errors print one clear line and exit 2."""
    parser = build_parser()
    command = "?"
    try:
        args = parser.parse_args(argv)
        command = args.command
        code = int(args.func(args) or 0)
        sys.stdout.flush()  # a closed pipe shows here, inside the handler, not at exit
    except BrokenPipeError:
        _silence_stdout()
        return EXIT_BROKEN_PIPE
    except RosJackalExtError as err:
        print(f"ros_jackal_ext {command}: error: {err}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130
    return code


def _silence_stdout() -> None:
    """Point stdout at /dev/null so the interpreter's final flush cannot raise again.

    The recipe of Python's ``signal`` documentation (note on SIGPIPE).
    """
    try:
        fileno = sys.stdout.fileno()
    except (AttributeError, OSError, ValueError):  # replaced by a stream without a descriptor
        return
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, fileno)
    os.close(devnull)


if __name__ == "__main__":
    sys.exit(main())
