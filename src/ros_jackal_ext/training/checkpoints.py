"""Learner checkpoints: everything a resumed run needs, tensors in safetensors, the rest JSON.

One checkpoint is a directory ``LOGDIR/checkpoints/ckpt_<env steps:010d>/`` holding

* ``model.safetensors``: actor, critics, both targets, both Adam states, TD3's noise generator
  (``TD3.state_tensors``) and the torch global RNG state;
* ``replay.safetensors``: the replay buffer's arrays (``ReplayBuffer.state``);
* ``state.json``: TD3's metadata, the learner's counters (env steps, episodes, iterations, policy
  version), the ingest ledger, the rolling episode statistics and the numpy RNG state.

The directory is filled under a ``.tmp-`` name, every file fsynced, and renamed into place, so a
checkpoint either exists complete or not at all; the newest complete one wins on ``--resume``.
(The replay arrays reach gigabytes, so they are streamed to disk with ``save_file`` inside the
temporary directory rather than built in memory for ``atomic_write``.)
"""

from __future__ import annotations

import json
import logging
import os
import re
import shutil
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import safetensors
import safetensors.numpy
import safetensors.torch
import torch

from ros_jackal_ext.atomic import TMP_PREFIX, fsync_path, is_temporary
from ros_jackal_ext.errors import BufferError, ConfigError
from ros_jackal_ext.files import read_regular_bytes
from ros_jackal_ext.rl_algos import serialize
from ros_jackal_ext.rl_algos.precision import Precision
from ros_jackal_ext.rl_algos.replay import ReplayBuffer
from ros_jackal_ext.rl_algos.td3 import TD3

__all__ = [
    "CHECKPOINT_VERSION",
    "Checkpoint",
    "clean_temporaries",
    "latest_checkpoint",
    "load_checkpoint",
    "load_init_weights",
    "numpy_rng_state",
    "restore_numpy_rng",
    "run_id_for_resume",
    "save_checkpoint",
    "saved_precision",
]

log = logging.getLogger(__name__)

CHECKPOINT_VERSION = 1
_NETWORKS = ("actor", "critic", "actor_target", "critic_target")
_BIT_GENERATORS = {"PCG64": np.random.PCG64, "PCG64DXSM": np.random.PCG64DXSM,
                   "Philox": np.random.Philox, "SFC64": np.random.SFC64}


@dataclass
class Checkpoint:
    """What :func:`load_checkpoint` hands back: the restored buffer and the learner's state."""

    path: Path
    replay: ReplayBuffer
    state: dict[str, Any]
    """Learner counters, ledger, statistics and RNG state, exactly as the learner saved them."""


def checkpoints_dir(logdir: str | Path) -> Path:
    return Path(logdir) / "checkpoints"


def save_checkpoint(logdir: str | Path, td3: TD3, replay: ReplayBuffer, state: dict[str, Any],
                    *, keep: int) -> Path:
    """Write a complete checkpoint named after ``state["env_steps"]``; keep the newest ``keep``.

    Args:
        logdir: the run's log directory.
        td3: networks and optimisers to save.
        replay: the replay buffer to save.
        state: JSON-able learner state; must hold ``env_steps``.
        keep: number of checkpoints left on disk afterwards.

    Returns:
        The checkpoint directory.
    """
    root = checkpoints_dir(logdir)
    root.mkdir(parents=True, exist_ok=True)
    final = root / f"ckpt_{int(state['env_steps']):010d}"
    tmp = root / f"{TMP_PREFIX}{final.name}"
    shutil.rmtree(tmp, ignore_errors=True)
    tmp.mkdir()
    try:
        tensors, td3_meta = td3.state_tensors()
        tensors["torch_rng"] = torch.get_rng_state()
        safetensors.torch.save_file(tensors, str(tmp / "model.safetensors"))
        safetensors.numpy.save_file(replay.state(), str(tmp / "replay.safetensors"))
        meta = {"checkpoint_version": CHECKPOINT_VERSION, "td3": td3_meta, "learner": state}
        (tmp / "state.json").write_text(json.dumps(meta, indent=1) + "\n", encoding="utf-8")
        for path in tmp.iterdir():
            fsync_path(path)
    except BaseException as err:  # disk full, a signal: free the space, keep the last checkpoint
        shutil.rmtree(tmp, ignore_errors=True)
        code = re.search(r"\(os error (\d+)\)", str(err))
        if isinstance(err, safetensors.SafetensorError) and code:  # Rust's io::Error as text
            raise OSError(int(code.group(1)), os.strerror(int(code.group(1))), str(tmp)) from err
        raise
    if final.exists():  # same step saved twice (a stop right after a periodic save)
        shutil.rmtree(final)
    tmp.rename(final)
    fsync_path(root)
    for old in _complete(root)[:-keep]:
        shutil.rmtree(old, ignore_errors=True)
    log.info("checkpoint %s", final)
    return final


