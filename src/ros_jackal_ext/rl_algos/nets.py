"""ros_jackal's MLP actor and twin critic (ros_jackal_notes.md section 10), and two options.

Actor: flatten(stack_frame x 724) -> encoder 2x512 ReLU -> head 2x512 ReLU -> Linear -> tanh.
Critic: two Q functions, each with its own encoder: encoder(s) ++ a -> head (514 -> 512 -> 512)
-> Linear -> 1.

Options (off in the thesis config, used by configs/td3_extended_fast.yaml): ``laser_pool``
min-pools the 720 beams in windows of that many (the nearest return of each sector, so no
obstacle is averaged away) before the encoder, and ``layer_norm`` puts a LayerNorm before every
hidden ReLU (as DroQ and CrossQ do, which keeps Q learning stable at high learning rates).

The twin critic keeps both members' weights stacked along a leading axis of size 2 so one batched
matmul evaluates both Q functions (the maths is that of two separate MLPs; the test
checks it against plain per-member ``F.linear`` layers).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import torch
import torch.nn.functional as F  # noqa: N812
from torch import nn

from ros_jackal_ext.config import spec
from ros_jackal_ext.errors import ConfigError

__all__ = ["Actor", "NetSizes", "TwinCritic", "features", "mlp"]

MAX_FEATURES = 1 << 20
"""Inputs per frame, actions, beams: a LiDAR has thousands of beams, not millions."""
MAX_STACK = 1024
"""Frames of history."""
MAX_HIDDEN = 1 << 16
"""Layer width: 65,536 is 128 times the thesis's; a file claiming more is damaged or hostile
(sizes are checked before a network is built, which allocates hidden^2 floats per layer)."""
MAX_LAYERS = 64
"""Layers per encoder or head: the thesis has 2 each."""


@dataclass(frozen=True)
class NetSizes:
    """Network sizes shared by actor and critic (the thesis: 724 -> 512x4 -> 2)."""

    obs_dim: int = spec(724, low=1, high=MAX_FEATURES)
    """Features per frame: 720 laser beams + 2 goal + 2 last action."""
    stack_frame: int = spec(1, low=1, high=MAX_STACK)
    """Frames of history stacked in one observation."""
    action_dim: int = spec(2, low=1, high=MAX_FEATURES)
    """Linear and angular velocity, normalised to [-1, 1]."""
    hidden: int = spec(512, low=1, high=MAX_HIDDEN)
    """Width of every hidden layer (encoder and head)."""
    encoder_layers: int = spec(2, low=1, high=MAX_LAYERS)
    """Linear+ReLU layers of the observation encoder."""
    head_layers: int = spec(2, low=1, high=MAX_LAYERS)
    """Linear+ReLU layers of the head after the encoder (upstream's unused num_layers is not it)."""
    laser_beams: int = spec(720, low=0, high=MAX_FEATURES)
    """Leading features of each frame that are LiDAR ranges (what ``laser_pool`` pools)."""
    laser_pool: int = spec(1, low=1, high=MAX_FEATURES)
    """Min-pool window over the beams (1: none; 8 turns 720 beams into 90 sectors of 3 deg)."""
    layer_norm: bool = False
    """LayerNorm (with gain and bias) before every hidden ReLU of actor and critics."""

    def __post_init__(self) -> None:
        if self.laser_pool > 1 and (not 0 < self.laser_beams <= self.obs_dim
                                    or self.laser_beams % self.laser_pool):
            msg = (f"expected laser_pool ({self.laser_pool}) to divide laser_beams "
                   f"({self.laser_beams}) <= obs_dim ({self.obs_dim})")
            raise ConfigError(msg, where="network sizes", field="laser_pool")

    @property
    def flat_obs_dim(self) -> int:
        """Length of the flattened raw observation (what the env emits, all frames)."""
        return self.stack_frame * self.obs_dim

    @property
    def features_dim(self) -> int:
        """Length of the encoders' input: the observation after laser pooling."""
        if self.laser_pool == 1:
            return self.flat_obs_dim
        pooled = self.laser_beams // self.laser_pool + self.obs_dim - self.laser_beams
        return self.stack_frame * pooled


def features(obs: torch.Tensor, sizes: NetSizes) -> torch.Tensor:
    """Raw observations [batch, stack_frame, obs_dim] (or flat) -> encoder input [batch, features].

    With ``laser_pool`` k each frame's beams become ``laser_beams / k`` sector minima; the goal
    and last-action features pass through unchanged.
    """
    if sizes.laser_pool == 1:
        return obs.flatten(1)
    frames = obs.reshape(obs.shape[0], sizes.stack_frame, sizes.obs_dim)
    beams = frames[..., :sizes.laser_beams]
    sectors = beams.unflatten(-1, (-1, sizes.laser_pool)).amin(dim=-1)
    return torch.cat([sectors, frames[..., sizes.laser_beams:]], dim=-1).flatten(1)


def _full_precision(x: torch.Tensor) -> torch.autocast:
    """Autocast off: output layers run in fp32 even inside a bf16 region.

    A bf16 Q value near the thesis's returns (about 27) is quantised to steps of 0.125, larger
    than a typical per-step reward difference; the 512 -> 1 layer costs nothing in fp32.
    """
    return torch.autocast(x.device.type, enabled=False)


def mlp(in_dim: int, hidden: int, layers: int, *, layer_norm: bool = False) -> nn.Sequential:
    """``layers`` x (Linear [+ LayerNorm] + ReLU): the first from ``in_dim``, then ``hidden``."""
    modules: list[nn.Module] = []
    for i in range(layers):
        modules.append(nn.Linear(in_dim if i == 0 else hidden, hidden))
        if layer_norm:
            modules.append(nn.LayerNorm(hidden))
        modules.append(nn.ReLU())
    return nn.Sequential(*modules)


class Actor(nn.Module):
    """Deterministic policy pi(s) in [-1, 1]^action_dim."""

    def __init__(self, sizes: NetSizes) -> None:
        super().__init__()
        self.sizes = sizes
        norm = sizes.layer_norm
        self.encoder = mlp(sizes.features_dim, sizes.hidden, sizes.encoder_layers, layer_norm=norm)
        self.head = mlp(sizes.hidden, sizes.hidden, sizes.head_layers, layer_norm=norm)
        self.out = nn.Linear(sizes.hidden, sizes.action_dim)

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        """Obs [batch, stack_frame, obs_dim] (or already flat) -> actions [batch, action_dim]."""
        h = self.head(self.encoder(features(obs, self.sizes)))
        with _full_precision(h):
            return torch.tanh(self.out(h.float()))

    def infer(self, obs: np.ndarray) -> np.ndarray:
        """pi(s) for numpy observations, no autograd.

        Returns [action_dim] for one observation ([obs_dim] or [stack_frame, obs_dim]) and
        [batch, action_dim] otherwise; a 3-D input is always a batch.
        """
        flat = self.sizes.flat_obs_dim
        x = torch.as_tensor(np.asarray(obs, dtype=np.float32)).reshape(-1, flat)
        with torch.inference_mode():
            action = self(x.to(self.out.weight.device)).cpu().numpy()  # [batch, action_dim]
        return action[0] if x.shape[0] == 1 and np.ndim(obs) < 3 else action


class TwinCritic(nn.Module):
    """Q1 and Q2 with separate weights, stacked as [2, out, in] so both run in one bmm.

    Layer list: encoder layers (input: flat obs), head layers (first input: hidden + action_dim),
    then the scalar output layer. Initialisation matches ``nn.Linear``'s default,
    U(-1/sqrt(fan_in), 1/sqrt(fan_in)) for weights and biases, independently per member. With
    ``layer_norm`` every hidden layer also has a LayerNorm gain (ones) and bias (zeros) per member,
    applied before its ReLU and computed in fp32.
    """

    n_members = 2

    def __init__(self, sizes: NetSizes) -> None:
        super().__init__()
        self.sizes = sizes
        dims = [sizes.features_dim] + [sizes.hidden] * sizes.encoder_layers
        head_in = sizes.hidden + sizes.action_dim
        dims_head = [head_in] + [sizes.hidden] * sizes.head_layers + [1]
        shapes = list(zip(dims[1:], dims[:-1], strict=True))
        shapes += list(zip(dims_head[1:], dims_head[:-1], strict=True))
        self.n_encoder = sizes.encoder_layers
        self.weights = nn.ParameterList(
            [nn.Parameter(torch.empty(self.n_members, o, i)) for o, i in shapes])
        self.biases = nn.ParameterList(
            [nn.Parameter(torch.empty(self.n_members, o)) for o, _ in shapes])
        hidden_layers = len(shapes) - 1 if sizes.layer_norm else 0
        self.norm_gains = nn.ParameterList(
            [nn.Parameter(torch.ones(self.n_members, sizes.hidden)) for _ in range(hidden_layers)])
        self.norm_biases = nn.ParameterList(
            [nn.Parameter(torch.zeros(self.n_members, sizes.hidden)) for _ in range(hidden_layers)])
        self.reset_parameters()

    def reset_parameters(self) -> None:
        """nn.Linear's default initialisation, per member."""
        with torch.no_grad():
            for w, b in zip(self.weights, self.biases, strict=True):
                bound = 1.0 / math.sqrt(w.shape[2])
                w.uniform_(-bound, bound)
                b.uniform_(-bound, bound)

    def forward(self, obs: torch.Tensor, actions: torch.Tensor, members: int = 2) -> torch.Tensor:
        """Q values [members, batch] of the first ``members`` critics (1: Q1 only, for the actor).

        Args:
            obs: [batch, stack_frame, obs_dim] or [batch, flat_obs_dim].
            actions: [batch, action_dim], normalised to [-1, 1].
            members: 2 for (Q1, Q2), 1 for Q1 alone.
        """
        # Activations are kept feature-major, [m, features, batch], so every layer is a plain
        # W @ h on contiguous tensors (no transposed copies in forward or backward).
        x = features(obs, self.sizes)  # [batch, features]
        w0, b0 = self._layer(0, members)
        m, hidden, flat = w0.shape
        # The first layer sees the same input for every member: one [m*hidden, batch] GEMM.
        h = torch.addmm(b0.reshape(m * hidden, 1), w0.reshape(m * hidden, flat), x.t())
        h = torch.relu(self._norm(0, h.view(m, hidden, -1), members))  # [m, hidden, batch]
        n_layers = len(self.weights)
        for i in range(1, n_layers - 1):
            if i == self.n_encoder:  # encoder output ++ action -> head
                a = actions.t().to(h.dtype).unsqueeze(0).expand(m, -1, -1)  # [m, act, batch]
                h = torch.cat([h, a], dim=1)
            w, b = self._layer(i, members)
            h = torch.relu(self._norm(i, torch.baddbmm(b.unsqueeze(2), w, h), members))
        w, b = self._layer(n_layers - 1, members)
        with _full_precision(h):
            q = torch.baddbmm(b.unsqueeze(2), w, h.float())  # [m, 1, batch]
        return q.squeeze(1)  # [m, batch]

    def _norm(self, i: int, h: torch.Tensor, members: int) -> torch.Tensor:
        """LayerNorm over the features of hidden layer ``i`` ([m, features, batch]), if enabled.

        In fp32 (bf16 statistics of 128-512 features are too coarse), through the fused
        ``F.layer_norm`` on a [m, batch, features] view: 1.7x faster than var_mean arithmetic.
        """
        if not self.sizes.layer_norm:
            return h
        gain, bias = self.norm_gains[i], self.norm_biases[i]
        if members != self.n_members:
            gain, bias = gain[:members], bias[:members]
        with _full_precision(h):
            x = F.layer_norm(h.float().transpose(1, 2), (h.shape[1],)).transpose(1, 2)
            x = torch.addcmul(bias.unsqueeze(2), x, gain.unsqueeze(2))
        return x.to(h.dtype)

    def _layer(self, i: int, members: int) -> tuple[torch.Tensor, torch.Tensor]:
        """Layer ``i``'s stacked weights for the first ``members`` critics.

        The full parameter is used as-is when all members run: a slice, even a full one, costs
        a zero-filled gradient buffer and a copy in backward.
        """
        w, b = self.weights[i], self.biases[i]
        if members == self.n_members:
            return w, b
        return w[:members], b[:members]
