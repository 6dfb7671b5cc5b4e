# td3_barn_800k.yaml deciding at 10 Hz instead of 5 Hz. Issue 14: the BARN model's failures on
# the challenge's worlds 0-49 clip a cylinder in the dense clusters, where at 2 m/s one 0.2 s
# action carries the robot 0.4 m, more than a typical gap is long; at 0.1 s it can correct twice
# as often. Every horizon stays the same in seconds: gamma 0.995 per 0.1 s step is 0.99 per
# 0.2 s (0.951 per second in both), n_step 8 spans the same 0.8 s as n_step 4, the step cap is
# the same 100 s, and 1.2M env steps are the same 120k simulated seconds as 600k steps at 5 Hz
# (the 800k seeds passed 90 % training success at 380-530k steps). The policy file records
# the 0.1 s period, so every evaluation decides at 10 Hz too. Chosen on worlds 0-49 only.
# Run it with:  ros_jackal_ext train --config configs/td3_barn_10hz.yaml --seed 1
base: td3_barn_800k.yaml        # every value not set below
env:
  kwargs:
    time_step: 0.1              # s per action, 10 Hz (td3_barn_800k.yaml: 0.2)
    max_step: 1000              # 100 s at 0.1 s per step: the protocol's timeout
td3:
  gamma: 0.995                  # per step (0.99 per 0.2 s)
  n_step: 8                     # 0.8 s of rewards, as n_step 4 at 5 Hz
training:
  max_steps: 1200000            # env steps, 120k simulated seconds
