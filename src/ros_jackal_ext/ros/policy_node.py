"""``policy_node``: the nav node (``nav_node.py``) under the name policy.launch gives it.

The deployable node was a bare policy; it is now the navigation stack that ``barn`` and
``evaluate`` measure, with ``~planner none`` by default, so ``policy.launch`` and
``bringup.launch`` drive as before (the same ``~status`` topic, ``/move_base_simple/goal``) and
gain the ``/move_base`` action server.
"""

from __future__ import annotations

from ros_jackal_ext.ros.nav_node import main as nav_main
from ros_jackal_ext.ros.nav_node import resolve_model_path as _resolve_model

__all__ = ["_resolve_model", "main"]


def main(argv: list[str] | None = None) -> int:
    """Entry point of ``scripts/policy_node``."""
    return nav_main(argv, name="policy_node")
