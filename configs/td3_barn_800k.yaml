# td3_barn.yaml trained twice as long: 800k env steps instead of 400k. Issue 14: every
# td3_barn.yaml seed was still improving at its stop (the shipped seed first passed 90 % training
# success at 383k of 400k steps), and its failures on the challenge's worlds 0-49 are collisions
# in the dense clusters, the skill that improves last. The exploration noise still decays
# linearly from 0.3 to 0.05 over max_steps, now over 800k steps. Chosen on worlds 0-49 only.
# Run it with:  ros_jackal_ext train --config configs/td3_barn_800k.yaml --seed 1
base: td3_barn.yaml             # every value not set below
training:
  max_steps: 800000             # env steps (td3_barn.yaml: 400000)
