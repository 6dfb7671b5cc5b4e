"""One episode as one safetensors file: the unit actors hand to the learner.

Tensors (little-endian, C order; T = number of steps):

=============  =========  =====================  =========================================
name           dtype      shape                  meaning
=============  =========  =====================  =========================================
observations   float32    [T + 1, stack, obs]    stacked observations s_0 .. s_T
actions        float32    [T, action]            normalised actions in [-1, 1]
rewards        float32    [T]                    r_1 .. r_T
=============  =========  =====================  =========================================

The safetensors metadata holds ``format`` (``ros_jackal_ext.episode``), ``version`` and ``episode``,
a JSON object with the actor id, sequence number, run id, world, policy version, reset seed, the
``terminated``/``truncated`` flags of the last step and an info summary. Reading never executes code
(safetensors parses a JSON header and copies raw bytes), and :func:`read_episode` checks every
field so that a bad file becomes a :class:`BufferError` naming the file, never a crash.
"""

from __future__ import annotations

import itertools
import json
import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import safetensors.numpy

from ros_jackal_ext.atomic import atomic_write_bytes
from ros_jackal_ext.errors import BufferError
from ros_jackal_ext.files import NotRegularFileError, open_regular

__all__ = ["EPISODE_FORMAT", "EPISODE_VERSION", "INFO_KEYS", "CollectedEpisode", "EpisodeSpec",
           "read_episode", "safetensors_header", "write_episode"]

EPISODE_FORMAT = "ros_jackal_ext.episode"
EPISODE_VERSION = 1
INFO_KEYS: tuple[str, ...] = ("success", "collision", "time", "length", "return", "distance")
"""The info summary every episode carries (ros_jackal's epinfo plus the travelled distance)."""


@dataclass(frozen=True)
class EpisodeSpec:
    """What the learner expects of every episode file of one run."""

    run_id: str
    stack: int
    obs_dim: int
    action_dim: int = 2
    max_steps: int | None = None
    """Longest episode accepted (the learner passes its replay capacity less one); a file that
    declares more is quarantined before its data is read."""


@dataclass(frozen=True)
class CollectedEpisode:
    """A complete episode, as an actor collected it."""

    observations: np.ndarray  # float32 [T + 1, stack, obs]
    actions: np.ndarray  # float32 [T, action], in [-1, 1]
    rewards: np.ndarray  # float32 [T]
    terminated: bool
    truncated: bool
    actor_id: int
    seq: int
    run_id: str
    world: str
    policy_version: int
    seed: int
    info: dict[str, float] = field(default_factory=dict)
    """success, collision (0/1), time (sim s), length (steps), return, distance (m)."""

    @property
    def length(self) -> int:
        """Number of transitions T."""
        return int(self.actions.shape[0])


def write_episode(path: str | Path, episode: CollectedEpisode) -> None:
    """Serialise ``episode`` to ``path`` atomically; refuses to overwrite an existing file."""
    meta = {
        "actor_id": episode.actor_id, "seq": episode.seq, "run_id": episode.run_id,
        "world": episode.world, "policy_version": episode.policy_version, "seed": episode.seed,
        "terminated": episode.terminated, "truncated": episode.truncated,
        "info": {k: float(episode.info[k]) for k in INFO_KEYS},
    }
    tensors = {
        "observations": np.ascontiguousarray(episode.observations, dtype=np.float32),
        "actions": np.ascontiguousarray(episode.actions, dtype=np.float32),
        "rewards": np.ascontiguousarray(episode.rewards, dtype=np.float32),
    }
    data = safetensors.numpy.save(tensors, metadata={
        "format": EPISODE_FORMAT, "version": str(EPISODE_VERSION), "episode": json.dumps(meta)})
    atomic_write_bytes(path, data, overwrite=False)


