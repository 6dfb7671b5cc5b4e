"""Which CPU an evaluation ran on, because results are exact only on the same kind of CPU.

The simulator and the policies are deterministic on one machine, but the same weights on another
CPU (Intel Xeon with AMX against AMD EPYC, say) take other GEMM kernels and sum in another order.
Actions then differ in the last bits, and a run that grazed an obstacle on one CPU may clear it
on the other: on 2026-12-21 three of thirteen shipped cards moved by one success or a few score
points between the two kinds (docs/evaluation.md, "Shipped models and model cards"). Cards and
generated tables record the CPU so that a check can demand an exact match where it can expect one.
"""

from __future__ import annotations

import platform
from pathlib import Path

CPUINFO = Path("/proc/cpuinfo")


def cpu_name() -> str:
    """``"<machine> <model name>"``, e.g. ``"x86_64 AMD EPYC"`` (Linux's /proc/cpuinfo).

    Falls back to ``platform.processor()`` where /proc/cpuinfo has no model name.
    """
    model = ""
    try:
        for line in CPUINFO.read_text(errors="replace").splitlines():
            key, _, value = line.partition(":")
            if key.strip() == "model name":
                model = value.strip()
                break
    except OSError:
        pass
    return " ".join(filter(None, (platform.machine(), model or platform.processor()))) or "unknown"
