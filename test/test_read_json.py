"""files.read_json: the one JSON reader for files someone else may have put there."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from ros_jackal_ext.errors import BufferError, ConfigError
from ros_jackal_ext.files import read_json


def test_a_regular_file_reads_and_a_missing_one_is_file_not_found(tmp_path: Path) -> None:
    (tmp_path / "a.json").write_text('{"k": [1, 2]}')
    assert read_json(tmp_path / "a.json", limit=100) == {"k": [1, 2]}
    with pytest.raises(FileNotFoundError):
        read_json(tmp_path / "none.json", limit=100)


@pytest.mark.parametrize(("make", "message"), [
    (lambda p: os.mkfifo(p), "expected a regular file, got a FIFO"),  # never blocks
    (lambda p: p.mkdir(), "expected a regular file, got a directory"),
    (lambda p: p.write_text("{not json"), "expected a JSON file, got"),
    (lambda p: p.write_bytes(b'"\xff"'), "expected a JSON file, got"),
    (lambda p: p.write_text("[" + "0," * 100 + "0]"), "expected at most 100 bytes"),
])
@pytest.mark.parametrize("error", [ConfigError, BufferError])
def test_anything_else_is_the_callers_error_naming_the_file(tmp_path: Path, make, message,
                                                             error) -> None:
    path = tmp_path / "x.json"
    make(path)
    with pytest.raises(error, match=f"^{path}: {message}"):
        read_json(path, limit=100, error=error)


def test_no_follow_refuses_a_symlink(tmp_path: Path) -> None:
    (tmp_path / "real.json").write_text("{}")
    (tmp_path / "link.json").symlink_to(tmp_path / "real.json")
    assert read_json(tmp_path / "link.json", limit=10) == {}
    with pytest.raises(BufferError, match="expected a regular file, got a symlink"):
        read_json(tmp_path / "link.json", limit=10, no_follow=True, error=BufferError)
