"""The shared buffer directory: the only channel between the learner and its actors.

Layout (docs/buffer_protocol.md is the full specification)::

    BUFFER/
      run.json                       learner: {"run_id", "created"}; written before config.yaml
      config.yaml                    learner: the full run config (RunConfig as YAML)
      policy/actor_<v:08d>.safetensors   learner: actor weights, version v (a few kept)
      policy/latest.json             learner: {"version": v, "file": "actor_<v:08d>.safetensors"}
      ledger.json                    learner: {"<actor id>": highest sequence number consumed}
      stop.json                      learner: present once the run is finished; actors exit
      actor_<K>/episode_<s:08d>.safetensors   actor K: complete episodes (episode_file.py)
      actor_<K>/state.json           actor K: {"next_seq": s}
      actor_<K>/ingested/            learner: episodes consumed but not yet in a checkpoint
      quarantine/<name> + <name>.reason.json  learner: rejected files and why
      owner.lock, actor_<K>.lock     the learner side / actor K, while it runs (training/locks.py)

Every file is written with ros_jackal_ext.atomic (temp name, fsync, rename), so a reader sees a
complete file or none, and ``.tmp-*`` leftovers of a killed writer are ignored by name. Nothing is
ever unpickled: weights and episodes are safetensors, everything else JSON or YAML (safe_load).
"""

from __future__ import annotations

import contextlib
import errno
import io
import json
import logging
import os
import re
import stat
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TypeVar

import safetensors.torch
import torch
import yaml
from safetensors.torch import load as load_safetensors  # bytes -> tensors, never unpickles

from ros_jackal_ext.atomic import atomic_write_bytes, atomic_write_text, is_temporary
from ros_jackal_ext.errors import BufferError
from ros_jackal_ext.files import NotRegularFileError, file_kind, read_json, read_regular_bytes
from ros_jackal_ext.training.episode_file import safetensors_header

__all__ = ["PUBLISHED_ACTOR_FORMAT", "BufferDir", "PublishedActor", "retry_when_disk_full",
           "storage_error", "storage_errors"]

log = logging.getLogger(__name__)

PUBLISHED_ACTOR_FORMAT = "ros_jackal_ext.policy"
PUBLISHED_ACTOR_VERSION = 1
# used with fullmatch only: "$" would accept a name that ends in a newline
_EPISODE_RE = re.compile(r"episode_(\d{8,})\.safetensors")
_ACTOR_RE = re.compile(r"actor_(\d+)")
_POLICY_RE = re.compile(r"actor_(\d+)\.safetensors")
JSON_LIMIT = 1 << 20
"""The learner's and actors' JSON files are tiny; a bigger one is not theirs (never read whole)."""
POLICY_LIMIT = 256 << 20
"""Largest weights file an actor reads (the thesis actor is a few MB)."""


@dataclass(frozen=True)
class PublishedActor:
    """Actor weights as shipped to the actors."""

    version: int
    tensors: dict[str, torch.Tensor]
    meta: dict[str, Any]
    """JSON metadata: exploration_noise, network sizes, anything the learner adds."""


def _read_json(path: Path) -> Any:
    """Parse a small JSON file of the protocol; never follows a symlink or opens a FIFO.

    Raises:
        FileNotFoundError: no such file.
        BufferError: the path is not a regular file, or its content is not JSON.
    """
    return read_json(path, limit=JSON_LIMIT, no_follow=True, error=BufferError)


def _read_json_or(path: Path, default: Any, what: str) -> Any:
    """``_read_json``, or ``default`` with a warning for a corrupt file (recovered from disk)."""
    try:
        return _read_json(path)
    except FileNotFoundError:
        return default
    except BufferError as err:
        log.warning("%s; %s", err, what)
        return default


_FULL = frozenset({errno.ENOSPC, errno.EDQUOT})
DISK_RETRY_S = 5.0
"""Seconds between an actor's tries to write on a full disk."""
T = TypeVar("T")


def storage_error(err: OSError, where: str | Path) -> BufferError | None:
    """The one-line error for a full or read-only file system (None for any other OSError).

    Writes are atomic, so what was written before survives, and ``--resume`` continues exactly.
    """
    if err.errno in _FULL:
        msg = (f"expected free space to write, got {os.strerror(err.errno)}; free space on that "
               "file system, then continue with --resume (nothing written so far is lost)")
        return BufferError(msg, where=where)
    if err.errno == errno.EROFS:
        msg = ("expected a writable file system, got a read-only one; remount it read-write or "
               "choose another directory, then continue with --resume")
        return BufferError(msg, where=where)
    return None


