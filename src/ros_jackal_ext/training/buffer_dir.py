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

Every file is written with ros_jackal_ext.atomic (temp name, fsync, rename), so a reader sees a
complete file or none, and ``.tmp-*`` leftovers of a killed writer are ignored by name. Nothing is
ever unpickled: weights and episodes are safetensors, everything else JSON or YAML (safe_load).
"""

from __future__ import annotations

import json
import logging
import re
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import safetensors.torch
import torch
import yaml
from safetensors import safe_open

from ros_jackal_ext.atomic import atomic_write_bytes, atomic_write_text, is_temporary
from ros_jackal_ext.errors import BufferError

__all__ = ["POLICY_FORMAT", "BufferDir", "Policy"]

log = logging.getLogger(__name__)

POLICY_FORMAT = "ros_jackal_ext.policy"
POLICY_VERSION = 1
_EPISODE_RE = re.compile(r"^episode_(\d{8,})\.safetensors$")
_ACTOR_RE = re.compile(r"^actor_(\d+)$")


@dataclass(frozen=True)
class Policy:
    """Actor weights as shipped to the actors."""

    version: int
    tensors: dict[str, torch.Tensor]
    meta: dict[str, Any]
    """JSON metadata: exploration_noise, network sizes, anything the learner adds."""


def _read_json(path: Path) -> Any:
    return json.loads(path.read_text(encoding="utf-8"))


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
            config = yaml.safe_load(self.config_path.read_text(encoding="utf-8"))
        except (OSError, ValueError, KeyError, yaml.YAMLError) as err:
            msg = f"expected a readable run.json and config.yaml, got {err}"
            raise BufferError(msg, where=self.root) from err
        return config, str(run_id)

    def run_id(self) -> str | None:
        """The run id in run.json, or None before a learner has published one."""
        return str(_read_json(self.run_path)["run_id"]) if self.run_path.is_file() else None

    def request_stop(self, reason: str) -> None:
        """Tell every actor that the run is over (they exit at their next episode start)."""
        _write_json(self.stop_path, {"reason": reason, "time": time.time()})

    def clear_stop(self) -> None:
        """Withdraw stop.json (a resumed run with a larger max_steps)."""
        self.stop_path.unlink(missing_ok=True)

    def stop_requested(self) -> bool:
        """True once the learner has written stop.json."""
        return self.stop_path.is_file()

    # ----------------------------------------------------------------- policy
    def publish_policy(self, policy: Policy, *, keep: int = 3) -> None:
        """Write weights version ``policy.version``, point latest.json at it, prune old ones."""
        name = f"actor_{policy.version:08d}.safetensors"
        meta = {"format": POLICY_FORMAT, "version": str(POLICY_VERSION),
                "policy": json.dumps({**policy.meta, "version": policy.version})}
        tensors = {k: v.detach().to("cpu").contiguous() for k, v in policy.tensors.items()}
        atomic_write_bytes(self.policy_dir / name, safetensors.torch.save(tensors, metadata=meta))
        _write_json(self.policy_dir / "latest.json", {"version": policy.version, "file": name})
        versions = sorted(self._policy_files())
        for _, path in versions[:-keep]:
            path.unlink(missing_ok=True)

    def latest_policy_version(self) -> int | None:
        """The version latest.json names, or None before the first publication."""
        pointer = self.policy_dir / "latest.json"
        try:
            return int(_read_json(pointer)["version"])
        except FileNotFoundError:
            return None
        except (ValueError, KeyError, TypeError) as err:
            msg = f"expected {{'version': int}}, got {err}"
            raise BufferError(msg, where=pointer) from err

    def load_policy(self, retries: int = 5) -> Policy | None:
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
        found = []
        for path in self.policy_dir.glob("actor_*.safetensors"):
            if not is_temporary(path) and path.stem[6:].isdigit():
                found.append((int(path.stem[6:]), path))
        return found

    # ----------------------------------------------------------------- episodes (learner side)
    def actor_ids(self) -> list[int]:
        """Ids of every ``actor_<K>`` folder, sorted."""
        ids = []
        for path in self.root.glob("actor_*"):
            match = _ACTOR_RE.match(path.name)
            if match and path.is_dir():
                ids.append(int(match.group(1)))
        return sorted(ids)

    def pending(self, actor_id: int) -> list[tuple[int, Path]]:
        """(seq, path) of the complete episode files waiting in an actor's folder, oldest first."""
        return self._episodes_in(self.actor_dir(actor_id))

    def ingested(self, actor_id: int) -> list[tuple[int, Path]]:
        """(seq, path) of consumed episodes that no checkpoint holds yet, oldest first."""
        return self._episodes_in(self.actor_dir(actor_id) / "ingested")

    @staticmethod
    def _episodes_in(folder: Path) -> list[tuple[int, Path]]:
        if not folder.is_dir():
            return []
        found = []
        for path in folder.iterdir():
            match = _EPISODE_RE.match(path.name)
            if match:
                found.append((int(match.group(1)), path))
        return sorted(found)

    def mark_ingested(self, path: Path) -> None:
        """Move a consumed episode aside until a checkpoint holds it (rename: atomic, no copy)."""
        target = path.parent / "ingested" / path.name
        target.parent.mkdir(exist_ok=True)
        path.replace(target)

    def quarantine(self, path: Path, reason: str) -> Path:
        """Move a rejected file to quarantine/ with a ``.reason.json`` beside it."""
        self.quarantine_dir.mkdir(parents=True, exist_ok=True)
        target = self.quarantine_dir / f"{path.parent.name}__{path.name}"
        path.replace(target)
        _write_json(target.with_name(target.name + ".reason.json"),
                    {"source": str(path), "reason": reason, "time": time.time()})
        log.warning("quarantined %s: %s", path, reason)
        return target

    def write_ledger(self, ledger: dict[int, int]) -> None:
        """Publish the highest consumed seq per actor (restarting actors continue past it)."""
        _write_json(self.ledger_path, {str(k): v for k, v in sorted(ledger.items())})

    def read_ledger(self) -> dict[int, int]:
        """What :meth:`write_ledger` last published (empty before that)."""
        if not self.ledger_path.is_file():
            return {}
        return {int(k): int(v) for k, v in _read_json(self.ledger_path).items()}

    # ----------------------------------------------------------------- actor side
    def next_seq(self, actor_id: int) -> int:
        """The sequence number an (re)starting actor continues from.

        The largest of: the actor's own state file, one past any episode still on disk (pending,
        ingested or quarantined), and one past the learner's ledger; so a restart never reuses a
        number even if the state file lags the last episode written before a crash.
        """
        folder = self.actor_dir(actor_id)
        candidates = [0, self.read_ledger().get(actor_id, -1) + 1]
        state = folder / "state.json"
        if state.is_file():
            candidates.append(int(_read_json(state)["next_seq"]))
        on_disk = self.pending(actor_id) + self.ingested(actor_id)
        candidates.extend(seq + 1 for seq, _ in on_disk)
        prefix = f"{folder.name}__episode_"
        if self.quarantine_dir.is_dir():
            for path in self.quarantine_dir.glob(prefix + "*.safetensors"):
                match = _EPISODE_RE.match(path.name[len(folder.name) + 2:])
                if match:
                    candidates.append(int(match.group(1)) + 1)
        return max(candidates)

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
        state = self.actor_dir(actor_id) / "state.json"
        if not state.is_file():
            return -1, 0
        data = _read_json(state)
        return int(data.get("policy_version", -1)), int(data.get("round_steps", 0))

    def clean_temporaries(self, actor_id: int) -> None:
        """Remove the ``.tmp-*`` leftovers of a killed previous incarnation of this actor."""
        folder = self.actor_dir(actor_id)
        if folder.is_dir():
            for path in folder.iterdir():
                if is_temporary(path):
                    path.unlink(missing_ok=True)


def _read_policy(path: Path) -> Policy:
    try:
        with safe_open(str(path), framework="pt") as handle:
            header = handle.metadata() or {}
            tensors = {name: handle.get_tensor(name) for name in handle.keys()}  # noqa: SIM118
    except FileNotFoundError:
        raise
    except Exception as err:  # safetensors' own error type for a bad header or size
        msg = f"expected a complete safetensors file, got {err}"
        raise BufferError(msg, where=path) from err
    if header.get("format") != POLICY_FORMAT or header.get("version") != str(POLICY_VERSION):
        msg = f"expected {POLICY_FORMAT} v{POLICY_VERSION}, got {header!r}"
        raise BufferError(msg, where=path, field="format")
    meta = json.loads(header["policy"])
    return Policy(version=int(meta.pop("version")), tensors=tensors, meta=meta)
