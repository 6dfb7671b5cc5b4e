"""atomic_write(): the only way this package writes files that another process may read.

The data goes to a temporary name in the same directory, is fsynced, then renamed over the target
(POSIX rename is atomic), and the directory is fsynced so the rename survives a crash. A reader
therefore sees either the old file, the complete new one, or nothing; a writer killed with
``kill -9`` leaves at most a ``.tmp-*`` file, which readers ignore by name.

The file gets the mode ``open()`` would give it (0666 less the umask), not mkstemp's private
0600: actors, learner and TensorBoard may run as different users of one shared buffer directory.
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import Any, BinaryIO

__all__ = [
    "FILE_MODE",
    "TMP_PREFIX",
    "atomic_write",
    "atomic_write_bytes",
    "atomic_write_text",
    "fsync_path",
    "is_temporary",
]

TMP_PREFIX = ".tmp-"

_UMASK = os.umask(0o022)
os.umask(_UMASK)  # read once at import: os.umask can only be read by setting it
FILE_MODE = 0o666 & ~_UMASK
"""Mode of every written file: what a plain ``open(path, "w")`` would create."""


def is_temporary(path: str | Path) -> bool:
    """True for the in-progress names atomic_write uses; readers must skip them."""
    return Path(path).name.startswith(TMP_PREFIX)


@contextlib.contextmanager
def atomic_write(path: str | Path, *, overwrite: bool = True) -> Iterator[BinaryIO]:
    """Open a binary temp file that replaces ``path`` atomically when the block exits cleanly.

    Args:
        path: final file name.
        overwrite: if False, refuse to replace an existing file (FileExistsError).

    Raises:
        FileExistsError: ``overwrite`` is False and ``path`` exists.
    """
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    if not overwrite and target.exists():
        msg = f"{target}: refusing to overwrite an existing file"
        raise FileExistsError(msg)
    fd, tmp_name = tempfile.mkstemp(prefix=f"{TMP_PREFIX}{target.name}.", dir=target.parent)
    tmp = Path(tmp_name)
    try:
        os.fchmod(fd, FILE_MODE)
        with os.fdopen(fd, "wb") as handle:
            yield handle
            handle.flush()
            os.fsync(handle.fileno())
        if not overwrite:
            os.link(tmp, target)  # fails if target appeared meanwhile; no silent clobber
            tmp.unlink()
        else:
            tmp.replace(target)
        fsync_path(target.parent)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            tmp.unlink()
        raise


def atomic_write_bytes(path: str | Path, data: bytes, *, overwrite: bool = True) -> None:
    """Write ``data`` to ``path`` atomically (see atomic_write)."""
    with atomic_write(path, overwrite=overwrite) as handle:
        handle.write(data)


def atomic_write_text(path: str | Path, text: str, *, overwrite: bool = True) -> None:
    """Write UTF-8 ``text`` to ``path`` atomically (see atomic_write)."""
    atomic_write_bytes(path, text.encode("utf-8"), overwrite=overwrite)


def atomic_savefig(fig: Any, path: str | Path, **savefig_kwargs: Any) -> None:
    """``fig.savefig`` through atomic_write, so a viewer never opens half a PNG.

    ``format`` defaults to the path's suffix (png without one); matplotlib is the caller's.
    """
    savefig_kwargs.setdefault("format", Path(path).suffix.lstrip(".") or "png")
    with atomic_write(path) as handle:
        fig.savefig(handle, **savefig_kwargs)


def fsync_path(path: Path) -> None:
    """Flush a file or directory entry to disk (a rename is durable once its folder is synced)."""
    fd = os.open(path, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)
