"""One owner per buffer directory, one writer per actor id: OS locks that die with their process.

Two learners on one directory each ingest, move and quarantine episodes under their own ledger
(episodes are lost, counted twice and wrongly quarantined), and two actors with one id race for
the same episode numbers. An exclusive ``flock`` on a file inside the directory stops both: the
kernel drops it when the holder's last descriptor closes, so a crash or ``kill -9`` never leaves a
stale lock, and no pid file has to be trusted.

* ``BUFFER/owner.lock``, the learner side: ``train`` takes it before it touches anything and hands
  its descriptor to the learner it starts (``learner --owner-lock-fd N``). Both then hold one open
  file description, hence one lock, which lasts until the later of the two exits: a learner still
  writing its checkpoint after its supervisor died keeps the directory. A ``learner`` started by
  hand takes the lock itself.
* ``BUFFER/actor_<K>.lock``: actor K's process, from its start.

After taking a lock the holder writes who it is into the file (JSON ``{"pid", "role"}``); that is
only for the next one's refusal message. The lock is the truth.
"""

from __future__ import annotations

import errno
import fcntl
import json
import logging
import os
import time
from pathlib import Path
from typing import Any

from ros_jackal_ext.errors import BufferError
from ros_jackal_ext.files import NotRegularFileError, open_regular, open_regular_for_update

__all__ = ["OWNER_LOCK", "BufferLock", "actor_lock_path", "adopt_owner", "owner_alive",
           "owner_lock_path", "take_actor", "take_owner"]

log = logging.getLogger(__name__)

OWNER_LOCK = "owner.lock"
TAKE_RETRY_S = 0.3
"""How long a held lock is retried before refusing: an orphaned actor probes the owner lock
(holding it shared for microseconds), and a holder writes its record just after locking."""
_NO_LOCKING = frozenset({errno.ENOLCK, errno.EOPNOTSUPP, errno.ENOSYS})
"""flock errors of a file system that cannot lock (an NFS mount without a lock manager)."""
_OWNER_REFUSAL = ("buffer directory is owned by {holder} (another train/learner is running); "
                  "stop it or choose another --buffer")


def owner_lock_path(root: str | Path) -> Path:
    """The learner side's lock file of a buffer directory."""
    return Path(root) / OWNER_LOCK


def actor_lock_path(root: str | Path, actor_id: int) -> Path:
    """Actor ``actor_id``'s lock file (beside, not inside, its folder: the learner lists that)."""
    return Path(root) / f"actor_{actor_id}.lock"


class BufferLock:
    """An exclusive lock held through an open descriptor (a context manager)."""

    def __init__(self, path: Path, fd: int):
        self.path = path
        self.fd = fd

    def release(self) -> None:
        """Close the descriptor: the lock goes with the last copy (a child may still hold one)."""
        if self.fd >= 0:
            os.close(self.fd)
            self.fd = -1

    def __enter__(self) -> BufferLock:
        return self

    def __exit__(self, *exc: object) -> None:
        self.release()


def take_owner(root: str | Path, role: str) -> BufferLock:
    """Become the one learner side of ``root`` (``role``: ``train`` or ``learner``).

    Raises:
        BufferError: another process owns the directory (the message names its pid), or the lock
            path is a symlink, FIFO or anything but a regular file.
    """
    return _take(owner_lock_path(root), {"role": role}, _OWNER_REFUSAL, where=root)


def take_actor(root: str | Path, actor_id: int) -> BufferLock:
    """Become the one process writing ``root/actor_<actor_id>/``.

    Raises:
        BufferError: another process runs this actor id (the message names its pid), or the lock
            path is not a regular file.
    """
    refusal = (f"actor {actor_id} is already running ({{holder}}); stop it or choose another "
               "--id")
    return _take(actor_lock_path(root, actor_id), {"role": "actor"}, refusal, where=root)