def read_episode(path: str | Path, spec: EpisodeSpec) -> CollectedEpisode:
    """Load and validate one episode file.

    The file is opened without following a symlink and without blocking (a FIFO is refused, not
    waited on), and the sizes its header declares are checked against ``spec`` and against the
    file's real size *before* any tensor data is read: a sparse file that declares a huge
    episode costs a few hundred bytes of reading, not gigabytes of memory.

    Raises:
        BufferError: the file is not a regular file, is truncated, corrupt, of a foreign
            format/version/run, declares more steps than ``spec.max_steps``, or has a tensor of
            the wrong name, dtype or shape, or non-finite or out-of-range values.
    """
    file = Path(path)
    try:
        fd = open_regular(file, no_follow=True)
    except NotRegularFileError as err:
        raise BufferError(str(err).removeprefix(f"{file}: "), where=file) from err
    except OSError as err:
        msg = f"expected a readable file, got {err.strerror or err}"
        raise BufferError(msg, where=file) from err
    with os.fdopen(fd, "rb") as handle:
        size = os.fstat(fd).st_size
        header, data_start = safetensors_header(handle, size, file)
        metadata = header.pop("__metadata__", None)
        if not isinstance(metadata, dict) or not all(
                isinstance(v, str) for v in metadata.values()):
            _fail(file, "__metadata__", "a mapping of strings", repr(metadata)[:80])
        _check_header(metadata, file)
        if set(header) != {"observations", "actions", "rewards"}:
            _fail(file, "tensors", "observations, actions, rewards", sorted(header))
        layout = _check_layout(header, spec, size - data_start, file)
        data = handle.read(size - data_start)  # bounded: the layout matched the file's size
    if len(data) != size - data_start:
        _fail(file, "data", f"{size - data_start} bytes", f"{len(data)} (the file shrank)")
    arrays = {name: np.frombuffer(data, dtype="<f4", count=int(np.prod(shape)), offset=begin)
              .reshape(shape).copy() for name, (shape, begin) in layout.items()}
    meta = _parse_meta(metadata["episode"], file)
    _check_arrays(arrays, spec, file)
    if meta["run_id"] != spec.run_id:
        _fail(file, "run_id", repr(spec.run_id), repr(meta["run_id"]))
    return CollectedEpisode(observations=arrays["observations"], actions=arrays["actions"],
                   rewards=arrays["rewards"], terminated=meta["terminated"],
                   truncated=meta["truncated"], actor_id=meta["actor_id"], seq=meta["seq"],
                   run_id=meta["run_id"], world=meta["world"],
                   policy_version=meta["policy_version"], seed=meta["seed"], info=meta["info"])


MAX_HEADER_BYTES = 1 << 20
"""An episode's JSON header is a few hundred bytes; refuse to read more than 1 MiB of it."""


def safetensors_header(handle: Any, size: int, file: Path) -> tuple[dict[str, Any], int]:
    """The safetensors JSON header (checked to fit in the file) and where the data starts.

    The one reader of the format's header for the buffer directory's files (episodes and the
    published actor): ``handle`` is at the file's start, ``size`` its length in bytes.

    Raises:
        BufferError: a file too short for its header, or a header that is not a JSON object.
    """
    prefix = handle.read(8)
    if len(prefix) < 8:
        msg = f"expected a complete safetensors file, got {size} bytes"
        raise BufferError(msg, where=file)
    length = int.from_bytes(prefix, "little")
    if length > min(MAX_HEADER_BYTES, size - 8):
        msg = (f"expected a complete safetensors file, got a header of {length} bytes in a file "
               f"of {size}")
        raise BufferError(msg, where=file)
    try:
        header = json.loads(handle.read(length))
    except (UnicodeDecodeError, json.JSONDecodeError) as err:
        msg = f"expected a complete safetensors file, got a header that is not JSON ({err})"
        raise BufferError(msg, where=file) from err
    if not isinstance(header, dict):
        msg = f"expected a complete safetensors file, got a {type(header).__name__} header"
        raise BufferError(msg, where=file)
    return header, 8 + length