@contextlib.contextmanager
def storage_errors(where: str | Path) -> Iterator[None]:
    """Turn a full or read-only file system inside the block into its one-line BufferError."""
    try:
        yield
    except OSError as err:
        error = storage_error(err, err.filename or where)
        if error is None:
            raise
        raise error from err


def retry_when_disk_full(action: Callable[[], T], where: str | Path, timeout_s: float,
                         should_stop: Callable[[], bool] = lambda: False,
                         retry_s: float = DISK_RETRY_S) -> T:
    """Run ``action``; while it fails with a full disk, warn and retry every ``retry_s``.

    An actor's episode is worth waiting for: someone may free space. After ``timeout_s`` (or
    when told to stop) the full disk becomes :func:`storage_error`'s one-line error; a read-only
    file system is that error at once. Other errors pass through unchanged.

    Raises:
        BufferError: the disk stayed full for ``timeout_s``, or the file system is read-only.
    """
    deadline = time.monotonic() + timeout_s
    while True:
        try:
            return action()
        except OSError as err:
            error = storage_error(err, where)
            if error is None:
                raise
            left = deadline - time.monotonic()
            if err.errno not in _FULL or left <= 0 or should_stop():
                raise error from err
            log.warning("%s: disk full (%s); retrying every %g s for %.0f s more", where,
                        os.strerror(err.errno), retry_s, left)
            end = time.monotonic() + min(retry_s, left)
            while time.monotonic() < end and not should_stop():
                time.sleep(min(0.1, retry_s))


def is_real_dir(path: Path) -> bool:
    """True for a directory that is not a symlink (lstat): only those are listed or written."""
    try:
        return stat.S_ISDIR(os.lstat(path).st_mode)
    except FileNotFoundError:
        return False


def is_regular(path: Path) -> bool:
    """True for a regular file that is not a symlink (lstat, never opens it)."""
    try:
        return stat.S_ISREG(os.lstat(path).st_mode)
    except FileNotFoundError:
        return False


def kind_of(path: Path) -> str:
    """'a FIFO', 'a symlink', ... of ``path`` itself (lstat), for quarantine reasons."""
    return file_kind(os.lstat(path).st_mode)


def _write_json(path: Path, value: Any) -> None:
    atomic_write_text(path, json.dumps(value, indent=1, sort_keys=True) + "\n")


