# td3_barn.yaml with the forward speed capped at 1.2 m/s (max_v; td3_barn.yaml: 2.0). Issue 14:
# the three td3_barn.yaml seeds fail BARN worlds mostly by colliding early at full speed, while
# their metric is already saturated: the protocol's metric is t_opt / clip(t, 2 t_opt, 8 t_opt)
# with t_opt = length / 2 m/s, so any run at 1 m/s or more on average along the reference path
# scores the maximum 0.5. 1.2 m/s leaves 20 % for a path longer than the reference path and for
# accelerating, and halves nothing of the metric while the robot covers 0.24 m per 0.2 s step
# instead of 0.4 m. Everything else is td3_barn.yaml's; chosen on worlds 0-49 only.
# Run it with:  ros_jackal_ext train --config configs/td3_barn_capped.yaml --seed 1
base: td3_barn.yaml             # every value not set below
env:
  kwargs:
    max_v: 1.2                  # m/s (td3_barn.yaml: 2.0)
