# td3_barn_800k.yaml with a safety margin: a step whose scan shows a return within 5 cm of the
# footprint ends the episode as a contact would (env kwarg safety_margin; the evaluation env
# never sets it, so the protocol's collisions stay the true contacts). Issue 14: the BARN
# model's failures on the challenge's worlds clip a cylinder at speed; the soft clearance term
# (td3_barn_clearance.yaml) did not change that. The DWA shield, which keeps 8 cm, does.
# Chosen on worlds 0-49 only.
# Run it with:  ros_jackal_ext train --config configs/td3_barn_margin.yaml --seed 1
base: td3_barn_800k.yaml        # every value not set below
env:
  kwargs:
    safety_margin: 0.05         # m from the footprint (td3_barn_800k.yaml: 0, off)
