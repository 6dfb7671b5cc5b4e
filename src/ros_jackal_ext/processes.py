"""Child processes that do not outlive their parent: the one home of ``PR_SET_PDEATHSIG``.

The training supervisor (learner and actors) and the ROS launcher (roslaunch) start children in
their own sessions, so a terminal's Ctrl-C reaches the parent alone; a ``kill -9`` of the parent
must still not leave them running. Linux's parent-death signal does that: the kernel sends the
child a signal when its parent thread dies, whatever the child is doing (a Python signal handler
would wait for a long C call to return; SIGKILL does not).
"""

from __future__ import annotations

import contextlib
import ctypes
import os
import signal
from collections.abc import Callable

__all__ = ["die_with_parent", "parent_death_signal"]

_PR_SET_PDEATHSIG = 1
"""prctl option (linux/prctl.h)."""


def _set_parent_death_signal(sig: int) -> None:
    """Ask the kernel for ``sig`` when our parent dies.

    A no-op where glibc's ``prctl`` is missing (not Linux); the parent's own shutdown then has to
    stop its children.
    """
    with contextlib.suppress(OSError):
        ctypes.CDLL("libc.so.6", use_errno=True).prctl(_PR_SET_PDEATHSIG, int(sig))


def die_with_parent() -> None:
    """In a child between fork and exec (``Popen(preexec_fn=...)``): SIGTERM it if we die first."""
    _set_parent_death_signal(signal.SIGTERM)


def parent_death_signal(sig: int) -> Callable[[], None]:
    """A ``preexec_fn`` that sends the child ``sig`` when the calling process dies, with no gap.

    The kernel only signals a death *after* the prctl: if the parent died between fork and prctl
    the child is already reparented, so it compares its parent with the pid of the process that
    made this function and signals itself at once.
    """
    parent = os.getpid()

    def in_child() -> None:
        _set_parent_death_signal(sig)
        if os.getppid() != parent:
            os.kill(os.getpid(), sig)

    return in_child
