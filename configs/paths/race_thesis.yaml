# Ten thesis-shaped paths in worlds/race.world: optimal distances implied by the thesis's tables
# (4.2-4.7), so that our Race World numbers can be read against its 88.8 % (Table 4.8). The
# thesis's coordinates are not public; race.yaml stays the hard set (four long detours).
# Derivation (d = driven distance; a run with no collision and time under the reference time
# scores 100 only if d <= 2 d_opt under the thesis preset, 3 d_opt under the movebase preset of
# Tables 4.6/4.7; a reached goal gives d_opt <= d). Rule for each path Table 4.6 scores 100:
# d_opt in [d_4.6 / 2, d_4.6] (the brief's bound: 100 under both presets), narrowed by the other
# tables' numbers (Table 4.4 100s: d_opt >= d_4.2 / 2; every reached run: d_opt <= d), then the
# middle of what is left. Exact values where a table fixes one:
#   path_2  12.08: Table 4.6 87.99 at 49.44 m and Table 4.7 76.87 at 61.65 m (movebase) both
#           give 12.083; Table 4.4 57.60 at 47.16 m, 1 collision (thesis) agrees.
#   path_4   9.85: Table 4.7 fails past "the 59.09-meter threshold" = 6 d_opt -> 9.848; a goal
#           3.1 m straight ahead behind the continuous lower-lane inner wall.
#   path_10 14.53: Table 4.4 98.33 at 30.54 m, 0 collisions, 23.3 s: P_d = 1.67 gives
#           d_opt = 30.54 / (2 (1 + 1.67 / 33)) = 14.53. This is 0.5 m under d_4.6 / 2 = 15.01,
#           but Table 4.6 is scored with the movebase preset (100 needs d_opt >= 30.02 / 3 = 10.0).
#   path_1  14.29 = middle of [max(19.73/2, 18.72/2), min(18.72, 19.73, 19.01)] = [9.86, 18.72]
#   path_3  10.78 = middle of [max(15.49/2, 13.81/2), min(13.81, 15.49, 14.64)] = [7.75, 13.81]
#   path_5  10.81 = middle of [max(13.87/2, 15.51/2), min(15.51, 13.87, 15.14)] = [7.76, 13.87]
#   path_6   6.16 = middle of [max(8.40/2, 8.12/2), min(8.12, 8.40, 8.37)] = [4.20, 8.12]
#   path_7  11.42 = middle of [max(15.60/2, 15.04/2), min(15.04, 15.60, 17.57)] = [7.80, 15.04]
#           (Table 4.4's 67 is exactly 3 collisions: no distance penalty, d_opt >= 7.52)
#   path_8  12.37 = middle of [16.60/2, min(16.60, 16.44)] = [8.30, 16.44]
#   path_9  10.59 = middle of [15.93/2, min(15.66, 15.93, 13.21)] = [7.96, 13.21]
#           (Table 4.4's 70 at 15.66 m with 1 collision would need 4.97 m: it contradicts
#           Table 4.6, see docs/evaluation.md)
# Reason texts of Tables 4.4/4.5 ("maximum distance exceeded") are not used: some contradict the
# numbers (Table 4.5 path 1: 33.53 m would need d_opt < 8.38, but path 1 >= 9.86).
# Each path: start and goal >= 0.87 m from every surface, the start faces the goal, shapes like
# the thesis's descriptions (direct routes 1, 3, 5, 6, 7, 9; routes round a wall end 2, 8, 10).
# optimal_distance: sim.optimal (0.333 m disk), recomputed by
# test/evaluation/test_race_thesis_paths.py.
world: race  # default world of every path
clearance: 0.333  # m, robot disk radius of optimal_distance
paths:
  - name: path_1
    description: "direct route across the track south of the dividers (thesis: 19.73 m driven, 100)"
    start: [6.670, -2.500, -3.013]  # x m, y m, yaw rad
    goal: [-7.492, -4.327]  # x m, y m
    optimal_distance: 14.290  # m, sim.optimal
  - name: path_2
    description: "out of the lower lane and round the inner wall's west end (thesis: 49.44 m driven, 87.99)"
    start: [3.490, -8.240, 2.113]  # x m, y m, yaw rad
    goal: [0.589, -3.429]  # x m, y m
    optimal_distance: 12.080  # m, sim.optimal
  - name: path_3
    description: "short direct route in the open north-west (thesis: 15.49 m, 100)"
    start: [-7.940, 2.460, 0.385]  # x m, y m, yaw rad
    goal: [2.049, 6.512]  # x m, y m
    optimal_distance: 10.780  # m, sim.optimal
  - name: path_4
    description: "goal 3.1 m straight ahead behind the continuous lower-lane wall (thesis: failed, 59.09 m limit)"
    start: [0.579, -8.000, 1.571]  # x m, y m, yaw rad
    goal: [0.579, -4.900]  # x m, y m
    optimal_distance: 9.850  # m, sim.optimal
  - name: path_5
    description: "direct route through the east area (thesis: 13.87 m, 100)"
    start: [2.920, -4.880, 1.103]  # x m, y m, yaw rad
    goal: [7.790, 4.771]  # x m, y m
    optimal_distance: 10.810  # m, sim.optimal
  - name: path_6
    description: "short direct route in the north-west (thesis: 8.40 m, 100)"
    start: [-1.120, 2.750, 2.275]  # x m, y m, yaw rad
    goal: [-5.108, 7.445]  # x m, y m
    optimal_distance: 6.160  # m, sim.optimal
  - name: path_7
    description: "direct diagonal route across the north-west area (thesis: 15.60 m, 100)"
    start: [-0.630, 7.700, -2.293]  # x m, y m, yaw rad
    goal: [-8.177, -0.871]  # x m, y m
    optimal_distance: 11.420  # m, sim.optimal
  - name: path_8
    description: "up the central lane and round the south divider's north-east end (thesis: 16.60 m, 100)"
    start: [-2.810, -1.670, 0.376]  # x m, y m, yaw rad
    goal: [5.702, 1.692]  # x m, y m
    optimal_distance: 12.370  # m, sim.optimal
  - name: path_9
    description: "direct route across the north area (thesis: 15.93 m, 100)"
    start: [-6.280, 4.170, 0.338]  # x m, y m, yaw rad
    goal: [3.710, 7.684]  # x m, y m
    optimal_distance: 10.590  # m, sim.optimal
  - name: path_10
    description: "out of the lower lane's west end, north past the dividers' west ends (thesis: 30.02 m, 100)"
    start: [-0.270, -7.230, 1.933]  # x m, y m, yaw rad
    goal: [-4.014, 2.639]  # x m, y m
    optimal_distance: 14.530  # m, sim.optimal
