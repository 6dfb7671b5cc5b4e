"""Reading files that someone else may have put there: regular files only, never blocking.

``open()`` on a FIFO blocks until a writer appears (forever, and SIGTERM does not interrupt it in
a C call), a symlink may lead out of the buffer directory, and a device or directory is not data.
Every reader of a file that a user or another process chose goes through this module:

* :func:`require_regular_file` checks with ``stat`` (which never blocks) before a library opens
  the path itself (``evaluate --model``, ``analyze BAG``);
* :func:`read_regular_bytes` opens with ``O_NONBLOCK`` (a FIFO opens at once instead of waiting
  for a writer) and optionally ``O_NOFOLLOW``, then checks the *open* descriptor with ``fstat``,
  so a file swapped for a FIFO between a check and the open is still refused;
* :func:`read_json` parses such a file's content as JSON, with one error type per caller;
* :func:`open_regular_for_update` does the same for a file kept open for writing (the buffer
  directory's lock files), and never follows a symlink.
"""

from __future__ import annotations

import errno
import json
import os
import stat
from pathlib import Path
from typing import Any

from ros_jackal_ext.errors import ConfigError, RosJackalExtError

__all__ = ["NotRegularFileError", "file_kind", "open_regular", "open_regular_for_update",
           "read_json", "read_regular_bytes", "require_regular_file"]


class NotRegularFileError(OSError):
    """The path exists but is a FIFO, socket, device, directory or (with no_follow) a symlink."""


def file_kind(mode: int) -> str:
    """A human name for the file type in ``mode`` (for 'expected a regular file, got a FIFO')."""
    kinds = ((stat.S_ISFIFO, "a FIFO"), (stat.S_ISLNK, "a symlink"), (stat.S_ISDIR, "a directory"),
             (stat.S_ISSOCK, "a socket"), (stat.S_ISCHR, "a character device"),
             (stat.S_ISBLK, "a block device"), (stat.S_ISREG, "a regular file"))
    return next((name for test, name in kinds if test(mode)), "a special file")


def require_regular_file(path: str | Path, where: str | Path | None = None, *,
                         error: type[RosJackalExtError] = ConfigError) -> Path:
    """Raise ``error`` unless ``path`` is (a symlink to) an existing regular file.

    Called before handing a user-chosen path to a library that opens it itself, so that a FIFO
    is refused instead of blocking the process.

    Raises:
        RosJackalExtError: of class ``error``; the path is missing or not a regular file.
    """
    file = Path(path)
    try:
        mode = file.stat().st_mode  # stat never opens: safe on a FIFO
    except FileNotFoundError as err:
        msg = "expected a regular file, got nothing (no such file)"
        raise error(msg, where=where or file) from err
    except OSError as err:
        msg = f"expected a readable regular file, got {err.strerror}"
        raise error(msg, where=where or file) from err
    if not stat.S_ISREG(mode):
        msg = f"expected a regular file, got {file_kind(mode)}"
        raise error(msg, where=where or file)
    return file


def open_regular(path: str | Path, *, no_follow: bool = False) -> int:
    """A read-only descriptor of a regular file; the caller closes it.

    Opened with ``O_NONBLOCK`` so that a FIFO returns at once, and checked with ``fstat`` on the
    descriptor itself (no window between a check and the open).

    Raises:
        FileNotFoundError: no such file.
        NotRegularFileError: a FIFO, device, directory, socket, or a symlink with ``no_follow``.
        OSError: other I/O errors.
    """
    return _open_checked(path, os.O_RDONLY, no_follow=no_follow)


def open_regular_for_update(path: str | Path, *, mode: int = 0o644) -> int:
    """A read-write descriptor of a regular file, created if missing; the caller closes it.

    For files a process keeps open inside a shared directory (the buffer's lock files): a
    symlink there is never followed (``O_NOFOLLOW``, also when creating), and a FIFO, device or
    directory under the name is refused without blocking.

    Raises:
        NotRegularFileError: a FIFO, device, directory, socket or symlink.
        OSError: other I/O errors (``EROFS``, ``EACCES``, ...).
    """
    return _open_checked(path, os.O_RDWR | os.O_CREAT, no_follow=True, mode=mode)


def _open_checked(path: str | Path, flags: int, *, no_follow: bool, mode: int = 0o644) -> int:
    """``os.open`` with ``O_NONBLOCK | O_CLOEXEC`` that returns only a regular file's descriptor."""
    flags |= os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0)
    if no_follow:
        flags |= os.O_NOFOLLOW
    try:
        fd = os.open(path, flags, mode)
    except OSError as err:
        if no_follow and err.errno == errno.ELOOP:  # the last component is a symlink
            msg = f"{path}: expected a regular file, got a symlink"
            raise NotRegularFileError(msg) from err
        if err.errno == errno.EISDIR:  # opening a directory for writing
            msg = f"{path}: expected a regular file, got a directory"
            raise NotRegularFileError(msg) from err
        raise
    st_mode = os.fstat(fd).st_mode
    if not stat.S_ISREG(st_mode):
        os.close(fd)
        msg = f"{path}: expected a regular file, got {file_kind(st_mode)}"
        raise NotRegularFileError(msg)
    return fd


def read_regular_bytes(path: str | Path, *, limit: int | None = None,
                       no_follow: bool = False) -> bytes:
    """The whole content of a regular file, without ever blocking on a special file.

    Args:
        path: the file.
        limit: refuse files larger than this many bytes (checked before reading).
        no_follow: refuse a symlink as the last path component (buffer-directory files).

    Raises:
        FileNotFoundError: no such file.
        NotRegularFileError: a FIFO, device, directory, socket, or a symlink with ``no_follow``.
        OSError: other I/O errors; ``EFBIG`` if the file holds more than ``limit`` bytes.
    """
    fd = open_regular(path, no_follow=no_follow)
    with os.fdopen(fd, "rb") as handle:
        size = os.fstat(fd).st_size
        if limit is not None and size > limit:
            msg = f"{path}: expected at most {limit} bytes, got {size}"
            raise OSError(errno.EFBIG, msg)
        data = handle.read() if limit is None else handle.read(limit + 1)
        if limit is not None and len(data) > limit:
            msg = f"{path}: expected at most {limit} bytes, got more (it grew while read)"
            raise OSError(errno.EFBIG, msg)
        return data


def read_json(path: str | Path, *, limit: int, no_follow: bool = False,
              error: type[RosJackalExtError] = ConfigError) -> Any:
    """The JSON value of a regular file of at most ``limit`` bytes (:func:`read_regular_bytes`).

    Raises:
        FileNotFoundError: no such file (each caller has its own answer: an error, a default).
        RosJackalExtError: ``error`` naming the file: not a regular file, too large, unreadable,
            not UTF-8 or not JSON.
    """
    try:
        return json.loads(read_regular_bytes(path, limit=limit, no_follow=no_follow
                                             ).decode("utf-8"))
    except FileNotFoundError:
        raise
    except NotRegularFileError as err:
        raise error(str(err).removeprefix(f"{path}: "), where=path) from err
    except OSError as err:
        if err.errno == errno.EFBIG and err.strerror:  # read_regular_bytes' limit
            raise error(err.strerror.removeprefix(f"{path}: "), where=path) from err
        msg = f"expected a JSON file, got {err}"
        raise error(msg, where=path) from err
    except (UnicodeDecodeError, json.JSONDecodeError) as err:
        msg = f"expected a JSON file, got {err}"
        raise error(msg, where=path) from err
