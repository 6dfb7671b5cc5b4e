"""Child processes that do not outlive their parent: the one home of ``PR_SET_PDEATHSIG``.

The training supervisor (learner and actors) and the ROS launcher (roslaunch) start children in
their own sessions, so a terminal's Ctrl-C reaches the parent alone; a ``kill -9`` of the parent
must still not leave them running. Linux's parent-death signal does that: the kernel sends the
child SIGTERM when its parent thread dies.
"""

from __future__ import annotations

import signal

__all__ = ["die_with_parent"]

_PR_SET_PDEATHSIG = 1
"""prctl option (linux/prctl.h)."""


def die_with_parent() -> None:
    """In a child between fork and exec (``Popen(preexec_fn=...)``): SIGTERM it if we die first.

    A no-op where glibc's ``prctl`` is missing (not Linux); the parent's own shutdown then has to
    stop its children.
    """
    try:
        import ctypes

        ctypes.CDLL("libc.so.6", use_errno=True).prctl(_PR_SET_PDEATHSIG, signal.SIGTERM)
    except OSError:
        pass