def _check_layout(header: dict[str, Any], spec: EpisodeSpec, data_size: int, file: Path
                  ) -> dict[str, tuple[tuple[int, ...], int]]:
    """Check dtypes, shapes and offsets as declared, before any data is read.

    Returns name -> (shape, byte offset in the data section).
    """
    layout: dict[str, tuple[tuple[int, ...], int]] = {}
    for name, entry in header.items():
        if not isinstance(entry, dict):
            _fail(file, name, "a tensor entry", repr(entry)[:80])
        if entry.get("dtype") != "F32":
            _fail(file, name, "dtype float32", repr(entry.get("dtype")))
        shape, offsets = entry.get("shape"), entry.get("data_offsets")
        if not (isinstance(shape, list) and all(type(d) is int and d >= 0 for d in shape)):
            _fail(file, name, "a shape of non-negative integers", repr(shape)[:80])
        if not (isinstance(offsets, list) and len(offsets) == 2
                and all(type(o) is int for o in offsets)
                and 0 <= offsets[0] <= offsets[1] <= data_size):
            msg = f"expected a complete safetensors file, got {name} at {offsets!r}"
            raise BufferError(msg, where=file)
        if offsets[1] - offsets[0] != 4 * math.prod(shape):
            msg = (f"expected a complete safetensors file, got {offsets[1] - offsets[0]} bytes "
                   f"for {name} of shape {shape}")
            raise BufferError(msg, where=file)
        layout[name] = (tuple(shape), offsets[0])
    actions = layout["actions"][0]
    steps = actions[0] if len(actions) == 2 else -1
    if spec.max_steps is not None and steps > spec.max_steps:
        _fail(file, "actions", f"at most {spec.max_steps} steps (the replay buffer's capacity "
              "less one)", f"{steps} declared")
    shapes = {"observations": (steps + 1, spec.stack, spec.obs_dim),
              "actions": (steps, spec.action_dim), "rewards": (steps,)}
    if steps < 1:
        _fail(file, "actions", f"shape [T >= 1, {spec.action_dim}]", list(actions))
    for name, expected in shapes.items():
        if layout[name][0] != expected:
            _fail(file, name, f"shape {list(expected)}", list(layout[name][0]))
    spans = sorted((begin, begin + 4 * math.prod(shape)) for shape, begin in layout.values())
    if spans[0][0] != 0 or spans[-1][1] != data_size or any(
            a[1] != b[0] for a, b in itertools.pairwise(spans)):
        msg = f"expected a complete safetensors file, got tensors at {spans} in {data_size} bytes"
        raise BufferError(msg, where=file)
    return layout


def _fail(file: Path, name: str, expected: str, got: Any) -> None:
    msg = f"expected {expected}, got {got}"
    raise BufferError(msg, where=file, field=name)


def _check_header(header: dict[str, str], file: Path) -> None:
    if header.get("format") != EPISODE_FORMAT:
        _fail(file, "format", EPISODE_FORMAT, repr(header.get("format")))
    if header.get("version") != str(EPISODE_VERSION):
        _fail(file, "version", str(EPISODE_VERSION), repr(header.get("version")))
    if "episode" not in header:
        _fail(file, "episode", "episode metadata", "nothing")


_META_TYPES: dict[str, type | tuple[type, ...]] = {
    "actor_id": int, "seq": int, "run_id": str, "world": str, "policy_version": int, "seed": int,
    "terminated": bool, "truncated": bool, "info": dict,
}


def _parse_meta(text: str, file: Path) -> dict[str, Any]:
    try:
        meta: Any = json.loads(text)
    except json.JSONDecodeError as err:
        msg = f"expected JSON metadata, got {err}"
        raise BufferError(msg, where=file, field="episode") from err
    if not isinstance(meta, dict):
        _fail(file, "episode", "a JSON object", type(meta).__name__)
    for key, kind in _META_TYPES.items():
        value = meta.get(key)
        wrong_bool = kind is int and isinstance(value, bool)
        if not isinstance(value, kind) or wrong_bool:
            _fail(file, f"episode.{key}", getattr(kind, "__name__", str(kind)), repr(value))
    info = meta["info"]
    for key in INFO_KEYS:
        value = info.get(key)
        is_number = isinstance(value, int | float) and not isinstance(value, bool)
        if not is_number or not math.isfinite(value):
            _fail(file, f"episode.info.{key}", "a finite number", repr(value))
    meta["info"] = {k: float(info[k]) for k in INFO_KEYS}
    checked: dict[str, Any] = meta
    return checked


def _check_arrays(arrays: dict[str, np.ndarray], spec: EpisodeSpec, file: Path) -> None:
    for name, array in arrays.items():
        if array.dtype != np.float32:
            _fail(file, name, "dtype float32", array.dtype)
        if not np.all(np.isfinite(array)):
            _fail(file, name, "finite values", "NaN or inf")
    steps = arrays["actions"].shape[0] if arrays["actions"].ndim == 2 else -1
    shapes = {"observations": (steps + 1, spec.stack, spec.obs_dim),
              "actions": (steps, spec.action_dim), "rewards": (steps,)}
    if steps < 1:
        _fail(file, "actions", f"shape [T >= 1, {spec.action_dim}]", list(arrays["actions"].shape))
    for name, shape in shapes.items():
        if arrays[name].shape != shape:
            _fail(file, name, f"shape {list(shape)}", list(arrays[name].shape))
    if np.abs(arrays["actions"]).max() > 1.0:
        _fail(file, "actions", "values in [-1, 1]", float(np.abs(arrays["actions"]).max()))
