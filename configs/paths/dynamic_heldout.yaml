# Written by: ros_jackal_ext dynamic-sets (src/ros_jackal_ext/evaluation/path_sets.py)
# The 100 held-out tasks of heldout_worlds.yaml, 8 moving cylinders each.
# Each task's moving obstacles are drawn from [seed, run seed] (evaluate --seed 0: run k draws
# [seed, k]); dynamic_obstacles is the env's keyword (envs/dynamic_obstacles.py).
description: "Dynamic held-out tasks (issue 15): the 100 tasks of heldout_worlds.yaml with 8 moving cylinders (r 0.2-0.4 m, 0.2-1.0 m/s, bounce) drawn per task seed; never used in training"
clearance: 0.333  # m, robot disk radius of optimal_distance
dynamic_obstacles: {count: 8, radius: [0.2, 0.4], speed: [0.2, 1.0], motion: bounce, appear_rate: 0.0, disappear_rate: 0.0}  # m, m/s, 1/s
paths:
  - name: dynamic_heldout_0_1
    world: heldout/heldout_0
    description: "held-out task with 8 moving cylinders"
    seed: 152001  # draw of the moving obstacles
    start: [-5.854, 5.516, -0.238]  # x m, y m, yaw rad
    goal: [-6.121, -4.076]  # x m, y m
    optimal_distance: 11.977  # m, sim.optimal
  - name: dynamic_heldout_0_2
    world: heldout/heldout_0
    description: "held-out task with 8 moving cylinders"
    seed: 152002  # draw of the moving obstacles
    start: [-2.964, -4.784, -0.851]  # x m, y m, yaw rad
    goal: [5.468, -5.479]  # x m, y m
    optimal_distance: 16.594  # m, sim.optimal
  - name: dynamic_heldout_0_3
    world: heldout/heldout_0
    description: "held-out task with 8 moving cylinders"
    seed: 152003  # draw of the moving obstacles
    start: [6.018, -4.044, 1.265]  # x m, y m, yaw rad
    goal: [-3.562, -4.123]  # x m, y m
    optimal_distance: 14.698  # m, sim.optimal
  - name: dynamic_heldout_0_4
    world: heldout/heldout_0
    description: "held-out task with 8 moving cylinders"
    seed: 152004  # draw of the moving obstacles
    start: [4.163, -4.156, 1.793]  # x m, y m, yaw rad
    goal: [-0.423, 4.958]  # x m, y m
    optimal_distance: 14.319  # m, sim.optimal
  - name: dynamic_heldout_0_5
    world: heldout/heldout_0
    description: "held-out task with 8 moving cylinders"
    seed: 152005  # draw of the moving obstacles
    start: [-5.826, -5.236, 2.465]  # x m, y m, yaw rad
    goal: [3.010, -4.502]  # x m, y m
    optimal_distance: 18.055  # m, sim.optimal
  - name: dynamic_heldout_0_6
    world: heldout/heldout_0
    description: "held-out task with 8 moving cylinders"
    seed: 152006  # draw of the moving obstacles
    start: [-4.478, -4.509, -0.025]  # x m, y m, yaw rad
    goal: [3.882, -4.071]  # x m, y m
    optimal_distance: 15.782  # m, sim.optimal
  - name: dynamic_heldout_0_7
    world: heldout/heldout_0
    description: "held-out task with 8 moving cylinders"
    seed: 152007  # draw of the moving obstacles
    start: [5.503, -3.747, 0.546]  # x m, y m, yaw rad
    goal: [-3.439, -5.837]  # x m, y m
    optimal_distance: 15.971  # m, sim.optimal
  - name: dynamic_heldout_0_8
    world: heldout/heldout_0
    description: "held-out task with 8 moving cylinders"
    seed: 152008  # draw of the moving obstacles
    start: [4.930, -3.761, 0.270]  # x m, y m, yaw rad
    goal: [-3.719, -5.266]  # x m, y m
    optimal_distance: 15.505  # m, sim.optimal
  - name: dynamic_heldout_0_9
    world: heldout/heldout_0
    description: "held-out task with 8 moving cylinders"
    seed: 152009  # draw of the moving obstacles
    start: [3.178, -5.508, 1.088]  # x m, y m, yaw rad
    goal: [-4.945, -5.679]  # x m, y m
    optimal_distance: 18.621  # m, sim.optimal
  - name: dynamic_heldout_0_10
    world: heldout/heldout_0
    description: "held-out task with 8 moving cylinders"
    seed: 152010  # draw of the moving obstacles
    start: [-4.913, -4.910, -0.743]  # x m, y m, yaw rad
    goal: [-5.589, 5.554]  # x m, y m
    optimal_distance: 11.670  # m, sim.optimal
  - name: dynamic_heldout_1_1
    world: heldout/heldout_1
    description: "held-out task with 8 moving cylinders"
    seed: 152011  # draw of the moving obstacles
    start: [-4.861, 4.143, 1.354]  # x m, y m, yaw rad
    goal: [3.726, 5.080]  # x m, y m
    optimal_distance: 8.638  # m, sim.optimal
  - name: dynamic_heldout_1_2
    world: heldout/heldout_1
    description: "held-out task with 8 moving cylinders"
    seed: 152012  # draw of the moving obstacles
    start: [-0.071, -4.775, 0.258]  # x m, y m, yaw rad
    goal: [-4.872, 4.745]  # x m, y m
    optimal_distance: 10.678  # m, sim.optimal
  - name: dynamic_heldout_1_3
    world: heldout/heldout_1
    description: "held-out task with 8 moving cylinders"
    seed: 152013  # draw of the moving obstacles
    start: [-2.458, 4.346, 2.919]  # x m, y m, yaw rad
    goal: [-2.073, -3.973]  # x m, y m
    optimal_distance: 8.328  # m, sim.optimal
  - name: dynamic_heldout_1_4
    world: heldout/heldout_1
    description: "held-out task with 8 moving cylinders"
    seed: 152014  # draw of the moving obstacles
    start: [-0.790, 4.237, -0.462]  # x m, y m, yaw rad
    goal: [-3.443, -5.206]  # x m, y m
    optimal_distance: 9.809  # m, sim.optimal
  - name: dynamic_heldout_1_5
    world: heldout/heldout_1
    description: "held-out task with 8 moving cylinders"
    seed: 152015  # draw of the moving obstacles
    start: [-5.719, 4.527, -2.587]  # x m, y m, yaw rad
    goal: [-6.211, -4.069]  # x m, y m
    optimal_distance: 8.610  # m, sim.optimal
  - name: dynamic_heldout_1_6
    world: heldout/heldout_1
    description: "held-out task with 8 moving cylinders"
    seed: 152016  # draw of the moving obstacles
    start: [5.932, 2.739, 2.140]  # x m, y m, yaw rad
    goal: [-1.641, -3.891]  # x m, y m
    optimal_distance: 10.357  # m, sim.optimal
  - name: dynamic_heldout_1_7
    world: heldout/heldout_1
    description: "held-out task with 8 moving cylinders"
    seed: 152017  # draw of the moving obstacles
    start: [-0.304, -4.906, 0.176]  # x m, y m, yaw rad
    goal: [3.062, 4.428]  # x m, y m
    optimal_distance: 9.934  # m, sim.optimal
  - name: dynamic_heldout_1_8
    world: heldout/heldout_1
    description: "held-out task with 8 moving cylinders"
    seed: 152018  # draw of the moving obstacles
    start: [-4.090, -5.153, -0.693]  # x m, y m, yaw rad
    goal: [5.171, -4.470]  # x m, y m
    optimal_distance: 9.286  # m, sim.optimal
  - name: dynamic_heldout_1_9
    world: heldout/heldout_1
    description: "held-out task with 8 moving cylinders"
    seed: 152019  # draw of the moving obstacles
    start: [-3.918, -4.803, -1.025]  # x m, y m, yaw rad
    goal: [-4.456, 4.086]  # x m, y m
    optimal_distance: 9.234  # m, sim.optimal
  - name: dynamic_heldout_1_10
    world: heldout/heldout_1
    description: "held-out task with 8 moving cylinders"
    seed: 152020  # draw of the moving obstacles
    start: [-2.712, -4.812, -1.970]  # x m, y m, yaw rad
    goal: [-1.146, 4.252]  # x m, y m
    optimal_distance: 9.198  # m, sim.optimal
  - name: dynamic_heldout_2_1
    world: heldout/heldout_2
    description: "held-out task with 8 moving cylinders"
    seed: 152021  # draw of the moving obstacles
    start: [-5.461, -6.122, -2.727]  # x m, y m, yaw rad
    goal: [-4.185, 4.116]  # x m, y m
    optimal_distance: 10.325  # m, sim.optimal
  - name: dynamic_heldout_2_2
    world: heldout/heldout_2
    description: "held-out task with 8 moving cylinders"
    seed: 152022  # draw of the moving obstacles
    start: [5.508, 4.370, 0.752]  # x m, y m, yaw rad
    goal: [5.889, -5.809]  # x m, y m
    optimal_distance: 14.103  # m, sim.optimal
  - name: dynamic_heldout_2_3
    world: heldout/heldout_2
    description: "held-out task with 8 moving cylinders"
    seed: 152023  # draw of the moving obstacles
    start: [0.374, -4.490, 1.590]  # x m, y m, yaw rad
    goal: [4.678, 4.717]  # x m, y m
    optimal_distance: 11.819  # m, sim.optimal
  - name: dynamic_heldout_2_4
    world: heldout/heldout_2
    description: "held-out task with 8 moving cylinders"
    seed: 152024  # draw of the moving obstacles
    start: [2.538, 5.028, -0.246]  # x m, y m, yaw rad
    goal: [0.284, -4.432]  # x m, y m
    optimal_distance: 11.008  # m, sim.optimal
  - name: dynamic_heldout_2_5
    world: heldout/heldout_2
    description: "held-out task with 8 moving cylinders"
    seed: 152025  # draw of the moving obstacles
    start: [6.035, -4.623, 1.638]  # x m, y m, yaw rad
    goal: [3.688, 5.274]  # x m, y m
    optimal_distance: 12.363  # m, sim.optimal
  - name: dynamic_heldout_2_6
    world: heldout/heldout_2
    description: "held-out task with 8 moving cylinders"
    seed: 152026  # draw of the moving obstacles
    start: [4.563, 5.880, 0.602]  # x m, y m, yaw rad
    goal: [-4.693, 5.219]  # x m, y m
    optimal_distance: 16.377  # m, sim.optimal
  - name: dynamic_heldout_2_7
    world: heldout/heldout_2
    description: "held-out task with 8 moving cylinders"
    seed: 152027  # draw of the moving obstacles
    start: [6.081, 4.134, -3.138]  # x m, y m, yaw rad
    goal: [-3.993, 4.897]  # x m, y m
    optimal_distance: 16.113  # m, sim.optimal
  - name: dynamic_heldout_2_8
    world: heldout/heldout_2
    description: "held-out task with 8 moving cylinders"
    seed: 152028  # draw of the moving obstacles
    start: [-2.510, 5.573, 0.795]  # x m, y m, yaw rad
    goal: [-5.055, -4.850]  # x m, y m
    optimal_distance: 11.027  # m, sim.optimal
  - name: dynamic_heldout_2_9
    world: heldout/heldout_2
    description: "held-out task with 8 moving cylinders"
    seed: 152029  # draw of the moving obstacles
    start: [-2.467, 6.251, 2.112]  # x m, y m, yaw rad
    goal: [5.964, 4.110]  # x m, y m
    optimal_distance: 17.807  # m, sim.optimal
  - name: dynamic_heldout_2_10
    world: heldout/heldout_2
    description: "held-out task with 8 moving cylinders"
    seed: 152030  # draw of the moving obstacles
    start: [-2.327, 4.640, 2.274]  # x m, y m, yaw rad
    goal: [-5.352, -5.293]  # x m, y m
    optimal_distance: 10.862  # m, sim.optimal
  - name: dynamic_heldout_3_1
    world: heldout/heldout_3
    description: "held-out task with 8 moving cylinders"
    seed: 152031  # draw of the moving obstacles
    start: [1.172, -4.855, 0.136]  # x m, y m, yaw rad
    goal: [2.982, 4.231]  # x m, y m
    optimal_distance: 9.365  # m, sim.optimal
  - name: dynamic_heldout_3_2
    world: heldout/heldout_3
    description: "held-out task with 8 moving cylinders"
    seed: 152032  # draw of the moving obstacles
    start: [-3.509, -5.297, -0.956]  # x m, y m, yaw rad
    goal: [4.469, -4.493]  # x m, y m
    optimal_distance: 8.018  # m, sim.optimal
  - name: dynamic_heldout_3_3
    world: heldout/heldout_3
    description: "held-out task with 8 moving cylinders"
    seed: 152033  # draw of the moving obstacles
    start: [-5.131, -5.106, -0.704]  # x m, y m, yaw rad
    goal: [-4.002, 4.997]  # x m, y m
    optimal_distance: 10.375  # m, sim.optimal
  - name: dynamic_heldout_3_4
    world: heldout/heldout_3
    description: "held-out task with 8 moving cylinders"
    seed: 152034  # draw of the moving obstacles
    start: [-5.444, 4.681, 1.141]  # x m, y m, yaw rad
    goal: [3.077, 5.130]  # x m, y m
    optimal_distance: 8.533  # m, sim.optimal
  - name: dynamic_heldout_3_5
    world: heldout/heldout_3
    description: "held-out task with 8 moving cylinders"
    seed: 152035  # draw of the moving obstacles
    start: [2.684, 5.931, 1.770]  # x m, y m, yaw rad
    goal: [-6.146, 5.586]  # x m, y m
    optimal_distance: 8.837  # m, sim.optimal
  - name: dynamic_heldout_3_6
    world: heldout/heldout_3
    description: "held-out task with 8 moving cylinders"
    seed: 152036  # draw of the moving obstacles
    start: [4.926, 5.903, 0.706]  # x m, y m, yaw rad
    goal: [-4.321, 5.172]  # x m, y m
    optimal_distance: 9.276  # m, sim.optimal
  - name: dynamic_heldout_3_7
    world: heldout/heldout_3
    description: "held-out task with 8 moving cylinders"
    seed: 152037  # draw of the moving obstacles
    start: [5.460, -4.526, 0.158]  # x m, y m, yaw rad
    goal: [-5.001, -4.837]  # x m, y m
    optimal_distance: 10.466  # m, sim.optimal
  - name: dynamic_heldout_3_8
    world: heldout/heldout_3
    description: "held-out task with 8 moving cylinders"
    seed: 152038  # draw of the moving obstacles
    start: [6.160, -5.055, -1.677]  # x m, y m, yaw rad
    goal: [4.126, 4.376]  # x m, y m
    optimal_distance: 10.122  # m, sim.optimal
  - name: dynamic_heldout_3_9
    world: heldout/heldout_3
    description: "held-out task with 8 moving cylinders"
    seed: 152039  # draw of the moving obstacles
    start: [-3.403, 5.030, 0.078]  # x m, y m, yaw rad
    goal: [-0.213, -4.962]  # x m, y m
    optimal_distance: 10.862  # m, sim.optimal
  - name: dynamic_heldout_3_10
    world: heldout/heldout_3
    description: "held-out task with 8 moving cylinders"
    seed: 152040  # draw of the moving obstacles
    start: [2.468, 4.663, -2.144]  # x m, y m, yaw rad
    goal: [-5.911, 4.417]  # x m, y m
    optimal_distance: 8.383  # m, sim.optimal
  - name: dynamic_heldout_4_1
    world: heldout/heldout_4
    description: "held-out task with 8 moving cylinders"
    seed: 152041  # draw of the moving obstacles
    start: [-6.248, 4.244, 2.364]  # x m, y m, yaw rad
    goal: [-4.513, -4.236]  # x m, y m
    optimal_distance: 10.691  # m, sim.optimal
  - name: dynamic_heldout_4_2
    world: heldout/heldout_4
    description: "held-out task with 8 moving cylinders"
    seed: 152042  # draw of the moving obstacles
    start: [-3.035, -5.825, -2.472]  # x m, y m, yaw rad
    goal: [5.828, -6.005]  # x m, y m
    optimal_distance: 16.278  # m, sim.optimal
  - name: dynamic_heldout_4_3
    world: heldout/heldout_4
    description: "held-out task with 8 moving cylinders"
    seed: 152043  # draw of the moving obstacles
    start: [4.997, -3.822, -2.559]  # x m, y m, yaw rad
    goal: [-4.549, -4.486]  # x m, y m
    optimal_distance: 13.351  # m, sim.optimal
  - name: dynamic_heldout_4_4
    world: heldout/heldout_4
    description: "held-out task with 8 moving cylinders"
    seed: 152044  # draw of the moving obstacles
    start: [4.951, -4.053, -1.753]  # x m, y m, yaw rad
    goal: [0.381, 3.743]  # x m, y m
    optimal_distance: 10.573  # m, sim.optimal
  - name: dynamic_heldout_4_5
    world: heldout/heldout_4
    description: "held-out task with 8 moving cylinders"
    seed: 152045  # draw of the moving obstacles
    start: [5.980, -5.643, -2.945]  # x m, y m, yaw rad
    goal: [-4.178, -4.339]  # x m, y m
    optimal_distance: 14.952  # m, sim.optimal
  - name: dynamic_heldout_4_6
    world: heldout/heldout_4
    description: "held-out task with 8 moving cylinders"
    seed: 152046  # draw of the moving obstacles
    start: [0.126, 4.915, 0.445]  # x m, y m, yaw rad
    goal: [-4.031, -4.540]  # x m, y m
    optimal_distance: 10.587  # m, sim.optimal
  - name: dynamic_heldout_4_7
    world: heldout/heldout_4
    description: "held-out task with 8 moving cylinders"
    seed: 152047  # draw of the moving obstacles
    start: [-3.105, -5.923, -2.240]  # x m, y m, yaw rad
    goal: [5.808, -6.038]  # x m, y m
    optimal_distance: 16.393  # m, sim.optimal
  - name: dynamic_heldout_4_8
    world: heldout/heldout_4
    description: "held-out task with 8 moving cylinders"
    seed: 152048  # draw of the moving obstacles
    start: [3.066, -4.904, 0.475]  # x m, y m, yaw rad
    goal: [0.397, 3.908]  # x m, y m
    optimal_distance: 10.342  # m, sim.optimal
  - name: dynamic_heldout_4_9
    world: heldout/heldout_4
    description: "held-out task with 8 moving cylinders"
    seed: 152049  # draw of the moving obstacles
    start: [-5.717, -5.196, -2.675]  # x m, y m, yaw rad
    goal: [2.564, -5.082]  # x m, y m
    optimal_distance: 14.370  # m, sim.optimal
  - name: dynamic_heldout_4_10
    world: heldout/heldout_4
    description: "held-out task with 8 moving cylinders"
    seed: 152050  # draw of the moving obstacles
    start: [-5.436, 5.381, 1.756]  # x m, y m, yaw rad
    goal: [-3.450, -3.890]  # x m, y m
    optimal_distance: 11.151  # m, sim.optimal
  - name: dynamic_heldout_5_1
    world: heldout/heldout_5
    description: "held-out task with 8 moving cylinders"
    seed: 152051  # draw of the moving obstacles
    start: [5.000, 5.092, -2.944]  # x m, y m, yaw rad
    goal: [-4.642, 4.538]  # x m, y m
    optimal_distance: 9.658  # m, sim.optimal
  - name: dynamic_heldout_5_2
    world: heldout/heldout_5
    description: "held-out task with 8 moving cylinders"
    seed: 152052  # draw of the moving obstacles
    start: [0.840, 4.291, -2.728]  # x m, y m, yaw rad
    goal: [-5.028, -4.328]  # x m, y m
    optimal_distance: 11.066  # m, sim.optimal
  - name: dynamic_heldout_5_3
    world: heldout/heldout_5
    description: "held-out task with 8 moving cylinders"
    seed: 152053  # draw of the moving obstacles
    start: [3.226, -4.142, -0.644]  # x m, y m, yaw rad
    goal: [5.416, 4.955]  # x m, y m
    optimal_distance: 9.428  # m, sim.optimal
  - name: dynamic_heldout_5_4
    world: heldout/heldout_5
    description: "held-out task with 8 moving cylinders"
    seed: 152054  # draw of the moving obstacles
    start: [2.753, 3.791, 2.116]  # x m, y m, yaw rad
    goal: [4.936, -5.426]  # x m, y m
    optimal_distance: 9.472  # m, sim.optimal
  - name: dynamic_heldout_5_5
    world: heldout/heldout_5
    description: "held-out task with 8 moving cylinders"
    seed: 152055  # draw of the moving obstacles
    start: [-2.523, -3.955, 0.219]  # x m, y m, yaw rad
    goal: [-2.491, 4.070]  # x m, y m
    optimal_distance: 8.025  # m, sim.optimal
  - name: dynamic_heldout_5_6
    world: heldout/heldout_5
    description: "held-out task with 8 moving cylinders"
    seed: 152056  # draw of the moving obstacles
    start: [2.009, -4.963, -1.378]  # x m, y m, yaw rad
    goal: [-0.580, 5.135]  # x m, y m
    optimal_distance: 10.574  # m, sim.optimal
  - name: dynamic_heldout_5_7
    world: heldout/heldout_5
    description: "held-out task with 8 moving cylinders"
    seed: 152057  # draw of the moving obstacles
    start: [2.581, -3.880, 2.062]  # x m, y m, yaw rad
    goal: [-5.519, -4.340]  # x m, y m
    optimal_distance: 8.113  # m, sim.optimal
  - name: dynamic_heldout_5_8
    world: heldout/heldout_5
    description: "held-out task with 8 moving cylinders"
    seed: 152058  # draw of the moving obstacles
    start: [0.722, -4.589, -0.479]  # x m, y m, yaw rad
    goal: [-1.067, 5.154]  # x m, y m
    optimal_distance: 9.906  # m, sim.optimal
  - name: dynamic_heldout_5_9
    world: heldout/heldout_5
    description: "held-out task with 8 moving cylinders"
    seed: 152059  # draw of the moving obstacles
    start: [-0.942, 3.999, -1.529]  # x m, y m, yaw rad
    goal: [-2.872, -4.933]  # x m, y m
    optimal_distance: 9.536  # m, sim.optimal
  - name: dynamic_heldout_5_10
    world: heldout/heldout_5
    description: "held-out task with 8 moving cylinders"
    seed: 152060  # draw of the moving obstacles
    start: [3.675, -4.359, 0.924]  # x m, y m, yaw rad
    goal: [1.832, 6.279]  # x m, y m
    optimal_distance: 10.796  # m, sim.optimal
  - name: dynamic_heldout_6_1
    world: heldout/heldout_6
    description: "held-out task with 8 moving cylinders"
    seed: 152061  # draw of the moving obstacles
    start: [4.138, -4.790, -2.733]  # x m, y m, yaw rad
    goal: [2.467, 5.542]  # x m, y m
    optimal_distance: 10.466  # m, sim.optimal
  - name: dynamic_heldout_6_2
    world: heldout/heldout_6
    description: "held-out task with 8 moving cylinders"
    seed: 152062  # draw of the moving obstacles
    start: [4.048, 5.540, 2.311]  # x m, y m, yaw rad
    goal: [2.721, -4.039]  # x m, y m
    optimal_distance: 9.751  # m, sim.optimal
  - name: dynamic_heldout_6_3
    world: heldout/heldout_6
    description: "held-out task with 8 moving cylinders"
    seed: 152063  # draw of the moving obstacles
    start: [4.115, 5.784, 1.385]  # x m, y m, yaw rad
    goal: [-5.662, 3.594]  # x m, y m
    optimal_distance: 10.019  # m, sim.optimal
  - name: dynamic_heldout_6_4
    world: heldout/heldout_6
    description: "held-out task with 8 moving cylinders"
    seed: 152064  # draw of the moving obstacles
    start: [0.819, -3.726, -1.646]  # x m, y m, yaw rad
    goal: [0.206, 5.547]  # x m, y m
    optimal_distance: 9.293  # m, sim.optimal
  - name: dynamic_heldout_6_5
    world: heldout/heldout_6
    description: "held-out task with 8 moving cylinders"
    seed: 152065  # draw of the moving obstacles
    start: [2.475, -5.016, 1.078]  # x m, y m, yaw rad
    goal: [4.320, 4.322]  # x m, y m
    optimal_distance: 9.564  # m, sim.optimal
  - name: dynamic_heldout_6_6
    world: heldout/heldout_6
    description: "held-out task with 8 moving cylinders"
    seed: 152066  # draw of the moving obstacles
    start: [-5.659, -3.449, -3.012]  # x m, y m, yaw rad
    goal: [3.709, -5.014]  # x m, y m
    optimal_distance: 9.498  # m, sim.optimal
  - name: dynamic_heldout_6_7
    world: heldout/heldout_6
    description: "held-out task with 8 moving cylinders"
    seed: 152067  # draw of the moving obstacles
    start: [-2.844, 5.339, -3.094]  # x m, y m, yaw rad
    goal: [5.192, 6.244]  # x m, y m
    optimal_distance: 8.087  # m, sim.optimal
  - name: dynamic_heldout_6_8
    world: heldout/heldout_6
    description: "held-out task with 8 moving cylinders"
    seed: 152068  # draw of the moving obstacles
    start: [-2.489, 3.639, 2.579]  # x m, y m, yaw rad
    goal: [-0.202, -4.225]  # x m, y m
    optimal_distance: 8.303  # m, sim.optimal
  - name: dynamic_heldout_6_9
    world: heldout/heldout_6
    description: "held-out task with 8 moving cylinders"
    seed: 152069  # draw of the moving obstacles
    start: [-0.943, 6.060, 2.661]  # x m, y m, yaw rad
    goal: [-2.351, -4.472]  # x m, y m
    optimal_distance: 10.758  # m, sim.optimal
  - name: dynamic_heldout_6_10
    world: heldout/heldout_6
    description: "held-out task with 8 moving cylinders"
    seed: 152070  # draw of the moving obstacles
    start: [0.400, -3.794, -2.023]  # x m, y m, yaw rad
    goal: [-0.464, 5.826]  # x m, y m
    optimal_distance: 9.684  # m, sim.optimal
  - name: dynamic_heldout_7_1
    world: heldout/heldout_7
    description: "held-out task with 8 moving cylinders"
    seed: 152071  # draw of the moving obstacles
    start: [-1.446, 5.290, -1.616]  # x m, y m, yaw rad
    goal: [4.993, -0.532]  # x m, y m
    optimal_distance: 10.859  # m, sim.optimal
  - name: dynamic_heldout_7_2
    world: heldout/heldout_7
    description: "held-out task with 8 moving cylinders"
    seed: 152072  # draw of the moving obstacles
    start: [4.735, -2.371, -2.381]  # x m, y m, yaw rad
    goal: [-2.372, 5.402]  # x m, y m
    optimal_distance: 13.641  # m, sim.optimal
  - name: dynamic_heldout_7_3
    world: heldout/heldout_7
    description: "held-out task with 8 moving cylinders"
    seed: 152073  # draw of the moving obstacles
    start: [-0.556, 4.744, -1.938]  # x m, y m, yaw rad
    goal: [4.846, -1.754]  # x m, y m
    optimal_distance: 11.216  # m, sim.optimal
  - name: dynamic_heldout_7_4
    world: heldout/heldout_7
    description: "held-out task with 8 moving cylinders"
    seed: 152074  # draw of the moving obstacles
    start: [6.027, -1.657, 1.736]  # x m, y m, yaw rad
    goal: [0.639, 5.205]  # x m, y m
    optimal_distance: 9.989  # m, sim.optimal
  - name: dynamic_heldout_7_5
    world: heldout/heldout_7
    description: "held-out task with 8 moving cylinders"
    seed: 152075  # draw of the moving obstacles
    start: [5.513, 6.027, -0.242]  # x m, y m, yaw rad
    goal: [-4.686, 5.985]  # x m, y m
    optimal_distance: 10.252  # m, sim.optimal
  - name: dynamic_heldout_7_6
    world: heldout/heldout_7
    description: "held-out task with 8 moving cylinders"
    seed: 152076  # draw of the moving obstacles
    start: [4.602, -0.782, -2.931]  # x m, y m, yaw rad
    goal: [-4.956, -1.450]  # x m, y m
    optimal_distance: 14.795  # m, sim.optimal
  - name: dynamic_heldout_7_7
    world: heldout/heldout_7
    description: "held-out task with 8 moving cylinders"
    seed: 152077  # draw of the moving obstacles
    start: [-5.615, 0.403, -1.255]  # x m, y m, yaw rad
    goal: [0.588, -5.966]  # x m, y m
    optimal_distance: 9.948  # m, sim.optimal
  - name: dynamic_heldout_7_8
    world: heldout/heldout_7
    description: "held-out task with 8 moving cylinders"
    seed: 152078  # draw of the moving obstacles
    start: [5.381, -1.128, -2.847]  # x m, y m, yaw rad
    goal: [-5.188, 0.825]  # x m, y m
    optimal_distance: 14.936  # m, sim.optimal
  - name: dynamic_heldout_7_9
    world: heldout/heldout_7
    description: "held-out task with 8 moving cylinders"
    seed: 152079  # draw of the moving obstacles
    start: [5.520, -3.303, -1.420]  # x m, y m, yaw rad
    goal: [-5.244, -2.503]  # x m, y m
    optimal_distance: 14.189  # m, sim.optimal
  - name: dynamic_heldout_7_10
    world: heldout/heldout_7
    description: "held-out task with 8 moving cylinders"
    seed: 152080  # draw of the moving obstacles
    start: [0.647, -0.464, -0.664]  # x m, y m, yaw rad
    goal: [-5.842, 4.585]  # x m, y m
    optimal_distance: 26.172  # m, sim.optimal
  - name: dynamic_heldout_8_1
    world: heldout/heldout_8
    description: "held-out task with 8 moving cylinders"
    seed: 152081  # draw of the moving obstacles
    start: [4.513, 3.705, -2.460]  # x m, y m, yaw rad
    goal: [-6.132, 1.344]  # x m, y m
    optimal_distance: 10.904  # m, sim.optimal
  - name: dynamic_heldout_8_2
    world: heldout/heldout_8
    description: "held-out task with 8 moving cylinders"
    seed: 152082  # draw of the moving obstacles
    start: [-4.235, -5.370, -0.913]  # x m, y m, yaw rad
    goal: [-0.889, 5.052]  # x m, y m
    optimal_distance: 10.992  # m, sim.optimal
  - name: dynamic_heldout_8_3
    world: heldout/heldout_8
    description: "held-out task with 8 moving cylinders"
    seed: 152083  # draw of the moving obstacles
    start: [-1.489, 5.180, -2.817]  # x m, y m, yaw rad
    goal: [-5.393, -2.079]  # x m, y m
    optimal_distance: 8.242  # m, sim.optimal
  - name: dynamic_heldout_8_4
    world: heldout/heldout_8
    description: "held-out task with 8 moving cylinders"
    seed: 152084  # draw of the moving obstacles
    start: [5.859, 3.052, 1.893]  # x m, y m, yaw rad
    goal: [-4.155, -0.125]  # x m, y m
    optimal_distance: 10.652  # m, sim.optimal
  - name: dynamic_heldout_8_5
    world: heldout/heldout_8
    description: "held-out task with 8 moving cylinders"
    seed: 152085  # draw of the moving obstacles
    start: [4.067, -0.354, 2.155]  # x m, y m, yaw rad
    goal: [-5.547, -1.048]  # x m, y m
    optimal_distance: 9.693  # m, sim.optimal
  - name: dynamic_heldout_8_6
    world: heldout/heldout_8
    description: "held-out task with 8 moving cylinders"
    seed: 152086  # draw of the moving obstacles
    start: [5.963, 0.636, -0.530]  # x m, y m, yaw rad
    goal: [0.070, -5.824]  # x m, y m
    optimal_distance: 8.744  # m, sim.optimal
  - name: dynamic_heldout_8_7
    world: heldout/heldout_8
    description: "held-out task with 8 moving cylinders"
    seed: 152087  # draw of the moving obstacles
    start: [1.730, -4.088, 0.689]  # x m, y m, yaw rad
    goal: [-0.570, 4.861]  # x m, y m
    optimal_distance: 9.241  # m, sim.optimal
  - name: dynamic_heldout_8_8
    world: heldout/heldout_8
    description: "held-out task with 8 moving cylinders"
    seed: 152088  # draw of the moving obstacles
    start: [4.664, 1.571, 2.224]  # x m, y m, yaw rad
    goal: [1.383, -6.157]  # x m, y m
    optimal_distance: 8.396  # m, sim.optimal
  - name: dynamic_heldout_8_9
    world: heldout/heldout_8
    description: "held-out task with 8 moving cylinders"
    seed: 152089  # draw of the moving obstacles
    start: [-5.718, -0.988, 0.097]  # x m, y m, yaw rad
    goal: [3.410, 5.071]  # x m, y m
    optimal_distance: 11.021  # m, sim.optimal
  - name: dynamic_heldout_8_10
    world: heldout/heldout_8
    description: "held-out task with 8 moving cylinders"
    seed: 152090  # draw of the moving obstacles
    start: [-0.043, 4.041, 2.759]  # x m, y m, yaw rad
    goal: [0.714, -5.729]  # x m, y m
    optimal_distance: 9.817  # m, sim.optimal
  - name: dynamic_heldout_9_1
    world: heldout/heldout_9
    description: "held-out task with 8 moving cylinders"
    seed: 152091  # draw of the moving obstacles
    start: [-1.764, -5.059, 2.544]  # x m, y m, yaw rad
    goal: [-3.181, 5.291]  # x m, y m
    optimal_distance: 10.693  # m, sim.optimal
  - name: dynamic_heldout_9_2
    world: heldout/heldout_9
    description: "held-out task with 8 moving cylinders"
    seed: 152092  # draw of the moving obstacles
    start: [2.405, 0.519, -0.403]  # x m, y m, yaw rad
    goal: [-5.532, 5.712]  # x m, y m
    optimal_distance: 9.485  # m, sim.optimal
  - name: dynamic_heldout_9_3
    world: heldout/heldout_9
    description: "held-out task with 8 moving cylinders"
    seed: 152093  # draw of the moving obstacles
    start: [-5.850, -2.705, -2.058]  # x m, y m, yaw rad
    goal: [-3.049, 5.791]  # x m, y m
    optimal_distance: 8.946  # m, sim.optimal
  - name: dynamic_heldout_9_4
    world: heldout/heldout_9
    description: "held-out task with 8 moving cylinders"
    seed: 152094  # draw of the moving obstacles
    start: [6.051, -2.427, 2.934]  # x m, y m, yaw rad
    goal: [-2.051, -5.272]  # x m, y m
    optimal_distance: 8.775  # m, sim.optimal
  - name: dynamic_heldout_9_5
    world: heldout/heldout_9
    description: "held-out task with 8 moving cylinders"
    seed: 152095  # draw of the moving obstacles
    start: [-0.611, 4.134, 2.859]  # x m, y m, yaw rad
    goal: [6.202, -4.332]  # x m, y m
    optimal_distance: 10.867  # m, sim.optimal
  - name: dynamic_heldout_9_6
    world: heldout/heldout_9
    description: "held-out task with 8 moving cylinders"
    seed: 152096  # draw of the moving obstacles
    start: [-4.836, -4.762, 0.342]  # x m, y m, yaw rad
    goal: [5.591, -6.164]  # x m, y m
    optimal_distance: 10.536  # m, sim.optimal
  - name: dynamic_heldout_9_7
    world: heldout/heldout_9
    description: "held-out task with 8 moving cylinders"
    seed: 152097  # draw of the moving obstacles
    start: [-3.334, 4.957, 1.906]  # x m, y m, yaw rad
    goal: [-5.390, -5.121]  # x m, y m
    optimal_distance: 10.286  # m, sim.optimal
  - name: dynamic_heldout_9_8
    world: heldout/heldout_9
    description: "held-out task with 8 moving cylinders"
    seed: 152098  # draw of the moving obstacles
    start: [-5.972, 1.610, -3.126]  # x m, y m, yaw rad
    goal: [3.632, 6.112]  # x m, y m
    optimal_distance: 10.629  # m, sim.optimal
  - name: dynamic_heldout_9_9
    world: heldout/heldout_9
    description: "held-out task with 8 moving cylinders"
    seed: 152099  # draw of the moving obstacles
    start: [4.584, -5.567, 2.423]  # x m, y m, yaw rad
    goal: [-5.392, -5.642]  # x m, y m
    optimal_distance: 9.986  # m, sim.optimal
  - name: dynamic_heldout_9_10
    world: heldout/heldout_9
    description: "held-out task with 8 moving cylinders"
    seed: 152100  # draw of the moving obstacles
    start: [-5.182, 4.377, -2.924]  # x m, y m, yaw rad
    goal: [4.477, 3.598]  # x m, y m
    optimal_distance: 9.764  # m, sim.optimal