class BufferDir:
    """Paths and file operations of one buffer directory (both the learner's and actors' side)."""

    def __init__(self, root: str | Path):
        self.root = Path(root)
        self.config_path = self.root / "config.yaml"
        self.run_path = self.root / "run.json"
        self.policy_dir = self.root / "policy"
        self.ledger_path = self.root / "ledger.json"
        self.stop_path = self.root / "stop.json"
        self.quarantine_dir = self.root / "quarantine"
        self._warned: set[str] = set()

    def actor_dir(self, actor_id: int) -> Path:
        """The folder actor ``actor_id`` writes its episodes to."""
        return self.root / f"actor_{actor_id}"

    def episode_path(self, actor_id: int, seq: int) -> Path:
        """The final name of episode ``seq`` of actor ``actor_id``."""
        return self.actor_dir(actor_id) / f"episode_{seq:08d}.safetensors"

    # ----------------------------------------------------------------- run and config
    def write_run(self, config: dict[str, Any], run_id: str) -> None:
        """Publish the run id and the run config (run.json first: a reader of config has both)."""
        self.root.mkdir(parents=True, exist_ok=True)
        _write_json(self.run_path, {"run_id": run_id, "created": time.time()})
        atomic_write_text(self.config_path, yaml.safe_dump(config, sort_keys=False))

    def read_run(self) -> tuple[dict[str, Any], str] | None:
        """(config mapping, run id) once the learner has published them, else None."""
        if not self.config_path.is_file():
            return None
        try:
            run_id = _read_json(self.run_path)["run_id"]
            text = read_regular_bytes(self.config_path, limit=JSON_LIMIT, no_follow=True)
            config = yaml.safe_load(text.decode("utf-8"))
        except (BufferError, OSError, ValueError, KeyError, TypeError, yaml.YAMLError) as err:
            msg = f"expected a readable run.json and config.yaml, got {err}"
            raise BufferError(msg, where=self.root) from err
        return config, str(run_id)

    def run_id(self) -> str | None:
        """The run id in run.json, or None before a learner has published one.

        Raises:
            BufferError: run.json exists but is not a regular JSON file with a ``run_id``.
        """
        if not os.path.lexists(self.run_path):
            return None
        try:
            data = _read_json(self.run_path)
            return str(data["run_id"])
        except FileNotFoundError:
            return None
        except (KeyError, TypeError) as err:
            msg = f"expected {{'run_id': str}}, got {err!r}"
            raise BufferError(msg, where=self.run_path, field="run_id") from err

    def request_stop(self, reason: str, policy_version: int | None = None) -> None:
        """Tell every actor that the run is over (they exit at their next episode start).

        ``policy_version`` is the last version this run published: a stop.json is in force only
        while no newer weights exist, so a ``--resume`` to more steps (which publishes a newer
        version first) is never stopped by the previous finish's stop.json.
        """
        _write_json(self.stop_path, {"reason": reason, "time": time.time(),
                                     "policy_version": policy_version})

    def clear_stop(self) -> None:
        """Withdraw stop.json (a resumed run with a larger max_steps)."""
        self.stop_path.unlink(missing_ok=True)

    def stop_requested(self) -> bool:
        """True while a stop.json is in force (see :meth:`request_stop`).

        A stale one (older than the latest weights) or a corrupt one is ignored with a warning:
        an actor that exits on it would leave a resumed learner waiting forever.
        """
        try:
            data = _read_json(self.stop_path)
        except FileNotFoundError:
            return False
        except BufferError as err:
            self._warn_once(f"{err}; ignoring it")
            return False
        stopped_at = data.get("policy_version") if isinstance(data, dict) else None
        if stopped_at is None:  # an older learner: no generation, always in force
            return True
        if type(stopped_at) is not int:
            self._warn_once(f"{self.stop_path}: policy_version: expected an integer, got "
                            f"{stopped_at!r}; ignoring it")
            return False
        latest = self.latest_policy_version()
        return latest is None or stopped_at >= latest

    def _warn_once(self, message: str) -> None:
        """Log a warning the first time only (polling loops would repeat it every 0.1 s)."""
        if message not in self._warned:
            self._warned.add(message)
            log.warning("%s", message)

    # ----------------------------------------------------------------- policy
    def publish_policy(self, policy: PublishedActor, *, keep: int = 3) -> None:
        """Write weights version ``policy.version``, point latest.json at it, prune old ones."""
        name = f"actor_{policy.version:08d}.safetensors"
        _require_real_dir(self.policy_dir)
        meta = {"format": PUBLISHED_ACTOR_FORMAT, "version": str(PUBLISHED_ACTOR_VERSION),
                "policy": json.dumps({**policy.meta, "version": policy.version})}
        tensors = {k: v.detach().to("cpu").contiguous() for k, v in policy.tensors.items()}
        atomic_write_bytes(self.policy_dir / name, safetensors.torch.save(tensors, metadata=meta))
        _write_json(self.policy_dir / "latest.json", {"version": policy.version, "file": name})
        versions = sorted(self._policy_files())
        for _, path in versions[:-keep]:
            path.unlink(missing_ok=True)

    def latest_policy_version(self) -> int | None:
        """The version latest.json names, or None before the first publication.

        A corrupt latest.json is reported and recovered from what is on disk: the newest
        complete weights file in ``policy/`` (the learner rewrites the pointer at its next
        publication).
        """
        pointer = self.policy_dir / "latest.json"
        try:
            return int(_read_json(pointer)["version"])
        except FileNotFoundError:
            return None
        except (BufferError, ValueError, KeyError, TypeError) as err:
            files = sorted(self._policy_files())
            log.warning("%s: expected {'version': int}, got %s; using the newest weights on "
                        "disk (%s)", pointer, err, files[-1][1].name if files else "none")
            return files[-1][0] if files else None

    def load_policy(self, retries: int = 5) -> PublishedActor | None:
        """The newest published weights, or None before the first publication.

        A version may be pruned between reading latest.json and opening it; then the pointer is
        read again (it already names a newer file).
        """
        for _ in range(retries):
            version = self.latest_policy_version()
            if version is None:
                return None
            path = self.policy_dir / f"actor_{version:08d}.safetensors"
            try:
                return _read_policy(path)
            except FileNotFoundError:
                time.sleep(0.05)
        msg = "expected the file named by latest.json to exist"
        raise BufferError(msg, where=self.policy_dir)

    def _policy_files(self) -> list[tuple[int, Path]]:
        if not is_real_dir(self.policy_dir):
            return []
        found = []
        for path in self.policy_dir.iterdir():
            match = _POLICY_RE.fullmatch(path.name)
            if match and is_regular(path):
                found.append((int(match.group(1)), path))
        return found

    # ----------------------------------------------------------------- episodes (learner side)
    def actor_ids(self) -> list[int]:
        """Ids of every ``actor_<K>`` folder, sorted."""
        ids = []
        for path in self.root.glob("actor_*"):
            match = _ACTOR_RE.fullmatch(path.name)
            if match and is_real_dir(path):  # a symlinked folder could lead out of the buffer
                ids.append(int(match.group(1)))
            elif match and path.name not in self._warned:
                self._warned.add(path.name)
                log.warning("%s: expected an actor folder, got %s; ignoring it", path,
                            kind_of(path))
        return sorted(ids)

    def pending(self, actor_id: int) -> list[tuple[int, Path]]:
        """(seq, path) of the complete episode files waiting in an actor's folder, oldest first."""
        return self._episodes_in(self.actor_dir(actor_id))

    def ingested(self, actor_id: int) -> list[tuple[int, Path]]:
        """(seq, path) of consumed episodes that no checkpoint holds yet, oldest first."""
        return self._episodes_in(self.actor_dir(actor_id) / "ingested")

    @staticmethod
    def _episodes_in(folder: Path) -> list[tuple[int, Path]]:
        """Every entry named like an episode, whatever its type (the reader checks the type)."""
        if not is_real_dir(folder):
            return []
        found = []
        for path in folder.iterdir():
            match = _EPISODE_RE.fullmatch(path.name)
            if match:
                found.append((int(match.group(1)), path))
        return sorted(found)

    def mark_ingested(self, path: Path) -> None:
        """Move a consumed episode aside until a checkpoint holds it (rename: atomic, no copy)."""
        folder = path.parent / "ingested"
        if os.path.lexists(folder) and not is_real_dir(folder):  # never move through a link
            self.quarantine(folder, f"expected a directory, got {kind_of(folder)}")
        folder.mkdir(exist_ok=True)
        path.replace(folder / path.name)

    def quarantine(self, path: Path, reason: str) -> Path:
        """Move a rejected entry to quarantine/ with a ``.reason.json`` beside it.

        A rename never opens the entry: a FIFO or a symlink moves as itself (a symlink's target
        stays where it is). An earlier entry of the same name is kept (the new one gets a
        ``.<n>`` suffix). A reason that cannot be written (disk full) is only logged.
        """
        _require_real_dir(self.quarantine_dir)
        self.quarantine_dir.mkdir(parents=True, exist_ok=True)
        target = self.quarantine_dir / f"{path.parent.name}__{path.name}"
        count = 0
        while os.path.lexists(target) or os.path.lexists(f"{target}.reason.json"):
            count += 1
            target = self.quarantine_dir / f"{path.parent.name}__{path.name}.{count}"
        path.replace(target)
        try:
            _write_json(target.with_name(target.name + ".reason.json"),
                        {"source": str(path), "reason": reason, "time": time.time()})
        except OSError as err:
            log.warning("%s: could not write its reason (%s)", target, err.strerror)
        log.warning("quarantined %s: %s", path, reason)
        return target

    def write_ledger(self, ledger: dict[int, int]) -> None:
        """Publish the highest consumed seq per actor (restarting actors continue past it)."""
        _write_json(self.ledger_path, {str(k): v for k, v in sorted(ledger.items())})

    def read_ledger(self) -> dict[int, int]:
        """What :meth:`write_ledger` last published (empty before that, or if it is corrupt).

        Only actors read it (to continue past it); the learner's ledger lives in its checkpoint.
        """
        data = _read_json_or(self.ledger_path, {}, "continuing from the episodes on disk")
        try:
            return {int(k): int(v) for k, v in data.items()}
        except (AttributeError, TypeError, ValueError) as err:
            log.warning("%s: expected {actor: seq}, got %s; continuing from the episodes on disk",
                        self.ledger_path, err)
            return {}

    # ----------------------------------------------------------------- actor side
    def next_seq(self, actor_id: int) -> int:
        """The sequence number an (re)starting actor continues from.

        The largest of: the actor's own state file, one past any episode still on disk (pending,
        ingested or quarantined), and one past the learner's ledger; so a restart never reuses a
        number even if the state file lags the last episode written before a crash.
        """
        folder = self.actor_dir(actor_id)
        candidates = [0, self.read_ledger().get(actor_id, -1) + 1]
        state = self._actor_state(actor_id)
        try:
            candidates.append(int(state.get("next_seq", 0)))
        except (TypeError, ValueError):
            log.warning("%s: expected an integer next_seq, got %r; continuing from the episodes "
                        "on disk", folder / "state.json", state.get("next_seq"))
        on_disk = self.pending(actor_id) + self.ingested(actor_id)
        candidates.extend(seq + 1 for seq, _ in on_disk)
        prefix = f"{folder.name}__episode_"
        if is_real_dir(self.quarantine_dir):
            for path in self.quarantine_dir.glob(prefix + "*.safetensors"):
                match = _EPISODE_RE.fullmatch(path.name[len(folder.name) + 2:])
                if match:
                    candidates.append(int(match.group(1)) + 1)
        return max(candidates)

    def _actor_state(self, actor_id: int) -> dict[str, Any]:
        """The actor's state.json, or {} (with a warning naming it) if missing or corrupt."""
        path = self.actor_dir(actor_id) / "state.json"
        data = _read_json_or(path, {}, "continuing from the episodes on disk")
        if not isinstance(data, dict):
            log.warning("%s: expected a JSON object, got %s; continuing from the episodes on "
                        "disk", path, type(data).__name__)
            return {}
        return data

    def save_actor_state(self, actor_id: int, next_seq: int, policy_version: int = -1,
                         round_steps: int = 0) -> None:
        """Record the actor's next episode number and its lockstep share so far.

        Written after each episode; ``round_steps`` counts the env steps collected with weights
        ``policy_version``.
        """
        _write_json(self.actor_dir(actor_id) / "state.json",
                    {"next_seq": next_seq, "policy_version": policy_version,
                     "round_steps": round_steps})

    def actor_round(self, actor_id: int) -> tuple[int, int]:
        """(policy_version, round_steps) from the actor's state file; (-1, 0) without one."""
        data = self._actor_state(actor_id)
        try:
            return int(data.get("policy_version", -1)), int(data.get("round_steps", 0))
        except (TypeError, ValueError):
            log.warning("%s: expected integer policy_version and round_steps, got %r; starting "
                        "the round afresh", self.actor_dir(actor_id) / "state.json", data)
            return -1, 0

    def prepare_actor_dir(self, actor_id: int) -> Path:
        """Create the actor's folder; refuse one that is a symlink or not a directory.

        Raises:
            BufferError: ``actor_<K>`` exists and is not a real directory (writing through a
                symlink would put files outside the buffer directory).
        """
        folder = self.actor_dir(actor_id)
        _require_real_dir(folder)
        folder.mkdir(parents=True, exist_ok=True)
        return folder

    def clean_temporaries(self, actor_id: int) -> None:
        """Remove the ``.tmp-*`` leftovers of a killed previous incarnation of this actor."""
        folder = self.actor_dir(actor_id)
        if is_real_dir(folder):
            for path in folder.iterdir():
                if is_temporary(path) and not is_real_dir(path):
                    path.unlink(missing_ok=True)  # unlink removes a link, never its target


