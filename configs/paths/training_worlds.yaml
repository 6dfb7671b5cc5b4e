# Two start-goal pairs per training world (worlds/world_0..15), drawn like the thesis's randomized
# training tasks (envs.tasks.RandomTask: 8-11 m apart, >= 1.7 m from every obstacle surface;
# numpy default_rng(6)), kept only if the 0.333 m disk can reach the goal. optimal_distance is
# recomputed by test/evaluation/test_paths.py.
clearance: 0.333  # m, robot disk radius of optimal_distance
paths:
  - name: world_0_1
    world: world_0
    description: "thesis task: 8-11 m apart, 1.7 m clearance"
    start: [5.172, -1.731, -0.129]  # x m, y m, yaw rad
    goal: [1.730, 5.681]  # x m, y m
    optimal_distance: 8.172  # m, sim.optimal
  - name: world_0_2
    world: world_0
    description: "thesis task: 8-11 m apart, 1.7 m clearance"
    start: [-4.075, 6.019, 1.175]  # x m, y m, yaw rad
    goal: [4.215, 1.868]  # x m, y m
    optimal_distance: 9.271  # m, sim.optimal
  - name: world_1_1
    world: world_1
    description: "thesis task: 8-11 m apart, 1.7 m clearance"
    start: [-5.063, 5.921, -0.328]  # x m, y m, yaw rad
    goal: [5.763, 5.795]  # x m, y m
    optimal_distance: 10.827  # m, sim.optimal
  - name: world_1_2
    world: world_1
    description: "thesis task: 8-11 m apart, 1.7 m clearance"
    start: [4.849, 5.943, -2.244]  # x m, y m, yaw rad
    goal: [-3.608, 1.324]  # x m, y m
    optimal_distance: 9.636  # m, sim.optimal
  - name: world_2_1
    world: world_2
    description: "thesis task: 8-11 m apart, 1.7 m clearance"
    start: [-4.089, 3.721, 0.811]  # x m, y m, yaw rad
    goal: [4.823, 4.441]  # x m, y m
    optimal_distance: 8.941  # m, sim.optimal
  - name: world_2_2
    world: world_2
    description: "thesis task: 8-11 m apart, 1.7 m clearance"
    start: [4.396, 4.850, 2.079]  # x m, y m, yaw rad
    goal: [1.383, -4.714]  # x m, y m
    optimal_distance: 10.050  # m, sim.optimal
  - name: world_3_1
    world: world_3
    description: "thesis task: 8-11 m apart, 1.7 m clearance"
    start: [-0.333, 2.242, -1.274]  # x m, y m, yaw rad
    goal: [6.242, -5.752]  # x m, y m
    optimal_distance: 11.776  # m, sim.optimal
  - name: world_3_2
    world: world_3
    description: "thesis task: 8-11 m apart, 1.7 m clearance"
    start: [-0.375, 4.656, 1.191]  # x m, y m, yaw rad
    goal: [-6.076, -1.807]  # x m, y m
    optimal_distance: 10.179  # m, sim.optimal
  - name: world_4_1
    world: world_4
    description: "thesis task: 8-11 m apart, 1.7 m clearance"
    start: [4.699, -6.270, -0.966]  # x m, y m, yaw rad
    goal: [0.347, 2.837]  # x m, y m
    optimal_distance: 10.765  # m, sim.optimal
  - name: world_4_2
    world: world_4
    description: "thesis task: 8-11 m apart, 1.7 m clearance"
    start: [1.733, 3.571, -1.204]  # x m, y m, yaw rad
    goal: [5.908, -6.032]  # x m, y m
    optimal_distance: 10.496  # m, sim.optimal
  - name: world_5_1
    world: world_5
    description: "thesis task: 8-11 m apart, 1.7 m clearance"
    start: [-0.399, -4.978, 0.236]  # x m, y m, yaw rad
    goal: [0.981, 5.155]  # x m, y m
    optimal_distance: 24.744  # m, sim.optimal
  - name: world_5_2
    world: world_5
    description: "thesis task: 8-11 m apart, 1.7 m clearance"
    start: [-2.707, 5.780, 1.114]  # x m, y m, yaw rad
    goal: [-1.934, -5.016]  # x m, y m
    optimal_distance: 23.356  # m, sim.optimal
  - name: world_6_1
    world: world_6
    description: "thesis task: 8-11 m apart, 1.7 m clearance"
    start: [-3.406, -5.461, -1.790]  # x m, y m, yaw rad
    goal: [5.368, 0.898]  # x m, y m
    optimal_distance: 12.795  # m, sim.optimal
  - name: world_6_2
    world: world_6
    description: "thesis task: 8-11 m apart, 1.7 m clearance"
    start: [5.622, -2.651, 1.594]  # x m, y m, yaw rad
    goal: [-2.029, -5.004]  # x m, y m
    optimal_distance: 8.575  # m, sim.optimal
  - name: world_7_1
    world: world_7
    description: "thesis task: 8-11 m apart, 1.7 m clearance"
    start: [-2.620, -2.892, -2.712]  # x m, y m, yaw rad
    goal: [5.940, -4.492]  # x m, y m
    optimal_distance: 8.773  # m, sim.optimal
  - name: world_7_2
    world: world_7
    description: "thesis task: 8-11 m apart, 1.7 m clearance"
    start: [5.523, -2.250, 1.192]  # x m, y m, yaw rad
    goal: [-2.314, -4.043]  # x m, y m
    optimal_distance: 8.072  # m, sim.optimal
  - name: world_8_1
    world: world_8
    description: "thesis task: 8-11 m apart, 1.7 m clearance"
    start: [0.443, 4.680, 2.086]  # x m, y m, yaw rad
    goal: [-1.829, -4.729]  # x m, y m
    optimal_distance: 9.782  # m, sim.optimal
  - name: world_8_2
    world: world_8
    description: "thesis task: 8-11 m apart, 1.7 m clearance"
    start: [3.733, 3.958, 1.138]  # x m, y m, yaw rad
    goal: [-6.087, 1.390]  # x m, y m
    optimal_distance: 10.151  # m, sim.optimal
  - name: world_9_1
    world: world_9
    description: "thesis task: 8-11 m apart, 1.7 m clearance"
    start: [6.262, -6.206, -2.320]  # x m, y m, yaw rad
    goal: [5.613, 4.483]  # x m, y m
    optimal_distance: 11.242  # m, sim.optimal
  - name: world_9_2
    world: world_9
    description: "thesis task: 8-11 m apart, 1.7 m clearance"
    start: [3.451, 4.016, 0.542]  # x m, y m, yaw rad
    goal: [-2.357, -2.749]  # x m, y m
    optimal_distance: 8.916  # m, sim.optimal
  - name: world_10_1
    world: world_10
    description: "thesis task: 8-11 m apart, 1.7 m clearance"
    start: [1.431, -5.044, -1.828]  # x m, y m, yaw rad
    goal: [-5.917, -1.784]  # x m, y m
    optimal_distance: 10.153  # m, sim.optimal
  - name: world_10_2
    world: world_10
    description: "thesis task: 8-11 m apart, 1.7 m clearance"
    start: [5.300, 0.648, 1.943]  # x m, y m, yaw rad
    goal: [-0.889, -5.189]  # x m, y m
    optimal_distance: 9.842  # m, sim.optimal
  - name: world_11_1
    world: world_11
    description: "thesis task: 8-11 m apart, 1.7 m clearance"
    start: [-2.594, -6.146, -2.350]  # x m, y m, yaw rad
    goal: [-1.987, 2.154]  # x m, y m
    optimal_distance: 8.322  # m, sim.optimal
  - name: world_11_2
    world: world_11
    description: "thesis task: 8-11 m apart, 1.7 m clearance"
    start: [-1.753, -3.435, -2.490]  # x m, y m, yaw rad
    goal: [2.729, 5.864]  # x m, y m
    optimal_distance: 10.385  # m, sim.optimal
  - name: world_12_1
    world: world_12
    description: "thesis task: 8-11 m apart, 1.7 m clearance"
    start: [4.919, -0.861, -3.136]  # x m, y m, yaw rad
    goal: [-4.130, 0.454]  # x m, y m
    optimal_distance: 9.148  # m, sim.optimal
  - name: world_12_2
    world: world_12
    description: "thesis task: 8-11 m apart, 1.7 m clearance"
    start: [-0.196, 6.273, -1.421]  # x m, y m, yaw rad
    goal: [-1.079, -3.244]  # x m, y m
    optimal_distance: 9.701  # m, sim.optimal
  - name: world_13_1
    world: world_13
    description: "thesis task: 8-11 m apart, 1.7 m clearance"
    start: [-4.476, -4.380, 2.350]  # x m, y m, yaw rad
    goal: [6.168, -1.845]  # x m, y m
    optimal_distance: 11.124  # m, sim.optimal
  - name: world_13_2
    world: world_13
    description: "thesis task: 8-11 m apart, 1.7 m clearance"
    start: [-3.881, 5.278, -2.983]  # x m, y m, yaw rad
    goal: [6.259, 5.570]  # x m, y m
    optimal_distance: 10.171  # m, sim.optimal
  - name: world_14_1
    world: world_14
    description: "thesis task: 8-11 m apart, 1.7 m clearance"
    start: [-5.836, -1.264, -2.628]  # x m, y m, yaw rad
    goal: [3.989, 0.369]  # x m, y m
    optimal_distance: 9.963  # m, sim.optimal
  - name: world_14_2
    world: world_14
    description: "thesis task: 8-11 m apart, 1.7 m clearance"
    start: [1.931, 6.293, -1.860]  # x m, y m, yaw rad
    goal: [-6.277, 2.648]  # x m, y m
    optimal_distance: 9.101  # m, sim.optimal
  - name: world_15_1
    world: world_15
    description: "thesis task: 8-11 m apart, 1.7 m clearance"
    start: [0.448, 6.143, 2.747]  # x m, y m, yaw rad
    goal: [-5.932, 0.959]  # x m, y m
    optimal_distance: 8.568  # m, sim.optimal
  - name: world_15_2
    world: world_15
    description: "thesis task: 8-11 m apart, 1.7 m clearance"
    start: [6.264, -2.208, 1.748]  # x m, y m, yaw rad
    goal: [0.796, 5.997]  # x m, y m
    optimal_distance: 10.425  # m, sim.optimal
