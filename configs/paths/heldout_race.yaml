# Written by:
# ros_jackal_ext paths sample --world race --count 60 --min 8 --max 11 --clearance 1 --seed 13
#   --inside-hull -o configs/paths/heldout_race.yaml
# 60 random tasks (60 per world): 8-11 m apart, start and goal >= 1 m from every obstacle surface
# (envs.tasks.RandomTask, the training sampler), kept only if the 0.333 m robot disk can drive
# them. optimal_distance: sim.optimal, recomputed by the tests.
description: "Held-out random tasks in the Race World (beside the ten race paths): 8-11 m like the training tasks, 1.0 m clearance so that the lanes (about 2.7 m wide, at most 1.35 m from a wall) hold starts and goals too"
world: race  # default world of every path
clearance: 0.333  # m, robot disk radius of optimal_distance
paths:
  - name: race_1
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [-1.194, 7.366, -0.238]  # x m, y m, yaw rad
    goal: [6.139, 1.874]  # x m, y m
    optimal_distance: 11.841  # m, sim.optimal
  - name: race_2
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [2.092, -1.674, -2.661]  # x m, y m, yaw rad
    goal: [-6.002, -1.414]  # x m, y m
    optimal_distance: 11.035  # m, sim.optimal
  - name: race_3
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [-0.742, 7.373, 2.661]  # x m, y m, yaw rad
    goal: [5.723, 0.786]  # x m, y m
    optimal_distance: 12.430  # m, sim.optimal
  - name: race_4
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [-0.897, 8.082, 0.748]  # x m, y m, yaw rad
    goal: [3.932, 0.085]  # x m, y m
    optimal_distance: 13.634  # m, sim.optimal
  - name: race_5
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [2.647, -3.707, 3.049]  # x m, y m, yaw rad
    goal: [-1.346, 4.542]  # x m, y m
    optimal_distance: 18.618  # m, sim.optimal
  - name: race_6
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [-2.110, 3.389, 0.270]  # x m, y m, yaw rad
    goal: [-6.959, -4.216]  # x m, y m
    optimal_distance: 10.117  # m, sim.optimal
  - name: race_7
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [-4.576, 4.649, -3.044]  # x m, y m, yaw rad
    goal: [0.248, -3.548]  # x m, y m
    optimal_distance: 15.171  # m, sim.optimal
  - name: race_8
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [5.719, -0.056, 2.516]  # x m, y m, yaw rad
    goal: [-1.794, 3.677]  # x m, y m
    optimal_distance: 15.260  # m, sim.optimal
  - name: race_9
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [4.347, 8.094, 2.418]  # x m, y m, yaw rad
    goal: [-4.251, 4.984]  # x m, y m
    optimal_distance: 9.143  # m, sim.optimal
  - name: race_10
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [0.716, -3.542, 1.642]  # x m, y m, yaw rad
    goal: [7.357, 4.978]  # x m, y m
    optimal_distance: 10.802  # m, sim.optimal
  - name: race_11
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [4.783, -3.164, 2.464]  # x m, y m, yaw rad
    goal: [-2.122, 3.366]  # x m, y m
    optimal_distance: 18.826  # m, sim.optimal
  - name: race_12
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [7.175, 3.276, -2.592]  # x m, y m, yaw rad
    goal: [-2.338, -1.329]  # x m, y m
    optimal_distance: 11.509  # m, sim.optimal
  - name: race_13
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [-0.354, 5.790, -2.349]  # x m, y m, yaw rad
    goal: [-4.595, -1.043]  # x m, y m
    optimal_distance: 10.916  # m, sim.optimal
  - name: race_14
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [-5.474, 5.929, 0.091]  # x m, y m, yaw rad
    goal: [0.538, -3.196]  # x m, y m
    optimal_distance: 16.407  # m, sim.optimal
  - name: race_15
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [-5.942, 4.897, 2.009]  # x m, y m, yaw rad
    goal: [2.049, 6.954]  # x m, y m
    optimal_distance: 8.252  # m, sim.optimal
  - name: race_16
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [1.566, -3.239, 2.082]  # x m, y m, yaw rad
    goal: [-7.127, -1.765]  # x m, y m
    optimal_distance: 9.753  # m, sim.optimal
  - name: race_17
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [-4.642, -4.464, -0.746]  # x m, y m, yaw rad
    goal: [-2.951, 4.470]  # x m, y m
    optimal_distance: 11.372  # m, sim.optimal
  - name: race_18
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [5.493, -3.108, 2.102]  # x m, y m, yaw rad
    goal: [-0.778, 5.456]  # x m, y m
    optimal_distance: 16.646  # m, sim.optimal
  - name: race_19
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [1.612, -5.239, -2.030]  # x m, y m, yaw rad
    goal: [6.261, 2.018]  # x m, y m
    optimal_distance: 8.618  # m, sim.optimal
  - name: race_20
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [6.479, 6.470, 1.285]  # x m, y m, yaw rad
    goal: [2.577, -3.566]  # x m, y m
    optimal_distance: 10.771  # m, sim.optimal
  - name: race_21
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [-5.222, -1.388, 0.281]  # x m, y m, yaw rad
    goal: [-0.950, 7.137]  # x m, y m
    optimal_distance: 11.116  # m, sim.optimal
  - name: race_22
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [0.672, 6.331, -0.233]  # x m, y m, yaw rad
    goal: [-7.114, 2.367]  # x m, y m
    optimal_distance: 8.737  # m, sim.optimal
  - name: race_23
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [7.572, -2.271, -3.066]  # x m, y m, yaw rad
    goal: [-2.090, 2.337]  # x m, y m
    optimal_distance: 18.704  # m, sim.optimal
  - name: race_24
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [2.030, 7.621, -2.095]  # x m, y m, yaw rad
    goal: [-6.817, 5.230]  # x m, y m
    optimal_distance: 9.164  # m, sim.optimal
  - name: race_25
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [8.219, 3.244, -2.970]  # x m, y m, yaw rad
    goal: [-2.204, 6.344]  # x m, y m
    optimal_distance: 12.454  # m, sim.optimal
  - name: race_26
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [2.568, 7.601, 0.425]  # x m, y m, yaw rad
    goal: [2.114, -1.676]  # x m, y m
    optimal_distance: 12.561  # m, sim.optimal
  - name: race_27
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [2.786, 6.737, 2.886]  # x m, y m, yaw rad
    goal: [1.157, -4.072]  # x m, y m
    optimal_distance: 14.941  # m, sim.optimal
  - name: race_28
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [-4.586, 7.564, 1.905]  # x m, y m, yaw rad
    goal: [-5.041, -1.114]  # x m, y m
    optimal_distance: 9.693  # m, sim.optimal
  - name: race_29
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [-4.693, 2.599, -0.352]  # x m, y m, yaw rad
    goal: [4.084, -0.406]  # x m, y m
    optimal_distance: 18.025  # m, sim.optimal
  - name: race_30
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [1.240, -5.181, 1.244]  # x m, y m, yaw rad
    goal: [-2.556, 4.195]  # x m, y m
    optimal_distance: 17.427  # m, sim.optimal
  - name: race_31
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [8.177, 0.097, -1.514]  # x m, y m, yaw rad
    goal: [-1.388, 5.246]  # x m, y m
    optimal_distance: 14.638  # m, sim.optimal
  - name: race_32
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [-4.392, 6.951, 0.038]  # x m, y m, yaw rad
    goal: [-6.384, -1.238]  # x m, y m
    optimal_distance: 8.549  # m, sim.optimal
  - name: race_33
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [-3.230, 6.161, -2.257]  # x m, y m, yaw rad
    goal: [0.641, -3.194]  # x m, y m
    optimal_distance: 17.551  # m, sim.optimal
  - name: race_34
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [-7.725, 3.900, -1.568]  # x m, y m, yaw rad
    goal: [1.667, 5.404]  # x m, y m
    optimal_distance: 9.512  # m, sim.optimal
  - name: race_35
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [0.088, -3.307, 0.828]  # x m, y m, yaw rad
    goal: [-6.041, 2.846]  # x m, y m
    optimal_distance: 12.814  # m, sim.optimal
  - name: race_36
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [5.754, -2.281, -1.783]  # x m, y m, yaw rad
    goal: [-3.954, -1.135]  # x m, y m
    optimal_distance: 16.097  # m, sim.optimal
  - name: race_37
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [-3.116, 1.986, -2.228]  # x m, y m, yaw rad
    goal: [7.671, 1.559]  # x m, y m
    optimal_distance: 16.126  # m, sim.optimal
  - name: race_38
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [8.504, 3.368, 0.581]  # x m, y m, yaw rad
    goal: [-2.091, 4.171]  # x m, y m
    optimal_distance: 13.042  # m, sim.optimal
  - name: race_39
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [-3.443, 2.738, -0.464]  # x m, y m, yaw rad
    goal: [6.294, 5.914]  # x m, y m
    optimal_distance: 11.529  # m, sim.optimal
  - name: race_40
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [1.618, -3.177, -3.115]  # x m, y m, yaw rad
    goal: [1.463, 6.550]  # x m, y m
    optimal_distance: 15.264  # m, sim.optimal
  - name: race_41
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [7.960, -0.586, -1.238]  # x m, y m, yaw rad
    goal: [1.700, 6.850]  # x m, y m
    optimal_distance: 11.812  # m, sim.optimal
  - name: race_42
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [1.079, 6.192, -1.695]  # x m, y m, yaw rad
    goal: [-7.341, 2.546]  # x m, y m
    optimal_distance: 9.175  # m, sim.optimal
  - name: race_43
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [3.713, -1.563, -2.667]  # x m, y m, yaw rad
    goal: [-4.704, 2.504]  # x m, y m
    optimal_distance: 17.129  # m, sim.optimal
  - name: race_44
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [2.204, -4.093, -1.462]  # x m, y m, yaw rad
    goal: [-3.301, 3.121]  # x m, y m
    optimal_distance: 16.804  # m, sim.optimal
  - name: race_45
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [-5.608, 3.397, 1.694]  # x m, y m, yaw rad
    goal: [2.185, -3.824]  # x m, y m
    optimal_distance: 15.566  # m, sim.optimal
  - name: race_46
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [-2.040, -1.245, 1.950]  # x m, y m, yaw rad
    goal: [-0.822, 7.485]  # x m, y m
    optimal_distance: 14.262  # m, sim.optimal
  - name: race_47
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [7.992, 0.605, -0.377]  # x m, y m, yaw rad
    goal: [-1.793, 4.815]  # x m, y m
    optimal_distance: 14.625  # m, sim.optimal
  - name: race_48
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [7.357, 3.609, -1.211]  # x m, y m, yaw rad
    goal: [-2.624, 6.572]  # x m, y m
    optimal_distance: 12.059  # m, sim.optimal
  - name: race_49
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [3.499, -2.559, -2.016]  # x m, y m, yaw rad
    goal: [4.470, 8.119]  # x m, y m
    optimal_distance: 11.275  # m, sim.optimal
  - name: race_50
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [1.160, 8.098, 1.740]  # x m, y m, yaw rad
    goal: [7.029, 2.059]  # x m, y m
    optimal_distance: 9.605  # m, sim.optimal
  - name: race_51
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [2.221, 7.917, 2.917]  # x m, y m, yaw rad
    goal: [-7.355, 4.340]  # x m, y m
    optimal_distance: 10.222  # m, sim.optimal
  - name: race_52
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [-3.573, -8.050, 1.707]  # x m, y m, yaw rad
    goal: [-7.919, 0.295]  # x m, y m
    optimal_distance: 10.463  # m, sim.optimal
  - name: race_53
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [-5.613, -1.129, 0.968]  # x m, y m, yaw rad
    goal: [-1.645, 7.412]  # x m, y m
    optimal_distance: 10.444  # m, sim.optimal
  - name: race_54
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [6.633, -1.513, -2.811]  # x m, y m, yaw rad
    goal: [0.652, 4.697]  # x m, y m
    optimal_distance: 14.180  # m, sim.optimal
  - name: race_55
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [-4.459, 4.991, -2.721]  # x m, y m, yaw rad
    goal: [2.964, -2.658]  # x m, y m
    optimal_distance: 18.313  # m, sim.optimal
  - name: race_56
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [5.190, 0.769, 1.258]  # x m, y m, yaw rad
    goal: [5.391, -8.400]  # x m, y m
    optimal_distance: 19.781  # m, sim.optimal
  - name: race_57
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [4.171, -3.964, 1.165]  # x m, y m, yaw rad
    goal: [-3.802, 1.879]  # x m, y m
    optimal_distance: 17.706  # m, sim.optimal
  - name: race_58
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [-4.404, 2.517, 2.902]  # x m, y m, yaw rad
    goal: [-3.355, -8.307]  # x m, y m
    optimal_distance: 13.582  # m, sim.optimal
  - name: race_59
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [-2.459, 1.967, -0.168]  # x m, y m, yaw rad
    goal: [6.989, 0.887]  # x m, y m
    optimal_distance: 16.017  # m, sim.optimal
  - name: race_60
    description: "random task: 8-11 m apart, 1 m clearance"
    start: [-3.949, 3.423, 1.040]  # x m, y m, yaw rad
    goal: [2.182, -4.596]  # x m, y m
    optimal_distance: 16.584  # m, sim.optimal
