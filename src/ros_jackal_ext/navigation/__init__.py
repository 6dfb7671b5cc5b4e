"""The navigation stack that scores and ships: driver, mapless planner, recovery (stack.py).

The evaluation runner and the ROS nav node drive the same :class:`~.stack.NavigationStack`, so
what ``barn`` measures is what ``nav_node`` runs. Below ``evaluation/`` and ``ros/``; imports
only ``sim/``, ``envs/``, ``rl_algos/`` (the policy files) and the base modules.
"""

__all__: list[str] = []