def adopt_owner(root: str | Path, fd: int) -> BufferLock:
    """The learner that ``train`` started: share the owner lock its supervisor took.

    The inherited descriptor must be ``root/owner.lock`` itself and hold the lock (``flock`` on
    the holding open file description succeeds at once; on any other it is refused), so a wrong
    ``--owner-lock-fd`` never makes a second owner.

    Raises:
        BufferError: ``fd`` is not that file, or does not hold its lock.
    """
    path = owner_lock_path(root)
    try:
        same = os.path.samestat(os.fstat(fd), os.lstat(path))
    except OSError:
        same = False
    if not same:
        msg = f"expected an open descriptor of {path} from train, got {fd}"
        raise BufferError(msg, where="learner", field="--owner-lock-fd")
    _lock(path, fd, _OWNER_REFUSAL, where=root)
    supervisor = _read_record(fd).get("pid")
    _write_record(path, fd, {"role": "learner", "train_pid": supervisor})
    return BufferLock(path, fd)


def owner_alive(root: str | Path) -> bool:
    """Whether a learner side holds ``root``'s owner lock.

    Probed with a shared lock that is dropped at once. "Cannot tell" (a special file there, a
    file system without locks) counts as alive: an orphaned actor exits only when it is sure.
    """
    try:
        fd = open_regular(owner_lock_path(root), no_follow=True)
    except FileNotFoundError:
        return False
    except OSError:
        return True
    try:
        fcntl.flock(fd, fcntl.LOCK_SH | fcntl.LOCK_NB)
    except OSError:  # BlockingIOError: an owner holds it
        return True
    finally:
        os.close(fd)  # releases the shared lock
    return False


def _take(path: Path, record: dict[str, Any], refusal: str, *, where: str | Path) -> BufferLock:
    """Open ``path`` as a regular file (never a symlink or FIFO), lock it, record the holder."""
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd = open_regular_for_update(path)
    except NotRegularFileError as err:
        raise BufferError(str(err).removeprefix(f"{path}: "), where=path) from err
    except PermissionError as err:  # (a full or read-only disk is the caller's storage_errors)
        msg = f"expected a lock file this user can open for writing, got {err.strerror}"
        raise BufferError(msg, where=path) from err
    try:
        _lock(path, fd, refusal, where=where)
    except BaseException:
        os.close(fd)
        raise
    _write_record(path, fd, record)
    return BufferLock(path, fd)


def _lock(path: Path, fd: int, refusal: str, *, where: str | Path) -> None:
    """``flock(LOCK_EX | LOCK_NB)``, retried for ``TAKE_RETRY_S``; a held lock is ``refusal``.

    A file system that cannot lock is only warned about: refusing would make the protocol
    unusable there, and the run is then as safe as it was without locks.
    """
    deadline = time.monotonic() + TAKE_RETRY_S
    while True:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            return
        except BlockingIOError as err:
            if time.monotonic() >= deadline:
                holder = _describe(_read_record(fd))
                raise BufferError(refusal.format(holder=holder), where=where) from err
            time.sleep(0.02)
        except OSError as err:
            if err.errno not in _NO_LOCKING:
                raise
            log.warning("%s: this file system cannot lock files (%s); make sure no other process "
                        "uses it the same way", path, err.strerror)
            return


def _write_record(path: Path, fd: int, record: dict[str, Any]) -> None:
    """Say who holds the lock. Best effort: a full disk must not stop a holder that has it."""
    data = json.dumps({"pid": os.getpid(), **record}).encode()
    try:
        os.ftruncate(fd, 0)
        os.pwrite(fd, data, 0)
    except OSError as err:
        log.warning("%s: could not record this process as its holder (%s)", path, err.strerror)


def _read_record(fd: int) -> dict[str, Any]:
    """The holder's record, or {} when it is missing or garbled (it is only a hint)."""
    try:
        record = json.loads(os.pread(fd, 4096, 0).decode("utf-8"))
    except (OSError, ValueError):
        return {}
    return record if isinstance(record, dict) else {}


def _describe(record: dict[str, Any]) -> str:
    """``learner pid 1234 of train pid 1200``, from a holder's record."""
    pid = record.get("pid")
    text = f"{record.get('role', 'a process')} pid {pid if isinstance(pid, int) else 'unknown'}"
    supervisor = record.get("train_pid")
    return f"{text} of train pid {supervisor}" if isinstance(supervisor, int) else text
