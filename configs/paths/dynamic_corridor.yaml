# Written by: ros_jackal_ext dynamic-sets (src/ros_jackal_ext/evaluation/path_sets.py)
# 50 corridor tasks, start (-10, y) -> goal (10, y), y in [-2, 2] m per seed.
# Each task's moving obstacles are drawn from [seed, run seed] (evaluate --seed 0: run k draws
# [seed, k]); dynamic_obstacles is the env's keyword (envs/dynamic_obstacles.py).
description: "Dynamic corridor (issue 15): 24 x 8 m, 20 m end to end, 10 crossing cylinders (r 0.2-0.4 m, 0.3-1.0 m/s, bounce) drawn per task seed; never used in training"
world: dynamic/corridor  # default world of every path
clearance: 0.333  # m, robot disk radius of optimal_distance
dynamic_obstacles: {count: 10, radius: [0.2, 0.4], speed: [0.3, 1.0], motion: bounce, appear_rate: 0.0, disappear_rate: 0.0}  # m, m/s, 1/s
paths:
  - name: corridor_1
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151001  # draw of the moving obstacles
    start: [-10.000, 1.919, 0.000]  # x m, y m, yaw rad
    goal: [10.000, 1.919]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_2
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151002  # draw of the moving obstacles
    start: [-10.000, -0.523, 0.000]  # x m, y m, yaw rad
    goal: [10.000, -0.523]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_3
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151003  # draw of the moving obstacles
    start: [-10.000, -0.908, 0.000]  # x m, y m, yaw rad
    goal: [10.000, -0.908]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_4
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151004  # draw of the moving obstacles
    start: [-10.000, 1.650, 0.000]  # x m, y m, yaw rad
    goal: [10.000, 1.650]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_5
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151005  # draw of the moving obstacles
    start: [-10.000, -0.081, 0.000]  # x m, y m, yaw rad
    goal: [10.000, -0.081]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_6
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151006  # draw of the moving obstacles
    start: [-10.000, -1.763, 0.000]  # x m, y m, yaw rad
    goal: [10.000, -1.763]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_7
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151007  # draw of the moving obstacles
    start: [-10.000, 1.326, 0.000]  # x m, y m, yaw rad
    goal: [10.000, 1.326]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_8
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151008  # draw of the moving obstacles
    start: [-10.000, 0.531, 0.000]  # x m, y m, yaw rad
    goal: [10.000, 0.531]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_9
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151009  # draw of the moving obstacles
    start: [-10.000, -0.812, 0.000]  # x m, y m, yaw rad
    goal: [10.000, -0.812]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_10
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151010  # draw of the moving obstacles
    start: [-10.000, 1.887, 0.000]  # x m, y m, yaw rad
    goal: [10.000, 1.887]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_11
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151011  # draw of the moving obstacles
    start: [-10.000, 0.091, 0.000]  # x m, y m, yaw rad
    goal: [10.000, 0.091]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_12
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151012  # draw of the moving obstacles
    start: [-10.000, 0.109, 0.000]  # x m, y m, yaw rad
    goal: [10.000, 0.109]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_13
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151013  # draw of the moving obstacles
    start: [-10.000, -1.868, 0.000]  # x m, y m, yaw rad
    goal: [10.000, -1.868]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_14
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151014  # draw of the moving obstacles
    start: [-10.000, -0.197, 0.000]  # x m, y m, yaw rad
    goal: [10.000, -0.197]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_15
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151015  # draw of the moving obstacles
    start: [-10.000, 1.368, 0.000]  # x m, y m, yaw rad
    goal: [10.000, 1.368]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_16
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151016  # draw of the moving obstacles
    start: [-10.000, 1.011, 0.000]  # x m, y m, yaw rad
    goal: [10.000, 1.011]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_17
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151017  # draw of the moving obstacles
    start: [-10.000, 0.497, 0.000]  # x m, y m, yaw rad
    goal: [10.000, 0.497]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_18
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151018  # draw of the moving obstacles
    start: [-10.000, -0.828, 0.000]  # x m, y m, yaw rad
    goal: [10.000, -0.828]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_19
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151019  # draw of the moving obstacles
    start: [-10.000, -1.055, 0.000]  # x m, y m, yaw rad
    goal: [10.000, -1.055]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_20
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151020  # draw of the moving obstacles
    start: [-10.000, -1.466, 0.000]  # x m, y m, yaw rad
    goal: [10.000, -1.466]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_21
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151021  # draw of the moving obstacles
    start: [-10.000, -1.262, 0.000]  # x m, y m, yaw rad
    goal: [10.000, -1.262]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_22
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151022  # draw of the moving obstacles
    start: [-10.000, 0.800, 0.000]  # x m, y m, yaw rad
    goal: [10.000, 0.800]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_23
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151023  # draw of the moving obstacles
    start: [-10.000, -1.909, 0.000]  # x m, y m, yaw rad
    goal: [10.000, -1.909]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_24
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151024  # draw of the moving obstacles
    start: [-10.000, -1.577, 0.000]  # x m, y m, yaw rad
    goal: [10.000, -1.577]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_25
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151025  # draw of the moving obstacles
    start: [-10.000, -1.968, 0.000]  # x m, y m, yaw rad
    goal: [10.000, -1.968]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_26
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151026  # draw of the moving obstacles
    start: [-10.000, -1.247, 0.000]  # x m, y m, yaw rad
    goal: [10.000, -1.247]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_27
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151027  # draw of the moving obstacles
    start: [-10.000, -1.533, 0.000]  # x m, y m, yaw rad
    goal: [10.000, -1.533]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_28
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151028  # draw of the moving obstacles
    start: [-10.000, -1.212, 0.000]  # x m, y m, yaw rad
    goal: [10.000, -1.212]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_29
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151029  # draw of the moving obstacles
    start: [-10.000, 0.451, 0.000]  # x m, y m, yaw rad
    goal: [10.000, 0.451]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_30
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151030  # draw of the moving obstacles
    start: [-10.000, 1.360, 0.000]  # x m, y m, yaw rad
    goal: [10.000, 1.360]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_31
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151031  # draw of the moving obstacles
    start: [-10.000, 0.295, 0.000]  # x m, y m, yaw rad
    goal: [10.000, 0.295]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_32
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151032  # draw of the moving obstacles
    start: [-10.000, -0.536, 0.000]  # x m, y m, yaw rad
    goal: [10.000, -0.536]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_33
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151033  # draw of the moving obstacles
    start: [-10.000, 1.088, 0.000]  # x m, y m, yaw rad
    goal: [10.000, 1.088]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_34
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151034  # draw of the moving obstacles
    start: [-10.000, -0.825, 0.000]  # x m, y m, yaw rad
    goal: [10.000, -0.825]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_35
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151035  # draw of the moving obstacles
    start: [-10.000, -1.853, 0.000]  # x m, y m, yaw rad
    goal: [10.000, -1.853]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_36
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151036  # draw of the moving obstacles
    start: [-10.000, -0.396, 0.000]  # x m, y m, yaw rad
    goal: [10.000, -0.396]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_37
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151037  # draw of the moving obstacles
    start: [-10.000, 1.191, 0.000]  # x m, y m, yaw rad
    goal: [10.000, 1.191]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_38
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151038  # draw of the moving obstacles
    start: [-10.000, 1.157, 0.000]  # x m, y m, yaw rad
    goal: [10.000, 1.157]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_39
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151039  # draw of the moving obstacles
    start: [-10.000, -1.881, 0.000]  # x m, y m, yaw rad
    goal: [10.000, -1.881]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_40
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151040  # draw of the moving obstacles
    start: [-10.000, 1.740, 0.000]  # x m, y m, yaw rad
    goal: [10.000, 1.740]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_41
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151041  # draw of the moving obstacles
    start: [-10.000, -1.502, 0.000]  # x m, y m, yaw rad
    goal: [10.000, -1.502]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_42
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151042  # draw of the moving obstacles
    start: [-10.000, 1.253, 0.000]  # x m, y m, yaw rad
    goal: [10.000, 1.253]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_43
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151043  # draw of the moving obstacles
    start: [-10.000, 0.327, 0.000]  # x m, y m, yaw rad
    goal: [10.000, 0.327]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_44
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151044  # draw of the moving obstacles
    start: [-10.000, -1.751, 0.000]  # x m, y m, yaw rad
    goal: [10.000, -1.751]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_45
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151045  # draw of the moving obstacles
    start: [-10.000, -0.984, 0.000]  # x m, y m, yaw rad
    goal: [10.000, -0.984]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_46
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151046  # draw of the moving obstacles
    start: [-10.000, -1.084, 0.000]  # x m, y m, yaw rad
    goal: [10.000, -1.084]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_47
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151047  # draw of the moving obstacles
    start: [-10.000, -0.441, 0.000]  # x m, y m, yaw rad
    goal: [10.000, -0.441]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_48
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151048  # draw of the moving obstacles
    start: [-10.000, 1.625, 0.000]  # x m, y m, yaw rad
    goal: [10.000, 1.625]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_49
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151049  # draw of the moving obstacles
    start: [-10.000, -0.853, 0.000]  # x m, y m, yaw rad
    goal: [10.000, -0.853]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
  - name: corridor_50
    description: "20 m down the corridor through 10 crossing cylinders"
    seed: 151050  # draw of the moving obstacles
    start: [-10.000, -0.116, 0.000]  # x m, y m, yaw rad
    goal: [10.000, -0.116]  # x m, y m
    optimal_distance: 20.000  # m, sim.optimal
