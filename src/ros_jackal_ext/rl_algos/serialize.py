"""Tensors + JSON instead of pickle: modules, Adam state, and the deployable actor file.

An optimizer's state_dict mixes tensors (moments, step counts) with plain values (lr, betas);
:func:`flatten_optimizer` splits it into a flat ``{name: tensor}`` map for safetensors and a
JSON-able dict, and :func:`load_optimizer` joins them back. The actor file written by
:func:`save_policy` is one safetensors file whose header metadata holds the JSON that
:func:`load_policy` needs to rebuild the network (sizes, action bounds) and to run it at the
rate it was trained at (``time_step``, the env's seconds per action), so weights and metadata
can never get out of step.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import safetensors
import safetensors.torch
import torch
from torch import nn

from ros_jackal_ext.atomic import atomic_write_bytes
from ros_jackal_ext.config import from_dict, to_dict
from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.files import require_regular_file
from ros_jackal_ext.paths import resolve_model
from ros_jackal_ext.rl_algos.actions import scale_action
from ros_jackal_ext.rl_algos.nets import Actor, NetSizes

__all__ = ["LEGACY_TIME_STEP", "META_KEY", "Policy", "check_time_step", "flatten_optimizer",
           "load_module", "load_optimizer", "load_policy", "mismatch", "save_policy",
           "strip_prefix"]

ACTOR_FILE_FORMAT = "ros_jackal_ext.actor/1"
META_KEY = "ros_jackal_ext"
LEGACY_TIME_STEP = 0.2
"""The period (s) of actor files without ``time_step``: every policy before it decided at 5 Hz."""


def mismatch(where: str, field: str, expected: Any, got: Any) -> None:
    """Raise the canonical 'expected X, got Y' error."""
    msg = f"expected {expected}, got {got}"
    raise ConfigError(msg, where=where, field=field)


def strip_prefix(tensors: Mapping[str, torch.Tensor], prefix: str) -> dict[str, torch.Tensor]:
    """The entries named ``prefix.<rest>``, keyed by ``<rest>``."""
    head = f"{prefix}."
    return {k[len(head):]: v for k, v in tensors.items() if k.startswith(head)}


def load_module(module: nn.Module, tensors: Mapping[str, torch.Tensor], *, where: str,
                assign: bool = True) -> None:
    """load_state_dict with an error that names the missing, unexpected or mis-shaped entry.

    ``assign=False`` only checks names and shapes (a module on the meta device has no storage).
    """
    own = module.state_dict()
    if set(own) != set(tensors):
        missing, extra = sorted(set(own) - set(tensors)), sorted(set(tensors) - set(own))
        mismatch(where, "tensors", f"names {sorted(own)}", f"missing {missing}, unexpected {extra}")
    for name, value in own.items():
        if tuple(tensors[name].shape) != tuple(value.shape):
            mismatch(where, name, f"shape {list(value.shape)}", list(tensors[name].shape))
    if assign:
        module.load_state_dict(dict(tensors))


def flatten_optimizer(optimizer: torch.optim.Optimizer
                      ) -> tuple[dict[str, torch.Tensor], dict[str, Any]]:
    """Split an optimizer's state_dict into ``{"state.<param>.<key>": tensor}`` and JSON."""
    state_dict = optimizer.state_dict()
    tensors: dict[str, torch.Tensor] = {}
    for param_id, entries in state_dict["state"].items():
        for key, value in entries.items():
            if not isinstance(value, torch.Tensor):
                mismatch("optimizer state", f"{param_id}.{key}", "a tensor", type(value).__name__)
            tensors[f"state.{param_id}.{key}"] = value.detach().contiguous()
    return tensors, {"param_groups": to_dict(state_dict["param_groups"])}


def load_optimizer(optimizer: torch.optim.Optimizer, tensors: Mapping[str, torch.Tensor],
                   meta: Mapping[str, Any], *, where: str) -> None:
    """Inverse of :func:`flatten_optimizer`; moment shapes must match the parameters."""
    groups = [dict(g) for g in meta["param_groups"]]
    for group in groups:
        if "betas" in group:
            group["betas"] = tuple(group["betas"])
    params = [p for g in optimizer.param_groups for p in g["params"]]
    state: dict[int, dict[str, torch.Tensor]] = {}
    for name, value in tensors.items():
        _, param_id, key = name.split(".", 2)
        index = int(param_id)
        if index >= len(params):
            mismatch(where, name, f"a parameter index < {len(params)}", index)
        if value.dim() > 0 and tuple(value.shape) != tuple(params[index].shape):
            mismatch(where, name, f"shape {list(params[index].shape)}", list(value.shape))
        state.setdefault(index, {})[key] = value
    optimizer.load_state_dict({"state": state, "param_groups": groups})


