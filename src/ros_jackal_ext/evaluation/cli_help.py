"""Help texts of the options that evaluate, barn and robustness share: one wording each."""

from __future__ import annotations

__all__ = ["BACKEND_HELP", "FORCE_HELP", "MODEL_HELP"]

MODEL_HELP = ("what drives: a shipped model name (`model list`), a policy file (.safetensors), "
              "NAME+dwa (that policy behind the DWA safety shield) or dwa (the classical DWA)")
BACKEND_HELP = ("sim: the simulator in this process (default); ros: the same runs through ROS, "
                "with a private roscore and lock-step sim node that this command starts")
FORCE_HELP = "replace an earlier result directory at --out (a reused one would mix old figures in)"
