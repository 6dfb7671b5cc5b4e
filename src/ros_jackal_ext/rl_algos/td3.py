"""TD3 (Fujimoto et al. 2018) as the thesis trains it: chapter 2, equations 2.1-2.11.

The update reads like CleanRL's ``td3_continuous_action.py``: one straight-line function with one
named tensor per line of Algorithm 1. Everything here works with actions in [-1, 1]; the env's Box
(v in [-1, 2] m/s, w in [-3.14, 3.14] rad/s) appears only at the env boundary
(:mod:`ros_jackal_ext.rl_algos.actions`).
"""

from __future__ import annotations

import copy
import logging
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
import torch
from torch import nn

from ros_jackal_ext.config import from_dict, spec, to_dict
from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.rl_algos import serialize
from ros_jackal_ext.rl_algos.actions import explore
from ros_jackal_ext.rl_algos.nets import (
    MAX_FEATURES,
    MAX_HIDDEN,
    MAX_LAYERS,
    MAX_STACK,
    Actor,
    NetSizes,
    TwinCritic,
)
from ros_jackal_ext.rl_algos.precision import Precision, choose_precision
from ros_jackal_ext.rl_algos.replay import Batch

__all__ = ["TD3", "TD3Config", "resolve_device", "soft_update"]

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class TD3Config:
    """TD3 hyper-parameters; defaults are the thesis run (extended_notes.md section 7)."""

    actor_lr: float = spec(1e-5, low=0.0, low_open=True)
    """Adam learning rate of the actor (alpha in eq 2.3)."""
    critic_lr: float = spec(2e-5, low=0.0, low_open=True)
    """Adam learning rate of both critics (eqs 2.5, 2.6)."""
    batch_size: int = spec(128, low=1)
    """Transitions per update (N in eqs 2.3, 2.5, 2.6)."""
    gamma: float = spec(0.99, low=0.0, high=1.0, low_open=True)
    """Discount factor."""
    tau: float = spec(0.005, low=0.0, high=1.0, low_open=True)
    """Polyak rate of the target networks (eqs 2.9, 2.11)."""
    policy_noise: float = spec(0.2, low=0.0)
    """Std of the target policy smoothing noise (sigma~ in eq 2.8), in normalised action units."""
    noise_clip: float = spec(0.5, low=0.0)
    """Clip c of the target policy smoothing noise (eq 2.8)."""
    policy_freq: int = spec(2, low=1)
    """Critic updates per actor and target update (upstream's update_actor_freq)."""
    n_step: int = spec(4, low=1)
    """Steps of the n-step return."""
    exploration_noise_start: float = spec(0.1, low=0.0)
    """Std of the Gaussian exploration noise at the start of training, normalised units."""
    exploration_noise_end: float = spec(0.0999, low=0.0)
    """Std of the exploration noise at the end (linear schedule over training steps)."""
    hidden: int = spec(512, low=1, high=MAX_HIDDEN)
    """Width of every hidden layer."""
    encoder_layers: int = spec(2, low=1, high=MAX_LAYERS)
    """Linear+ReLU layers of each observation encoder."""
    head_layers: int = spec(2, low=1, high=MAX_LAYERS)
    """Linear+ReLU layers of each head.

    Upstream's num_layers key is unused; this is the real one."""
    laser_pool: int = spec(1, low=1, high=MAX_FEATURES)
    """Min-pool window over the 720 beams before the encoders (1: the thesis's raw beams)."""
    layer_norm: bool = spec(False)
    """LayerNorm before every hidden ReLU of actor and critics (the thesis: none)."""
    stack_frame: int = spec(1, low=1, high=MAX_STACK)
    """Observation frames stacked (history length)."""
    obs_dim: int = spec(724, low=1, high=MAX_FEATURES)
    """Features per frame: 720 laser + 2 goal + 2 last action."""
    action_dim: int = spec(2, low=1, high=MAX_FEATURES)
    """Action components (v, w)."""
    buffer_size: int = spec(800_000, low=2)
    """Replay buffer capacity in observation rows."""
    bf16: bool | Literal["auto"] = spec("auto")
    """Run forward/backward passes under bfloat16 autocast: true, false, or auto.

    auto: only where the device has native bf16 and a short measurement on this network finds
    it faster (rl_algos/precision.py); emulated bf16 ran the thesis update 24x slower than fp32.
    Losses, Adam and targets stay fp32 either way."""
    seed: int = spec(0, low=0)
    """Seed of the network initialisation and the target-noise generator."""
    device: str = spec("auto", choices=("auto", "cpu", "cuda"))
    """Where the learner's updates run: cuda, cpu, or auto (cuda when a GPU is visible).

    Rollout actors always run on the CPU; published weights are CPU tensors either way."""

    @property
    def sizes(self) -> NetSizes:
        """The network sizes part of the config."""
        return NetSizes(obs_dim=self.obs_dim, stack_frame=self.stack_frame,
                        action_dim=self.action_dim, hidden=self.hidden,
                        encoder_layers=self.encoder_layers, head_layers=self.head_layers,
                        laser_pool=self.laser_pool, layer_norm=self.layer_norm)

    def exploration_noise(self, progress: float) -> float:
        """Exploration std at ``progress`` = env steps done / total env steps.

        ``progress`` is clipped to [0, 1].
        """
        fraction = min(max(progress, 0.0), 1.0)
        return self.exploration_noise_start + fraction * (
            self.exploration_noise_end - self.exploration_noise_start)


