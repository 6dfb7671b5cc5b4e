# The BARN-style test split (worlds/barn/split.yaml 'test'): upstream's task, start (-2, 3) facing
# +y, goal 10 m ahead. optimal_distance is recomputed by test/evaluation/test_paths.py.
description: "BARN test split"
clearance: 0.333  # m, robot disk radius of optimal_distance
paths:
  - name: barn_4
    world: barn/world_4
    start: [-2.000, 3.000, 1.570]  # x m, y m, yaw rad
    goal: [-2.000, 13.000]  # x m, y m
    optimal_distance: 10.294  # m, sim.optimal
  - name: barn_5
    world: barn/world_5
    start: [-2.000, 3.000, 1.570]  # x m, y m, yaw rad
    goal: [-2.000, 13.000]  # x m, y m
    optimal_distance: 10.852  # m, sim.optimal
  - name: barn_20
    world: barn/world_20
    start: [-2.000, 3.000, 1.570]  # x m, y m, yaw rad
    goal: [-2.000, 13.000]  # x m, y m
    optimal_distance: 10.170  # m, sim.optimal
  - name: barn_34
    world: barn/world_34
    start: [-2.000, 3.000, 1.570]  # x m, y m, yaw rad
    goal: [-2.000, 13.000]  # x m, y m
    optimal_distance: 11.283  # m, sim.optimal
  - name: barn_35
    world: barn/world_35
    start: [-2.000, 3.000, 1.570]  # x m, y m, yaw rad
    goal: [-2.000, 13.000]  # x m, y m
    optimal_distance: 10.283  # m, sim.optimal
  - name: barn_40
    world: barn/world_40
    start: [-2.000, 3.000, 1.570]  # x m, y m, yaw rad
    goal: [-2.000, 13.000]  # x m, y m
    optimal_distance: 10.066  # m, sim.optimal
  - name: barn_43
    world: barn/world_43
    start: [-2.000, 3.000, 1.570]  # x m, y m, yaw rad
    goal: [-2.000, 13.000]  # x m, y m
    optimal_distance: 10.012  # m, sim.optimal
  - name: barn_50
    world: barn/world_50
    start: [-2.000, 3.000, 1.570]  # x m, y m, yaw rad
    goal: [-2.000, 13.000]  # x m, y m
    optimal_distance: 10.090  # m, sim.optimal
  - name: barn_51
    world: barn/world_51
    start: [-2.000, 3.000, 1.570]  # x m, y m, yaw rad
    goal: [-2.000, 13.000]  # x m, y m
    optimal_distance: 10.200  # m, sim.optimal
  - name: barn_52
    world: barn/world_52
    start: [-2.000, 3.000, 1.570]  # x m, y m, yaw rad
    goal: [-2.000, 13.000]  # x m, y m
    optimal_distance: 10.346  # m, sim.optimal
