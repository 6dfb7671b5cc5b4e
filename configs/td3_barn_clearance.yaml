# td3_barn_800k.yaml with a clearance term in the reward (issue 14). The td3_barn.yaml seeds
# fail the challenge's worlds 0-49 by clipping cylinders in dense clusters; the contact penalty
# (-1) teaches that only from the contact, which ends the episode, while every step before it
# the scan shows the approach. This config charges each step for its nearest laser return
# inside 0.35 m, linearly from 0 there to -1 at the sensor (envs/reward.py; not the thesis's
# eq. 4.1, whose terms are unchanged). 0.35 m from the laser, which sits on the centre line
# 0.12 m ahead of base_link, is 13.5 cm of side clearance for the 0.43 m wide Jackal: a gap the
# robot fits through costs a little, a cylinder dead ahead costs up to a collision's worth.
# Chosen on worlds 0-49 only.
# Run it with:  ros_jackal_ext train --config configs/td3_barn_clearance.yaml --seed 1
base: td3_barn_800k.yaml        # every value not set below
env:
  kwargs:
    clearance_reward: -1.0      # per step at zero range (td3_barn.yaml: 0, eq. 4.1 as is)
    clearance_distance: 0.35    # m from the laser
