"""Golden results of the thesis-config TD3 update, recorded before the update was optimised.

``python test/rl_algos/td3_golden.py`` rewrites ``test/data/td3_update_golden.safetensors``. Run it
only when the update's maths changes on purpose: the golden file is what proves that speed-ups
(batched critics, cached casts, compiled kernels) compute the same update. The fixed batch, the
seed and the number of updates live here so the test and the recorder cannot drift apart.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import safetensors.torch
import torch

from ros_jackal_ext.rl_algos import TD3, Batch, TD3Config

GOLDEN = Path(__file__).resolve().parents[1] / "data" / "td3_update_golden.safetensors"
UPDATES = 4
"""Two critic-only and two critic + actor + target updates (policy_freq 2)."""
SAMPLES = 2048
"""Entries of each parameter's change kept in the file (a seeded subset keeps it small)."""
INFO_KEYS = ("Critic_loss", "Q1_mean", "Q2_mean", "Target_Q_mean", "Actor_loss")


def fixed_batch(seed: int = 7) -> Batch:
    """A batch-128 mini-batch of thesis-shaped observations (scan in [0, 5] m, goal, action)."""
    rng = np.random.default_rng(seed)
    n, obs_dim = 128, 724

    def obs() -> torch.Tensor:
        x = rng.uniform(0.0, 5.0, (n, 1, obs_dim)).astype(np.float32)
        x[:, :, 720:] = rng.uniform(-1.0, 1.0, (n, 1, 4))
        return torch.from_numpy(x)

    return Batch(observations=obs(),
                 actions=torch.from_numpy(rng.uniform(-1, 1, (n, 2)).astype(np.float32)),
                 rewards=torch.from_numpy(rng.normal(0.5, 1.0, n).astype(np.float32)),
                 next_observations=obs(),
                 not_dones=torch.from_numpy((rng.random(n) > 0.1).astype(np.float32)),
                 discounts=torch.full((n,), 0.99**4))


def parameters(td3: TD3) -> dict[str, torch.Tensor]:
    """Every learnable tensor of the four networks, flattened, by a stable name."""
    out = {}
    for name in ("actor", "critic", "actor_target", "critic_target"):
        for key, value in getattr(td3, name).state_dict().items():
            out[f"{name}.{key}"] = value.detach().flatten().clone()
    return out


def run_updates(bf16: bool) -> tuple[dict[str, torch.Tensor], dict[str, torch.Tensor]]:
    """(parameter changes after UPDATES updates, per-update info scalars) for one precision."""
    torch.set_num_threads(1)
    td3 = TD3(TD3Config(bf16=bf16, seed=14, device="cpu"))
    before = parameters(td3)
    batch = fixed_batch()
    infos = {key: [] for key in INFO_KEYS}
    for _ in range(UPDATES):
        info = td3.update(batch, log=True)
        for key in INFO_KEYS:
            infos[key].append(info.get(key, float("nan")))
    after = parameters(td3)
    deltas = {k: after[k] - before[k] for k in before}
    return deltas, {k: torch.tensor(v, dtype=torch.float64) for k, v in infos.items()}


def subset(name: str, size: int) -> torch.Tensor:
    """The seeded entries of a parameter kept in the golden file."""
    rng = np.random.default_rng([ord(c) for c in name])
    return torch.from_numpy(np.sort(rng.choice(size, min(size, SAMPLES), replace=False)))


def record() -> None:
    tensors = {}
    for bf16 in (False, True):
        tag = "bf16" if bf16 else "fp32"
        deltas, infos = run_updates(bf16)
        for name, delta in deltas.items():
            tensors[f"{tag}/delta/{name}"] = delta[subset(name, delta.numel())].contiguous()
            tensors[f"{tag}/norm/{name}"] = delta.double().norm().reshape(1)
        for key, values in infos.items():
            tensors[f"{tag}/info/{key}"] = values
    GOLDEN.parent.mkdir(parents=True, exist_ok=True)
    safetensors.torch.save_file(tensors, str(GOLDEN))
    print(f"wrote {GOLDEN} ({GOLDEN.stat().st_size} bytes, {len(tensors)} tensors)")


if __name__ == "__main__":
    record()
