# Ten start-goal pairs in worlds/race.world (the primitive Race World, thesis section 4.2.4).
# The thesis's own Path 1..10 coordinates are not public (extended_notes.md section 5); these are
# chosen from the world's geometry to cover what its paths exercise: short direct routes (1, 3, 5,
# 6, 9), long routes past several walls (2, 8, 10), a goal directly behind a continuous wall (4, the
# thesis's Path 4 failure mode) and a tight passage (7). Start and goal are >= 0.88 m from every
# obstacle surface; each start faces its goal in a straight line. optimal_distance is recomputed
# by test/evaluation/test_paths.py.
world: race  # default world of every path
clearance: 0.333  # m, robot disk radius of optimal_distance
paths:
  - name: path_1
    description: "short direct route along the central corridor"
    start: [-5.000, -1.250, 0.229]  # x m, y m, yaw rad
    goal: [-0.500, -0.200]  # x m, y m
    optimal_distance: 4.621  # m, sim.optimal
  - name: path_2
    description: "long route: out of the lower lane, past both dividers, to the north"
    start: [8.000, -8.500, 2.175]  # x m, y m, yaw rad
    goal: [-2.000, 6.000]  # x m, y m
    optimal_distance: 26.570  # m, sim.optimal
  - name: path_3
    description: "short direct route in the open north area"
    start: [-6.000, 3.000, 0.785]  # x m, y m, yaw rad
    goal: [-2.000, 7.000]  # x m, y m
    optimal_distance: 5.657  # m, sim.optimal
  - name: path_4
    description: "goal directly behind the continuous lower-lane wall (thesis Path 4)"
    start: [5.000, -8.500, 1.571]  # x m, y m, yaw rad
    goal: [5.000, -5.300]  # x m, y m
    optimal_distance: 18.227  # m, sim.optimal
  - name: path_5
    description: "short direct route down the lower lane"
    start: [2.000, -8.500, 0.000]  # x m, y m, yaw rad
    goal: [8.500, -8.500]  # x m, y m
    optimal_distance: 6.500  # m, sim.optimal
  - name: path_6
    description: "short direct route up the diagonal corridor"
    start: [0.000, 0.300, 0.785]  # x m, y m, yaw rad
    goal: [3.500, 3.800]  # x m, y m
    optimal_distance: 4.950  # m, sim.optimal
  - name: path_7
    description: "tight passage: the 0.92 m gap between cylinder and lane-wall cap"
    start: [1.000, -8.100, 3.070]  # x m, y m, yaw rad
    goal: [-6.000, -7.600]  # x m, y m
    optimal_distance: 7.508  # m, sim.optimal
  - name: path_8
    description: "long route round the north divider into the corridor"
    start: [-6.500, 6.000, -0.277]  # x m, y m, yaw rad
    goal: [3.000, 3.300]  # x m, y m
    optimal_distance: 16.517  # m, sim.optimal
  - name: path_9
    description: "direct route past the west ends of both dividers"
    start: [-7.500, -4.500, 1.571]  # x m, y m, yaw rad
    goal: [-7.500, 2.500]  # x m, y m
    optimal_distance: 7.000  # m, sim.optimal
  - name: path_10
    description: "long route: out of the lane and back east past the south divider"
    start: [8.500, -8.500, 1.614]  # x m, y m, yaw rad
    goal: [8.000, 3.000]  # x m, y m
    optimal_distance: 26.433  # m, sim.optimal