def latest_checkpoint(logdir: str | Path) -> Path | None:
    """The newest complete checkpoint under ``logdir`` whose state.json reads, or None.

    A checkpoint with a corrupt state.json is reported and skipped (the one before it is
    complete: they are written under a temporary name and renamed).
    """
    for path in reversed(_complete(checkpoints_dir(logdir))):
        try:
            _read_meta(path)
        except ConfigError as err:
            log.warning("skipping checkpoint %s: %s", path, err)
            continue
        return path
    return None


def clean_temporaries(logdir: str | Path) -> list[Path]:
    """Delete ``.tmp-ckpt_*`` folders a killed learner left behind (they may hold gigabytes).

    Only the learner of this logdir writes them, so at its start every one is stale. Returns
    what was removed.
    """
    root = checkpoints_dir(logdir)
    if not root.is_dir() or root.is_symlink():
        return []
    stale = [p for p in root.iterdir() if p.name.startswith(f"{TMP_PREFIX}ckpt_")
             and p.is_dir() and not p.is_symlink()]
    for path in stale:
        log.warning("removing %s: an unfinished checkpoint of an earlier learner", path)
        shutil.rmtree(path, ignore_errors=True)
    return stale


def run_id_for_resume(buffer: Any, logdir: str | Path) -> str | None:
    """The run id to resume: run.json's, or the latest checkpoint's if run.json is corrupt.

    Also removes stale temporary checkpoints (``--resume`` is the learner's start).

    Raises:
        BufferError: run.json is corrupt and no readable checkpoint says which run this was.
    """
    clean_temporaries(logdir)
    try:
        run_id: str | None = buffer.run_id()
    except BufferError as err:
        path = latest_checkpoint(logdir)
        if path is None:
            raise
        run_id = str(_read_meta(path)["learner"]["run_id"])
        log.warning("%s; resuming run %s from %s (run.json is rewritten)", err, run_id, path)
    return run_id


def load_checkpoint(path: str | Path, td3: TD3) -> Checkpoint:
    """Restore ``td3`` in place from a checkpoint directory and return the buffer and state.

    Raises:
        ConfigError: the directory is not a checkpoint of this version or its sizes differ.
    """
    folder = Path(path)
    meta = _read_meta(folder)
    try:
        tensors = safetensors.torch.load_file(str(folder / "model.safetensors"))
        arrays = safetensors.numpy.load_file(str(folder / "replay.safetensors"))
    except (OSError, safetensors.SafetensorError) as err:
        msg = (f"expected complete model.safetensors and replay.safetensors, got {err}; move "
               "this checkpoint aside to resume from the one before it")
        raise ConfigError(msg, where=folder) from err
    torch.set_rng_state(tensors.pop("torch_rng"))
    td3.load_state_tensors(tensors, meta["td3"])
    replay = ReplayBuffer.from_state(arrays)
    expected = (td3.config.buffer_size, (td3.config.stack_frame, td3.config.obs_dim))
    if (replay.capacity, replay.obs_shape) != expected:
        serialize.mismatch(str(folder), "replay", f"capacity and obs shape {expected}",
                           (replay.capacity, replay.obs_shape))
    return Checkpoint(path=folder, replay=replay, state=meta["learner"])