def resolve_device(name: str) -> torch.device:
    """``td3.device`` -> a torch device; cuda without a GPU is an error naming the key."""
    available = torch.cuda.is_available()
    if name == "cuda" and not available:
        msg = "expected a visible CUDA GPU for 'cuda', got none (use 'cpu' or 'auto')"
        raise ConfigError(msg, where="td3", field="td3.device")
    if name == "auto":
        name = "cuda" if available else "cpu"
        if not available:
            log.info("td3.device auto: no CUDA GPU visible, the learner runs on the CPU")
    return torch.device(name)


@torch.no_grad()
def soft_update(target: nn.Module, source: nn.Module, tau: float) -> None:
    """Polyak averaging, target <- tau * source + (1 - tau) * target (eqs 2.9, 2.11)."""
    target_params: list[torch.Tensor] = list(target.parameters())
    torch._foreach_mul_(target_params, 1.0 - tau)
    torch._foreach_add_(target_params, list(source.parameters()), alpha=tau)


class TD3:
    """Actor, twin critic, their targets and Adam optimisers; :meth:`update` is Algorithm 1."""

    def __init__(self, config: TD3Config, precision: Precision | None = None) -> None:
        """Build the networks and their optimisers.

        ``precision`` is a choice made earlier (a resumed run's); without it ``config.bf16`` is
        resolved here (``auto`` measures for a few seconds).
        """
        self.config = config
        self.device = resolve_device(config.device)
        self.precision = precision or choose_precision(config, self.device)
        with torch.random.fork_rng(devices=[]):  # seed the initialisation, not the process
            torch.manual_seed(config.seed)  # on the CPU, so every device starts from one init
            self.actor = Actor(config.sizes).to(self.device)
            self.critic = TwinCritic(config.sizes).to(self.device)
        self.actor_target = copy.deepcopy(self.actor).requires_grad_(False)  # eq 2.7
        self.critic_target = copy.deepcopy(self.critic).requires_grad_(False)  # eq 2.10
        self.actor_optimizer = torch.optim.Adam(self.actor.parameters(), lr=config.actor_lr,
                                                fused=True)
        self.critic_optimizer = torch.optim.Adam(self.critic.parameters(), lr=config.critic_lr,
                                                 fused=True)
        self.generator = torch.Generator(self.device).manual_seed(config.seed)  # target noise
        self.num_updates = 0

    def act(self, obs: np.ndarray, noise_std: float, rng: np.random.Generator) -> np.ndarray:
        """pi(s) + N(0, noise_std), clipped to [-1, 1]; [action_dim] or [batch, action_dim]."""
        return explore(self.actor.infer(obs), noise_std, rng)

    def update(self, batch: Batch, *, log: bool = True) -> dict[str, float]:
        """One critic update, and every ``policy_freq``-th call an actor and target update.

        Args:
            batch: n-step transitions from :class:`ReplayBuffer`.
            log: compute the logged scalars (grad norms, Q means); False skips that work.

        Returns:
            Critic_loss, Critic_grad_norm, Q1_mean, Q2_mean, Target_Q_mean, and after an actor
            update also Actor_loss, Actor_grad_norm (empty when ``log`` is False).
        """
        cfg = self.config
        if self.device.type != "cpu":  # sampled on the CPU; one copy of the batch per update
            batch = Batch(*(t.to(self.device, non_blocking=True) for t in batch))
        autocast = torch.autocast(self.device.type, dtype=torch.bfloat16,
                                  enabled=self.precision.bf16)
        self.num_updates += 1
        with torch.no_grad():
            # eq 2.8: target policy smoothing, noise clipped to [-c, c] and the action to [-1, 1]
            noise = torch.randn(batch.actions.shape, generator=self.generator, device=self.device)
            target_noise = (noise * cfg.policy_noise).clamp(-cfg.noise_clip, cfg.noise_clip)
            # Output layers run in fp32 even under autocast (nets.py), so every tensor from here
            # on (targets, losses) is fp32.
            with autocast:
                target_action = self.actor_target(batch.next_observations)  # [batch, act]
            next_action = (target_action + target_noise).clamp(-1.0, 1.0)  # [batch, act]
            with autocast:
                next_q = self.critic_target(batch.next_observations, next_action)  # [2, batch]
            min_next_q = next_q.min(dim=0).values  # [batch], clipped double Q (eq 2.4)
            # eq 2.4 with n-step returns: y = R_n + not_done * gamma^k * min Q'(s_{t+k}, a~)
            td_target = batch.rewards + batch.not_dones * batch.discounts * min_next_q
        with autocast:
            q = self.critic(batch.observations, batch.actions)  # [2, batch]
        critic_loss = ((q - td_target) ** 2).mean(dim=1).sum()  # eqs 2.5 + 2.6
        self.critic_optimizer.zero_grad(set_to_none=True)
        critic_loss.backward()
        info: dict[str, float] = {}
        if log:
            info = {"Critic_loss": critic_loss.item(),
                    "Critic_grad_norm": _grad_norm(self.critic.parameters()),
                    "Q1_mean": q[0].mean().item(), "Q2_mean": q[1].mean().item(),
                    "Target_Q_mean": td_target.mean().item()}
        self.critic_optimizer.step()

        if self.num_updates % cfg.policy_freq == 0:  # delayed policy update
            actor_params = list(self.actor.parameters())
            with autocast:
                q1_pi = self.critic(batch.observations, self.actor(batch.observations),
                                    members=1)  # [1, batch]
            actor_loss = -q1_pi.mean()  # eqs 2.1-2.3: ascend Q1(s, pi(s))
            # Gradients for the actor only: the critic's weight gradients are never needed here.
            for p, g in zip(actor_params, torch.autograd.grad(actor_loss, actor_params),
                            strict=True):
                p.grad = g
            if log:
                info["Actor_loss"] = actor_loss.item()
                info["Actor_grad_norm"] = _grad_norm(actor_params)
            self.actor_optimizer.step()
            soft_update(self.actor_target, self.actor, cfg.tau)  # eq 2.9
            soft_update(self.critic_target, self.critic, cfg.tau)  # eq 2.11
        return info

    # --- weight shipping and checkpoints (tensors for safetensors, metadata as JSON) ---

    def actor_tensors(self) -> dict[str, torch.Tensor]:
        """The actor's weights as contiguous CPU tensors, for shipping to rollout actors."""
        return {k: v.detach().cpu().contiguous() for k, v in self.actor.state_dict().items()}

    def load_actor_tensors(self, tensors: dict[str, torch.Tensor]) -> None:
        """Load weights produced by :meth:`actor_tensors` (strict: names and shapes must match)."""
        serialize.load_module(self.actor, tensors, where="actor tensors")

    def state_tensors(self) -> tuple[dict[str, torch.Tensor], dict[str, Any]]:
        """All learner state: networks, targets, both Adams, the noise RNG; plus JSON metadata."""
        tensors: dict[str, torch.Tensor] = {}
        meta: dict[str, Any] = {"config": to_dict(self.config), "num_updates": self.num_updates,
                                "precision": self.precision.to_dict()}
        for name, module in self._modules().items():
            tensors.update({f"{name}.{k}": v.detach().cpu().contiguous()
                            for k, v in module.state_dict().items()})
        for name, opt in self._optimizers().items():
            opt_tensors, meta[name] = serialize.flatten_optimizer(opt)
            tensors.update({f"{name}.{k}": v.cpu() for k, v in opt_tensors.items()})
        tensors["generator"] = self.generator.get_state()
        meta["generator_device"] = self.device.type
        return tensors, meta

    def load_state_tensors(self, tensors: dict[str, torch.Tensor], meta: dict[str, Any]) -> None:
        """Restore what :meth:`state_tensors` saved; the network sizes must match this config."""
        saved = from_dict(TD3Config, meta["config"], where="checkpoint metadata", prefix="config")
        if saved.sizes != self.config.sizes:
            serialize.mismatch("checkpoint metadata", "config", self.config.sizes, saved.sizes)
        for name, module in self._modules().items():
            serialize.load_module(module, serialize.strip_prefix(tensors, name), where=name)
        for name, opt in self._optimizers().items():
            serialize.load_optimizer(opt, serialize.strip_prefix(tensors, name), meta[name],
                                     where=name)
        for opt, lr in ((self.actor_optimizer, self.config.actor_lr),
                        (self.critic_optimizer, self.config.critic_lr)):
            for group in opt.param_groups:  # this run's config wins over the checkpoint's
                group["lr"] = lr
        if meta.get("generator_device", "cpu") == self.device.type:
            self.generator.set_state(tensors["generator"])
        else:  # a CPU run resumed on a GPU (or back): the noise stream restarts, seeded
            log.warning("checkpoint's target-noise generator is a %s one; reseeding it on %s",
                        meta.get("generator_device", "cpu"), self.device.type)
            self.generator.manual_seed(self.config.seed + int(meta["num_updates"]))
        self.num_updates = int(meta["num_updates"])

    def _modules(self) -> dict[str, nn.Module]:
        return {"actor": self.actor, "critic": self.critic, "actor_target": self.actor_target,
                "critic_target": self.critic_target}

    def _optimizers(self) -> dict[str, torch.optim.Optimizer]:
        return {"actor_optimizer": self.actor_optimizer,
                "critic_optimizer": self.critic_optimizer}


def _grad_norm(params: Any) -> float:
    grads = [p.grad for p in params if p.grad is not None]
    return float(torch.nn.utils.get_total_norm(grads))

