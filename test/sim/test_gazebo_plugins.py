"""DynaBARN's obstacle plugins read from their ELF files, never run (sim/gazebo_plugins.py).

The plugins are the shared reference copies (../shared/reference_worlds/dynabarn/plugins); the
bad inputs are those files with one thing broken, so each failure is the one its test names.
"""

from __future__ import annotations

import struct
from pathlib import Path

import pytest

from ros_jackal_ext.errors import WorldError
from ros_jackal_ext.sim.gazebo_plugins import KeyFrame, read_plugin

DYNABARN = Path(__file__).resolve().parents[3] / "shared" / "reference_worlds" / "dynabarn"
PLUGINS = DYNABARN / "plugins"
pytestmark = pytest.mark.skipif(not PLUGINS.is_dir(),
                                reason=f"no DynaBARN reference plugins at {PLUGINS}")
PLUGIN = PLUGINS / "easylibobs_148.so"


def _plugins() -> list[Path]:
    return sorted(PLUGINS.glob("easylibobs_*.so"))


def test_every_shared_plugin_is_read() -> None:
    plugins = _plugins()
    assert len(plugins) == 23
    for path in plugins:
        animation = read_plugin(path)
        assert animation.loop
        times = [k.time for k in animation.keyframes]
        assert len(times) >= 3
        assert times == sorted(times)
        assert times[0] == 0.0
        assert times[-1] == animation.length  # DynaBARN's generator ends at the length
        for k in animation.keyframes:  # inside the 20 x 20 m field, on the ground
            assert -10.0 <= k.x <= 10.0
            assert -10.0 <= k.y <= 10.0
            assert k.z == 0.0


def test_one_plugin_to_the_last_bit() -> None:
    # Its doubles as objdump -d shows them loaded from .rodata (read by hand once).
    animation = read_plugin(PLUGIN)
    assert animation.length == 33.38
    assert animation.keyframes == (KeyFrame(0.0, -1.06, -10.0, 0.0),
                                   KeyFrame(1.67, -1.0, -9.0, 0.0),
                                   KeyFrame(31.72, 0.0, 9.0, 0.0),
                                   KeyFrame(33.38, 0.06, 10.0, 0.0))
    first = read_plugin(PLUGINS / "easylibobs_0.so")
    assert (first.length, first.keyframes[1]) == (39.73, KeyFrame(6.29, 7.78, -3.78, 0.0))


def _broken(tmp_path: Path, data: bytes, name: str = "easylibobs_148.so") -> Path:
    path = tmp_path / name
    path.write_bytes(data)
    return path


def _load_code() -> tuple[int, int]:
    """(file offset, size) of Load in the plugin (its .text lies at offset == address)."""
    from elftools.elf.elffile import ELFFile

    with PLUGIN.open("rb") as handle:
        symtab = ELFFile(handle).get_section_by_name(".symtab")
        for symbol in symtab.iter_symbols():  # type: ignore[union-attr]
            if symbol.name.startswith("_ZN6gazebo7obs_1484Load"):
                return int(symbol["st_value"]), int(symbol["st_size"])
    msg = "no Load symbol"
    raise AssertionError(msg)


@pytest.mark.parametrize(("case", "expected"), [
    ("missing", "expected an existing Gazebo plugin file"),
    ("text", r"expected an ELF shared object \(a compiled Gazebo plugin\), got b'<sdf'"),
    ("empty", "expected an ELF shared object"),
    ("truncated_head", "truncated"),
    ("truncated_tail", "truncated"),
    ("aarch64", "expected a 64-bit little-endian x86-64 shared object"),
    ("no_register", r"expected a Gazebo plugin \(a RegisterPlugin symbol\)"),
    ("no_load", r"expected one gazebo::<class>::Load"),
    ("untraceable", r"Load\+0x[0-9a-f]+: expected a literal double in xmm0"),
    ("branch", r"Load\+0x[0-9a-f]+: expected straight-line code up to SetAnimation"),
])
def test_bad_plugins_are_one_error_naming_the_file(tmp_path: Path, case: str,
                                                   expected: str) -> None:
    data = bytearray(PLUGIN.read_bytes())
    start, size = _load_code()
    if case == "text":
        data = bytearray(b"<sdf version='1.6'/>\n")
    elif case == "empty":
        data = bytearray()
    elif case == "truncated_head":
        data = data[:4096]
    elif case == "truncated_tail":
        data = data[:-1000]
    elif case == "aarch64":
        data[18:20] = struct.pack("<H", 183)  # e_machine EM_AARCH64
    elif case == "no_register":
        data = bytearray(bytes(data).replace(b"RegisterPlugin\0", b"RegisterPlugiX\0"))
    elif case == "no_load":
        data = bytearray(bytes(data).replace(b"7obs_1484LoadE", b"7obs_1484LxadE"))
    elif case == "untraceable":  # CreateKeyFrame(0.0)'s pxor xmm0, xmm0 becomes a 4-byte nop
        at = bytes(data).index(b"\x66\x0f\xef\xc0", start, start + size)
        data[at:at + 4] = b"\x0f\x1f\x40\x00"
    elif case == "branch":  # the same instruction becomes jmp +2 (a branch over two nops)
        at = bytes(data).index(b"\x66\x0f\xef\xc0", start, start + size)
        data[at:at + 4] = b"\xeb\x02\x90\x90"
    path = tmp_path / "easylibobs_148.so" if case == "missing" else _broken(tmp_path, data)
    with pytest.raises(WorldError, match=expected) as err:
        read_plugin(path)
    message = str(err.value)
    assert message.startswith(f"{path}: ")
    assert "\n" not in message


def test_a_folder_or_fifo_is_refused(tmp_path: Path) -> None:
    import os

    fifo = tmp_path / "easylibobs_1.so"
    os.mkfifo(fifo)
    with pytest.raises(WorldError, match=str(fifo)):
        read_plugin(fifo)
    with pytest.raises(WorldError, match=str(tmp_path)):
        read_plugin(tmp_path)
