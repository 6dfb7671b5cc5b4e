"""YAML aliases are refused before they expand (issue 26: a 2.8 KB alias bomb hung the reader)."""

from __future__ import annotations

from pathlib import Path

import pytest

from ros_jackal_ext.config import load_yaml
from ros_jackal_ext.errors import ConfigError

BOMB = "a: &a [" + ",".join(['"lol"'] * 9) + "]\n" + "".join(
    f"{b}: &{b} [{','.join([f'*{a}'] * 9)}]\n" for a, b in zip("abcdefgh", "bcdefghi", strict=True))


@pytest.mark.timeout(20)
def test_an_alias_bomb_is_one_line_naming_the_file_and_line(tmp_path: Path) -> None:
    path = tmp_path / "card.yaml"
    path.write_text(BOMB)
    assert len(BOMB) < 3000  # 9**9 strings once expanded
    with pytest.raises(ConfigError) as err:
        load_yaml(path)
    text = str(err.value)
    assert "\n" not in text
    assert text.startswith(f"{path}: invalid YAML at line 2, column 8: found alias *a")


def test_anchors_without_aliases_and_plain_files_still_load(tmp_path: Path) -> None:
    path = tmp_path / "ok.yaml"
    path.write_text("a: &x 1\nb: [2, 3]\n")
    assert load_yaml(path) == {"a": 1, "b": [2, 3]}


def test_a_syntax_error_is_one_line_with_its_position(tmp_path: Path) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text("a: [1, 2\n")
    with pytest.raises(ConfigError, match=r"invalid YAML at line 2, column 1: expected ','") as err:
        load_yaml(path)
    assert "\n" not in str(err.value)
