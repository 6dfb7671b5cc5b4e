"""Errors with one message format: ``<where>: <field>: expected <what>, got <value>``.

Every error a user can trigger names the file (or source) and the field, says what was expected,
and chains the underlying cause with ``from err``.
"""

from __future__ import annotations

from pathlib import Path

__all__ = [
    "BufferError",
    "ConfigError",
    "RosJackalExtError",
    "SimulatorError",
    "TaskSamplingError",
    "WorldError",
    "format_error",
]


def format_error(where: str | Path | None, field: str | None, message: str) -> str:
    """Build the canonical message ``where: field: message`` (parts that are None are left out)."""
    parts = [str(p) for p in (where, field) if p not in (None, "")]
    parts.append(message)
    return ": ".join(parts)


class RosJackalExtError(Exception):
    """Base class of every error this package raises on purpose."""

    def __init__(self, message: str, *, where: str | Path | None = None, field: str | None = None):
        self.where = where
        self.field = field
        self.message = message
        super().__init__(format_error(where, field, message))


class ConfigError(RosJackalExtError):
    """A YAML config, CLI option or keyword argument is unknown, mistyped or out of range."""


class WorldError(RosJackalExtError):
    """A world file cannot be read, or uses geometry the simulator does not support."""


class SimulatorError(RosJackalExtError):
    """The simulator (in-process or behind ROS) failed or stopped answering."""


class TaskSamplingError(RosJackalExtError):
    """No start/goal pair satisfies the task's constraints in a world."""


class BufferError(RosJackalExtError):  # shadows the builtin on purpose: the buffer-directory domain
    """A file in the shared buffer directory is corrupt, foreign or of the wrong shape."""