def _require_real_dir(path: Path) -> None:
    if os.path.lexists(path) and not is_real_dir(path):
        msg = f"expected a directory (not a symlink), got {kind_of(path)}"
        raise BufferError(msg, where=path)


def _read_policy(path: Path) -> PublishedActor:
    try:
        data = read_regular_bytes(path, limit=POLICY_LIMIT, no_follow=True)
    except NotRegularFileError as err:
        raise BufferError(str(err).removeprefix(f"{path}: "), where=path) from err
    header = safetensors_header(io.BytesIO(data), len(data), path)[0].get("__metadata__") or {}
    try:
        tensors = load_safetensors(data)
    except Exception as err:  # safetensors' own error type for a bad header or size
        msg = f"expected a complete safetensors file, got {err}"
        raise BufferError(msg, where=path) from err
    expected = (PUBLISHED_ACTOR_FORMAT, str(PUBLISHED_ACTOR_VERSION))
    if (header.get("format"), header.get("version")) != expected:
        msg = f"expected {PUBLISHED_ACTOR_FORMAT} v{PUBLISHED_ACTOR_VERSION}, got {header!r}"
        raise BufferError(msg, where=path, field="format")
    try:
        meta = json.loads(header["policy"])
    except (KeyError, TypeError, json.JSONDecodeError) as err:
        msg = f"expected JSON metadata under 'policy', got {err}"
        raise BufferError(msg, where=path, field="policy") from err
    return PublishedActor(version=int(meta.pop("version")), tensors=tensors, meta=meta)
