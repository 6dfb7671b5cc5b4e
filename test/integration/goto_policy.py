"""A hand-weighted "turn towards the goal and drive" actor, saved like a trained one.

It lets the policy-node test run the real deployment path (safetensors file -> load_policy ->
the env's observation -> /cmd_vel) without a training run. Hidden width 4:
``relu(gy)``, ``relu(-gy)``, a constant and ``relu(-gx)`` of the robot-frame goal
(obs[720:722] = g / 5 - 1), carried through identity layers; then
``w = tanh(0.3 (relu(gy) - relu(-gy) + relu(-gx)))`` and ``v`` a constant 0.6 m/s.
"""

from __future__ import annotations

import math
from pathlib import Path

import torch

from ros_jackal_ext.rl_algos import save_policy
from ros_jackal_ext.rl_algos.nets import Actor, NetSizes

LOW, HIGH = (-1.0, -3.14), (2.0, 3.14)
SPEED = 0.6  # m/s
GAIN = 0.3  # 1/m: small enough not to overshoot the heading at 5 Hz


def write_goto_policy(path: Path) -> Path:
    actor = Actor(NetSizes(hidden=4))
    layers = [m for m in actor.modules() if isinstance(m, torch.nn.Linear)]
    with torch.no_grad():
        for layer in layers:
            layer.weight.zero_()
            layer.bias.zero_()
        first, *middle, out = layers
        gx, gy = 720, 721  # g = 5 * (obs + 1)
        first.weight[0, gy], first.bias[0] = 5.0, 5.0
        first.weight[1, gy], first.bias[1] = -5.0, -5.0
        first.bias[2] = 1.0
        first.weight[3, gx], first.bias[3] = -5.0, -5.0
        for layer in middle:
            layer.weight.copy_(torch.eye(4))
        v_norm = 2.0 * (SPEED - LOW[0]) / (HIGH[0] - LOW[0]) - 1.0
        out.weight[0, 2] = math.atanh(v_norm)
        out.weight[1, 0], out.weight[1, 1], out.weight[1, 3] = GAIN, -GAIN, GAIN
    save_policy(path, actor, LOW, HIGH, 0.2)
    return path