def saved_precision(logdir: str | Path) -> Precision | None:
    """The learner precision of the run's latest checkpoint, or None without one.

    A resumed ``td3.bf16: auto`` run keeps it rather than measuring again (which could pick the
    other precision on a loaded machine, halfway through a run). Checkpoints from before the
    choice was recorded give their config's fixed ``bf16``.

    Raises:
        ConfigError: the record is malformed (naming state.json and the field).
    """
    path = latest_checkpoint(logdir)
    if path is None:
        return None
    td3_meta = _read_meta(path).get("td3", {})
    try:
        if "precision" in td3_meta:
            return Precision.from_dict(td3_meta["precision"])
        bf16 = td3_meta["config"]["bf16"]
    except (KeyError, TypeError, ValueError) as err:
        msg = f"expected a precision record (bf16, setting, reason, device, rates), got {err!r}"
        raise ConfigError(msg, where=path / "state.json", field="td3.precision") from err
    if not isinstance(bf16, bool):
        msg = f"expected true or false, got {bf16!r}"
        raise ConfigError(msg, where=path / "state.json", field="td3.config.bf16")
    return Precision(bf16=bf16, setting=str(bf16).lower(), reason="an earlier checkpoint's",
                     device="unknown", native_bf16=False)


def load_init_weights(path: str | Path, td3: TD3) -> str:
    """Load pre-trained weights for fine-tuning (``--init-from``); counters stay fresh.

    ``path`` is a checkpoint directory (actor, critics and targets are loaded; the optimisers
    start fresh) or a deployable actor file from ``rl_algos.save_policy`` (actor and its target
    only; the critics start fresh). Returns a one-line description of what was loaded.
    """
    source = Path(path)
    if source.is_dir():
        _read_meta(source)
        tensors = safetensors.torch.load_file(str(source / "model.safetensors"))
        for name in _NETWORKS:
            serialize.load_module(getattr(td3, name), serialize.strip_prefix(tensors, name),
                                  where=f"{source}: {name}")
        return f"actor, critics and targets from checkpoint {source}"
    if not source.is_file():
        msg = "expected a checkpoint directory or an actor file, got nothing"
        raise ConfigError(msg, where=source, field="--init-from")
    policy = serialize.load_policy(source)
    if policy.sizes != td3.config.sizes:
        serialize.mismatch(str(source), "sizes", td3.config.sizes, policy.sizes)
    weights = {k: v.detach().clone() for k, v in policy.actor.state_dict().items()}
    td3.load_actor_tensors(weights)
    serialize.load_module(td3.actor_target, weights, where=f"{source}: actor_target")
    return f"actor (and its target) from actor file {source}; critics fresh"


def _read_meta(folder: Path) -> dict[str, Any]:
    state = folder / "state.json"
    try:
        meta: dict[str, Any] = json.loads(read_regular_bytes(state).decode("utf-8"))
    except FileNotFoundError as err:
        msg = "expected a checkpoint directory with state.json"
        raise ConfigError(msg, where=folder) from err
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as err:
        msg = f"expected JSON, got {err}"
        raise ConfigError(msg, where=state) from err
    if not isinstance(meta, dict) or not isinstance(meta.get("learner"), dict):
        msg = f"expected a JSON object with 'learner', got {type(meta).__name__}"
        raise ConfigError(msg, where=state)
    if meta.get("checkpoint_version") != CHECKPOINT_VERSION:
        msg = f"expected {CHECKPOINT_VERSION}, got {meta.get('checkpoint_version')!r}"
        raise ConfigError(msg, where=state, field="checkpoint_version")
    return meta


def _complete(root: Path) -> list[Path]:
    if not root.is_dir():
        return []
    return sorted(p for p in root.glob("ckpt_*")
                  if not is_temporary(p) and (p / "state.json").is_file())


def numpy_rng_state(rng: np.random.Generator) -> dict[str, Any]:
    """The generator's state as JSON (PCG64's state is two big integers)."""
    # numpy's stub types the getter as a Mapping; at run time it is a fresh dict
    state: dict[str, Any] = rng.bit_generator.state  # type: ignore[assignment]
    return state


def restore_numpy_rng(state: dict[str, Any]) -> np.random.Generator:
    """A generator continuing exactly where :func:`numpy_rng_state` left off."""
    name = state.get("bit_generator")
    if name not in _BIT_GENERATORS:
        msg = f"expected one of {sorted(_BIT_GENERATORS)}, got {name!r}"
        raise ConfigError(msg, where="checkpoint state.json", field="rng.bit_generator")
    bit_generator = _BIT_GENERATORS[name]()
    bit_generator.state = state
    return np.random.Generator(bit_generator)
