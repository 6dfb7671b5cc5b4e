# Held-out test worlds heldout/heldout_<k>.world, written by ros_jackal_ext.sim.worldgen.heldout
# seed: generator seed (numpy default_rng([seed, k])); the training worlds use 0.
# worlds: layout style of each world. No training config may name these worlds
# (test/sim/test_heldout_worlds.py).
seed: 20261215
worlds:
  heldout_0: office rooms off a corridor
  heldout_1: warehouse shelving aisles
  heldout_2: office rooms off a corridor
  heldout_3: warehouse shelving aisles
  heldout_4: office rooms off a corridor
  heldout_5: warehouse shelving aisles
  heldout_6: clutter belt
  heldout_7: small maze
  heldout_8: cylinder forest patches
  heldout_9: scattered boxes