def save_policy(path: str | Path, actor: Actor, action_low: Sequence[float],
                action_high: Sequence[float], time_step: float) -> None:
    """Write the deployable actor: weights + JSON (sizes, action bounds, period), atomically.

    ``time_step`` is the training env's seconds per action: a policy run at another rate sees
    other dynamics (how far one action carries the robot), so evaluation and deployment read it.
    """
    meta = {"format": ACTOR_FILE_FORMAT, "sizes": to_dict(actor.sizes),
            "action_low": [float(v) for v in action_low],
            "action_high": [float(v) for v in action_high],
            "time_step": check_time_step(time_step, where=str(path))}
    tensors = {k: v.detach().cpu().contiguous() for k, v in actor.state_dict().items()}
    data = safetensors.torch.save(tensors, metadata={META_KEY: json.dumps(meta)})
    atomic_write_bytes(path, data)


TIME_STEP_RANGE = (1e-3, 10.0)
"""Control periods a policy file may claim (s): a robot's controller runs at 0.1-1000 Hz; 1e-300
would make a 100 s run take 1e302 steps and 1e9 would end every run in its first action."""


def check_time_step(value: Any, *, where: str) -> float:
    """A period in :data:`TIME_STEP_RANGE`, else the canonical error naming ``time_step``."""
    low, high = TIME_STEP_RANGE
    if isinstance(value, bool) or not isinstance(value, int | float) or \
            not (math.isfinite(value) and low <= value <= high):
        mismatch(where, "time_step", f"seconds in [{low:g}, {high:g}]", repr(value))
    return float(value)


def _bounds(meta: dict[str, Any], key: str, file: Path) -> np.ndarray:
    """An action bound list of finite numbers, else the error naming the file and the key."""
    value = meta.get(key)
    ok = isinstance(value, list) and value and all(
        isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v) for v in value)
    if not ok:
        mismatch(str(file), f"metadata.{key}", "a list of finite numbers", repr(value)[:80])
    return np.asarray(value, dtype=np.float32)


class Policy:
    """A loaded actor: ``policy(obs)`` -> deterministic action in the env's units.

    ``time_step`` is the period (s) it was trained to act at; callers step their env by it.
    """

    def __init__(self, actor: Actor, action_low: np.ndarray, action_high: np.ndarray,
                 time_step: float = LEGACY_TIME_STEP) -> None:
        self.actor = actor.eval()
        self.sizes = actor.sizes
        self.action_low = action_low
        self.action_high = action_high
        self.time_step = time_step

    def normalized(self, obs: np.ndarray) -> np.ndarray:
        """pi(s) in [-1, 1] (shapes as :meth:`Actor.infer`)."""
        return self.actor.infer(obs)

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        """pi(s) scaled to [action_low, action_high] (e.g. v m/s, w rad/s)."""
        return scale_action(self.normalized(obs), self.action_low, self.action_high)


def load_policy(path: str | Path) -> Policy:
    """Read a file written by :func:`save_policy` into a callable :class:`Policy`."""
    file = resolve_model(path)  # a bare name (extended) -> models/extended.safetensors
    require_regular_file(file)  # a FIFO would block safe_open for good
    try:
        with safetensors.safe_open(str(file), framework="pt") as handle:
            header = handle.metadata() or {}
            tensors = {k: handle.get_tensor(k) for k in handle.keys()}  # noqa: SIM118
    except (OSError, safetensors.SafetensorError) as err:
        msg = f"expected a safetensors actor file ({err})"
        raise ConfigError(msg, where=file) from err
    try:
        meta = json.loads(header[META_KEY])
    except (KeyError, json.JSONDecodeError) as err:
        msg = f"expected JSON metadata under '{META_KEY}'"
        raise ConfigError(msg, where=file, field="metadata") from err
    if not isinstance(meta, dict):
        mismatch(str(file), "metadata", "a JSON object", type(meta).__name__)
    if meta.get("format") != ACTOR_FILE_FORMAT:
        mismatch(str(file), "metadata.format", repr(ACTOR_FILE_FORMAT), repr(meta.get("format")))
    if "sizes" not in meta:
        mismatch(str(file), "metadata.sizes", "the network sizes", "nothing")
    sizes = from_dict(NetSizes, meta["sizes"], where=file, prefix="metadata.sizes")
    low, high = (_bounds(meta, key, file) for key in ("action_low", "action_high"))
    if low.shape != (sizes.action_dim,) or high.shape != low.shape or not (high > low).all():
        mismatch(str(file), "metadata.action_low/high",
                 f"{sizes.action_dim} bounds with high > low", f"{low.tolist()}, {high.tolist()}")
    time_step = check_time_step(meta.get("time_step", LEGACY_TIME_STEP),
                                where=f"{file} metadata")
    with torch.device("meta"):  # shapes only: sizes that do not match the tensors allocate nothing
        load_module(Actor(sizes), tensors, where=str(file), assign=False)
    bad = [name for name, t in tensors.items() if not bool(torch.isfinite(t).all())]
    if bad:
        mismatch(str(file), bad[0], "finite weights", "NaN or inf")
    actor = Actor(sizes)
    load_module(actor, tensors, where=str(file))
    return Policy(actor, low, high, time_step)
