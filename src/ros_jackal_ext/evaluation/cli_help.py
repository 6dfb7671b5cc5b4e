"""Help texts of the options that evaluate, barn and robustness share: one wording each.

Also ``barn --suite``'s choices, which barn.py checks its settings against: the parser reads them
here without importing barn.
"""

from __future__ import annotations

__all__ = ["BACKEND_HELP", "FORCE_HELP", "MODEL_HELP", "SUITES"]

MODEL_HELP = ("what drives: a shipped model name (`model list`), a policy file (.safetensors), "
              "NAME+dwa (that policy behind the DWA safety shield) or dwa (the classical DWA)")
BACKEND_HELP = ("sim: the simulator in this process (default); ros: the same runs through ROS, "
                "with a private roscore and lock-step sim node that this command starts")
FORCE_HELP = "replace an earlier result directory at --out (a reused one would mix old figures in)"
SUITES = ("static", "dynabarn")
"""``barn --suite``: BARN's 300 static worlds, or DynaBARN's 60 with moving cylinders."""
