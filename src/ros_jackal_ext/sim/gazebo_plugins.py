"""Read the trajectory a DynaBARN Gazebo model plugin sets, from its ELF file alone.

DynaBARN's moving cylinders are static models whose ``<plugin filename='easylibobs_<k>.so'/>``
moves them: compiled C++ whose ``ModelPlugin::Load`` builds a
``gazebo::common::PoseAnimation(name, length, loop)``, adds keyframes with
``CreateKeyFrame(t)``, ``Translation(Vector3d(x, y, z))`` and ``Rotation(Quaternion(r, p, y))``,
and calls ``Entity::SetAnimation``. The trajectory exists only in that machine code, and a
plugin is never loaded or run here (it is foreign code): :func:`read_plugin` disassembles
``Load`` with capstone (sections and symbols through pyelftools) and follows its values.

**The pattern** (unoptimised x86-64, g++ -O0): ``Load`` is straight-line code up to
``SetAnimation``. Every literal double goes through memory: ``movsd xmm0, [rip + c]`` (or
``mov rax, [rip + c]``) from ``.rodata``, or ``pxor xmm0, xmm0`` for 0.0, then stored to a stack
slot ``[rbp - d]``; a by-value double argument is loaded back into ``xmm0`` before the call; a
``double const&`` argument is ``lea reg, [rbp - d]``. Calls go through the PLT, resolved to
their symbols through ``.rela.plt``/``.rela.dyn``. :class:`_Interpreter` tracks exactly these
moves (registers, stack slots, call results) and knows what each allowed call means; any call it
does not know, a branch before ``SetAnimation``, or an argument it cannot trace is an error
naming the file, never a guess.
"""

from __future__ import annotations

import math
import re
import struct
from collections.abc import Iterator
from dataclasses import dataclass
from io import BytesIO
from pathlib import Path
from typing import Any

from capstone import (  # type: ignore[import-untyped]
    CS_ARCH_X86,
    CS_GRP_CALL,
    CS_GRP_JUMP,
    CS_GRP_RET,
    CS_MODE_64,
    Cs,
)
from capstone.x86 import (  # type: ignore[import-untyped]
    X86_OP_IMM,
    X86_OP_MEM,
    X86_OP_REG,
    X86_REG_INVALID,
    X86_REG_RBP,
    X86_REG_RIP,
)
from elftools.common.exceptions import ELFError
from elftools.elf.elffile import ELFFile

from ros_jackal_ext.errors import WorldError
from ros_jackal_ext.files import NotRegularFileError, read_regular_bytes

__all__ = ["KeyFrame", "PoseAnimation", "read_plugin"]

MAX_PLUGIN_BYTES = 64 << 20
"""Largest plugin file read (DynaBARN's are about 180 kB)."""
_LOAD = re.compile(r"_ZN6gazebo(\d+)(\w+)")
_LOAD_TAIL = "4LoadEN5boost10shared_ptrINS_7physics5ModelEEESt10shared_ptrIN3sdf7ElementEE"
_CLASS_MEMBERS = ("C1Ev", "C2Ev", "D0Ev", "D1Ev", "D2Ev", _LOAD_TAIL)
"""What a DynaBARN plugin class defines: constructors, destructors and Load, nothing else."""
_MATH = r"_ZN8ignition4math2v\d+"
_CTOR_ANIMATION = re.compile(r"_ZN6gazebo6common13PoseAnimationC[12]ERK.*Edb")
_CREATE_KEYFRAME = "_ZN6gazebo6common13PoseAnimation14CreateKeyFrameEd"
_VECTOR3 = re.compile(_MATH + r"7Vector3IdEC[12]ERKdS\d_S\d_")
_QUATERNION = re.compile(_MATH + r"10QuaternionIdEC[12]ERKdS\d_S\d_")
_TRANSLATION = re.compile(r"_ZN6gazebo6common12PoseKeyFrame11TranslationERK.*Vector3IdEE")
_ROTATION = re.compile(r"_ZN6gazebo6common12PoseKeyFrame8RotationERK.*QuaternionIdEE")
_SET_ANIMATION = re.compile(r"_ZN6gazebo7physics6Entity12SetAnimationE.*PoseAnimation.*")
_BOOKKEEPING = re.compile(
    r"_ZN5boost10shared_ptr.*|_ZNK5boost10shared_ptr.*|_ZNSaIcE[CD][12]Ev"
    r"|_ZNSt7__cxx1112basic_stringIcSt11char_traitsIcESaIcEE[CD][12].*|_Znwm"
    r"|" + _MATH + r"(7Vector3|10Quaternion)IdED[12]Ev")
"""Calls that only manage memory (shared_ptr, strings, allocators, destructors): no values."""
_CALLER_SAVED = ("rax", "rcx", "rdx", "rsi", "rdi", "r8", "r9", "r10", "r11",
                 *(f"xmm{i}" for i in range(16)))
_SUB_REGISTERS = {f"e{r}": f"r{r}" for r in ("ax", "bx", "cx", "dx", "si", "di", "bp", "sp")}
_SUB_REGISTERS |= {f"r{i}d": f"r{i}" for i in range(8, 16)}
_OBJECT_BYTES = 48
"""Bytes of the frame a constructor may write at its ``this`` (Vector3d/Quaternion + vtable)."""


@dataclass(frozen=True)
class KeyFrame:
    """One keyframe: time (s since the animation's start) and translation (m, world frame)."""

    time: float
    x: float
    y: float
    z: float


@dataclass(frozen=True)
class PoseAnimation:
    """What ``Load`` hands to ``SetAnimation``: keyframes sorted as Gazebo inserts them."""

    length: float
    """Animation length (s): the loop period."""
    loop: bool
    keyframes: tuple[KeyFrame, ...]
    source: Path


@dataclass(frozen=True)
class _Symbol:
    """One ELF symbol: what Load's lookup and the call targets need."""

    name: str
    value: int
    size: int
    function: bool


@dataclass(frozen=True)
class _Slot:
    """The address ``rbp + offset`` of a stack slot."""

    offset: int


@dataclass(frozen=True)
class _Keyframe:
    """What ``CreateKeyFrame`` returned: a pointer to keyframe ``index``."""

    index: int


_Value = int | _Slot | _Keyframe  # an int is a 64-bit pattern (a double's bits or an integer)


def read_plugin(path: str | Path) -> PoseAnimation:
    """The animation a DynaBARN obstacle plugin (``easylibobs_<k>.so``) sets on its model.

    Raises:
        WorldError: no such file, not an x86-64 ELF shared object, truncated, or code that is
            not a ModelPlugin whose Load builds one PoseAnimation and calls SetAnimation (the
            message says what did not fit, and where).
    """
    source = Path(path)
    try:
        data = read_regular_bytes(source, limit=MAX_PLUGIN_BYTES)
    except FileNotFoundError as err:
        msg = "expected an existing Gazebo plugin file (.so), got no such file"
        raise WorldError(msg, where=source) from err
    except NotRegularFileError as err:
        raise WorldError(str(err).removeprefix(f"{source}: "), where=source) from err
    except OSError as err:
        msg = f"expected a readable Gazebo plugin file, got {err}"
        raise WorldError(msg, where=source) from err
    if data[:4] != b"\x7fELF":
        msg = f"expected an ELF shared object (a compiled Gazebo plugin), got {data[:4]!r}..."
        raise WorldError(msg, where=source)
    try:
        image = _Image(source, data)
        start, code = image.load_function()
        return _Interpreter(image, start).run(code)
    except (ELFError, struct.error, OverflowError, ValueError, IndexError, KeyError) as err:
        # a header, table or offset pyelftools cannot follow: a damaged or foreign file
        msg = f"expected a well-formed ELF file, got {type(err).__name__}: {err}"
        raise WorldError(msg, where=source) from err


class _Image:
    """The parts of one ELF file that Load's code refers to: bytes by address, call targets."""

    def __init__(self, source: Path, data: bytes) -> None:
        self.source = source
        self.data = data
        self.elf = ELFFile(BytesIO(data))
        header = self.elf.header
        if (self.elf.elfclass, self.elf.little_endian, header["e_machine"],
                header["e_type"]) != (64, True, "EM_X86_64", "ET_DYN"):
            msg = (f"expected a 64-bit little-endian x86-64 shared object, got "
                   f"{self.elf.elfclass}-bit {header['e_machine']} {header['e_type']}")
            raise self.error(msg)
        end = header["e_shoff"] + header["e_shnum"] * header["e_shentsize"]
        if end > len(data):
            msg = f"expected {end} bytes (to the section headers), got {len(data)}: truncated"
            raise self.error(msg)
        self.sections = list(self.elf.iter_sections())
        for section in self.sections:
            stop = section["sh_offset"] + section["sh_size"]
            if section["sh_type"] != "SHT_NOBITS" and stop > len(data):
                msg = (f"expected section {section.name} within the file's {len(data)} "
                       f"bytes, got it ending at {stop}: truncated")
                raise self.error(msg)
        self.symbols: dict[str, _Symbol] = {}
        for table in (".dynsym", ".symtab"):
            symbols = self.elf.get_section_by_name(table)
            if symbols is not None:
                self.symbols |= {sym.name: sym for sym in self.symbol_table(symbols) if sym.name}
        self.calls = self._plt_targets() | {
            sym.value: name for name, sym in self.symbols.items() if sym.function and sym.value}

    def error(self, message: str) -> WorldError:
        """The one error every mismatch becomes: it names the file."""
        return WorldError(message, where=self.source)

    def load_function(self) -> tuple[int, bytes]:
        """(address, code) of the plugin class's ``Load``, after checking the class's members."""
        if "RegisterPlugin" not in self.symbols:
            msg = "expected a Gazebo plugin (a RegisterPlugin symbol), got none"
            raise self.error(msg)
        classes: dict[str, set[str]] = {}
        for name in self.symbols:
            match = _LOAD.match(name)
            if match and len(match[2]) >= int(match[1]):
                cls = match[2][:int(match[1])]
                classes.setdefault(cls, set()).add(name[match.start(2) + len(cls):])
        plugins = sorted(c for c, members in classes.items() if _LOAD_TAIL in members)
        if len(plugins) != 1:
            msg = (f"expected one gazebo::<class>::Load(ModelPtr, ElementPtr) (a "
                   f"ModelPlugin), got {len(plugins)}: {plugins}")
            raise self.error(msg)
        extra = sorted(m for m in classes[plugins[0]] if m not in _CLASS_MEMBERS)
        if extra:
            msg = (f"expected gazebo::{plugins[0]} to define only constructors, destructors "
                   f"and Load (a keyframe animation), got also {extra}")
            raise self.error(msg)
        symbol = self.symbols[f"_ZN6gazebo{len(plugins[0])}{plugins[0]}{_LOAD_TAIL}"]
        return symbol.value, self.read(symbol.value, symbol.size, executable=True)

    def symbol_table(self, section: Any) -> list[_Symbol]:
        """Every Elf64_Sym of a symbol table, named through its string table.

        Unpacked here rather than through pyelftools' per-symbol parser (100 times faster).
        """
        strings = self.elf.get_section(section["sh_link"]).data()
        table = []
        for name, info, _, _, value, size in struct.iter_unpack("<IBBHQQ", section.data()):
            end = strings.find(b"\0", name)
            if name >= len(strings) or end < 0:
                msg = (f"expected symbol names inside {section.name}'s string table, got "
                       f"offset {name}")
                raise self.error(msg)
            table.append(_Symbol(strings[name:end].decode("ascii", "replace"), value, size,
                                 info & 0xF == 2))  # STT_FUNC
        return table

    def read(self, address: int, size: int, *, executable: bool = False) -> bytes:
        """``size`` bytes at a virtual address, from a read-only (or executable) section."""
        for section in self.sections:
            lo = section["sh_addr"]
            if (section["sh_type"] == "SHT_PROGBITS" and lo <= address
                    and address + size <= lo + section["sh_size"]):
                flags = section["sh_flags"]
                if bool(flags & 0x4) != executable or flags & 0x1:  # SHF_EXECINSTR, SHF_WRITE
                    break
                offset = section["sh_offset"] + address - lo
                return self.data[offset:offset + size]
        kind = "code" if executable else "read-only data"
        msg = f"expected {size} bytes of {kind} at {address:#x}, got none there"
        raise self.error(msg)

    def _plt_targets(self) -> dict[int, str]:
        """PLT stub address -> the symbol its GOT slot is relocated to."""
        slots: dict[int, str] = {}
        for section in self.sections:
            if section["sh_type"] == "SHT_RELA" and section["sh_link"]:
                table = self.elf.get_section(section["sh_link"])
                names = [s.name for s in self.symbol_table(table)]
                for offset, info, _ in struct.iter_unpack("<QQq", section.data()):
                    if 0 < info >> 32 < len(names):
                        slots[offset] = names[info >> 32]
        stubs: dict[int, str] = {}
        for section in self.sections:
            if not section.name.startswith(".plt"):
                continue
            previous = None
            for insn in _disassemble(section.data(), section["sh_addr"]):
                if insn.mnemonic == "jmp" and len(insn.operands) == 1:
                    op = insn.operands[0]
                    if op.type == X86_OP_MEM and op.mem.base == X86_REG_RIP:
                        name = slots.get(insn.address + insn.size + op.mem.disp)
                        if name:
                            stubs[insn.address] = name
                            if previous is not None and previous.mnemonic == "endbr64":
                                stubs[previous.address] = name  # .plt.sec stubs start there
                previous = insn
        return stubs


def _disassemble(code: bytes, address: int) -> Iterator[Any]:
    engine = Cs(CS_ARCH_X86, CS_MODE_64)
    engine.detail = True
    yield from engine.disasm(code, address)


def _double(bits: int) -> float:
    return float(struct.unpack("<d", struct.pack("<Q", bits & 0xFFFFFFFFFFFFFFFF))[0])


class _Interpreter:
    """Follows Load's straight-line code: registers, stack slots and the calls that matter."""

    def __init__(self, image: _Image, start: int) -> None:
        self.image = image
        self.start = start
        self.regs: dict[str, _Value] = {}
        self.slots: dict[int, _Value] = {}
        self.objects: dict[int, tuple[str, float, float, float]] = {}
        self.animation: tuple[float, bool] | None = None
        self.frames: list[dict[str, Any]] = []

    def error(self, address: int, message: str) -> WorldError:
        return self.image.error(f"Load+{address - self.start:#x}: {message}")

    def run(self, code: bytes) -> PoseAnimation:
        end = self.start
        for insn in _disassemble(code, self.start):
            end = insn.address + insn.size
            if insn.group(CS_GRP_CALL):
                if self.call(insn):
                    return self.result()
            elif insn.group(CS_GRP_JUMP) or insn.group(CS_GRP_RET):
                msg = (f"expected straight-line code up to SetAnimation, got "
                       f"{insn.mnemonic} {insn.op_str}")
                raise self.error(insn.address, msg)
            else:
                self.step(insn)
        msg = "expected a call of Entity::SetAnimation, got the end of Load's code"
        raise self.error(end, msg)

    # -- data moves ---------------------------------------------------------------------------

    def reg(self, insn: Any, op: Any) -> str:
        name = str(insn.reg_name(op.reg))
        return _SUB_REGISTERS.get(name, name)

    def slot(self, op: Any) -> int | None:
        """The rbp offset of a memory operand ``[rbp + disp]``, or None for other memory."""
        mem = op.mem
        if mem.base == X86_REG_RBP and mem.index == X86_REG_INVALID:
            return int(mem.disp)
        return None

    def constant(self, insn: Any, op: Any) -> int | None:
        """The 64-bit pattern ``[rip + disp]`` reads from .rodata, or None for other memory."""
        mem = op.mem
        if mem.base != X86_REG_RIP or mem.index != X86_REG_INVALID or op.size != 8:
            return None
        address = insn.address + insn.size + mem.disp
        return int(struct.unpack("<Q", self.image.read(address, 8))[0])

    def step(self, insn: Any) -> None:
        """One non-call instruction: track the moves of the pattern, forget whatever else."""
        ops = insn.operands
        mnemonic = insn.mnemonic
        if mnemonic in ("mov", "movsd", "movq") and len(ops) == 2:
            dst, src = ops
            value: _Value | None = None
            if src.type == X86_OP_REG:
                value = self.regs.get(self.reg(insn, src))
            elif src.type == X86_OP_IMM:
                value = int(src.imm) & 0xFFFFFFFFFFFFFFFF
            elif src.type == X86_OP_MEM:
                offset = self.slot(src)
                value = self.slots.get(offset) if offset is not None else \
                    self.constant(insn, src)
            if dst.type == X86_OP_REG:
                name = self.reg(insn, dst)
                if dst.size == 4 and isinstance(value, int):
                    value &= 0xFFFFFFFF  # a 32-bit move zero-extends
                self.set_reg(name, value if dst.size in (4, 8, 16) else None)
                return
            if dst.type == X86_OP_MEM:
                offset = self.slot(dst)
                if offset is not None:
                    self.forget_slots(offset, dst.size)
                    if value is not None and dst.size == 8:
                        self.slots[offset] = value
                return
        if mnemonic == "lea" and len(ops) == 2 and ops[0].type == X86_OP_REG:
            offset = self.slot(ops[1])
            self.set_reg(self.reg(insn, ops[0]), _Slot(offset) if offset is not None else None)
            return
        if (mnemonic in ("pxor", "xorps", "xorpd") and len(ops) == 2
                and ops[0].type == ops[1].type == X86_OP_REG and ops[0].reg == ops[1].reg):
            self.set_reg(self.reg(insn, ops[0]), 0)  # the bits of 0.0
            return
        _, written = insn.regs_access()
        for reg in written:
            name = str(insn.reg_name(reg))
            self.set_reg(_SUB_REGISTERS.get(name, name), None)
        for op in ops:
            if op.type == X86_OP_MEM and op.access & 2:  # CS_AC_WRITE
                offset = self.slot(op)
                if offset is not None:
                    self.forget_slots(offset, op.size)

    def set_reg(self, name: str, value: _Value | None) -> None:
        if value is None:
            self.regs.pop(name, None)
        else:
            self.regs[name] = value

    def forget_slots(self, offset: int, size: int) -> None:
        for key in [k for k in self.slots if offset - 7 <= k < offset + size]:
            del self.slots[key]
        for key in [k for k in self.objects if offset - _OBJECT_BYTES < k < offset + size]:
            del self.objects[key]

    # -- calls --------------------------------------------------------------------------------

    def double_at(self, address: int, reg: str) -> float:
        """The double a ``double const&`` argument register points at."""
        ref = self.regs.get(reg)
        value = self.slots.get(ref.offset) if isinstance(ref, _Slot) else None
        if not isinstance(value, int):
            msg = (f"expected {reg} to point at a stack slot holding a literal "
                   f"double, got {ref!r} -> {value!r}")
            raise self.error(address, msg)
        return _double(value)

    def double_in(self, address: int, reg: str) -> float:
        value = self.regs.get(reg)
        if not isinstance(value, int):
            msg = f"expected a literal double in {reg}, got {value!r}"
            raise self.error(address, msg)
        return _double(value)

    def object_at(self, address: int, reg: str, kind: str) -> tuple[float, float, float]:
        ref = self.regs.get(reg)
        obj = self.objects.get(ref.offset) if isinstance(ref, _Slot) else None
        if obj is None or obj[0] != kind:
            msg = (f"expected {reg} to point at a {kind} built from literals, "
                   f"got {ref!r}")
            raise self.error(address, msg)
        return obj[1], obj[2], obj[3]

    def frame(self, address: int) -> dict[str, Any]:
        ref = self.regs.get("rdi")
        if not isinstance(ref, _Keyframe):
            msg = f"expected rdi to be a keyframe from CreateKeyFrame, got {ref!r}"
            raise self.error(address, msg)
        return self.frames[ref.index]

    def call(self, insn: Any) -> bool:
        """Apply one call; True at SetAnimation (the end of what matters)."""
        ops = insn.operands
        target = int(ops[0].imm) if len(ops) == 1 and ops[0].type == X86_OP_IMM else None
        name = self.image.calls.get(target) if target is not None else None
        at = insn.address
        if name is None:
            msg = f"expected a direct call of a known symbol, got call {insn.op_str}"
            raise self.error(at, msg)
        result: _Value | None = None
        if _CTOR_ANIMATION.fullmatch(name):
            if self.animation is not None:
                msg = "expected one PoseAnimation, got a second one"
                raise self.error(at, msg)
            loop = self.regs.get("rdx")
            if not isinstance(loop, int):
                msg = f"expected a literal loop flag in edx, got {loop!r}"
                raise self.error(at, msg)
            self.animation = (self.double_in(at, "xmm0"), bool(loop & 0xFF))
        elif name == _CREATE_KEYFRAME:
            if self.animation is None:
                msg = "expected the PoseAnimation before its keyframes, got none"
                raise self.error(at, msg)
            self.frames.append({"time": self.double_in(at, "xmm0")})
            result = _Keyframe(len(self.frames) - 1)
        elif _VECTOR3.fullmatch(name) or _QUATERNION.fullmatch(name):
            this = self.regs.get("rdi")
            if not isinstance(this, _Slot):
                msg = f"expected a Vector3/Quaternion built on the stack, got {this!r}"
                raise self.error(at, msg)
            x, y, z = (self.double_at(at, r) for r in ("rsi", "rdx", "rcx"))
            self.forget_slots(this.offset, _OBJECT_BYTES)
            kind = "Vector3" if _VECTOR3.fullmatch(name) else "Quaternion"
            self.objects[this.offset] = (kind, x, y, z)
        elif _TRANSLATION.fullmatch(name) or _ROTATION.fullmatch(name):
            key = "translation" if _TRANSLATION.fullmatch(name) else "rotation"
            frame = self.frame(at)
            if key in frame:
                msg = f"expected one {key} per keyframe, got a second one"
                raise self.error(at, msg)
            kind = "Vector3" if key == "translation" else "Quaternion"
            frame[key] = self.object_at(at, "rsi", kind)
        elif _SET_ANIMATION.fullmatch(name):
            return True
        elif not _BOOKKEEPING.fullmatch(name):
            msg = (f"expected only PoseAnimation, keyframe, Vector3/Quaternion and "
                   f"memory-management calls before SetAnimation, got {name}")
            raise self.error(at, msg)
        for reg in _CALLER_SAVED:
            self.regs.pop(reg, None)
        if result is not None:
            self.regs["rax"] = result
        return False

    def result(self) -> PoseAnimation:
        if self.animation is None or not self.frames:
            msg = ("expected a PoseAnimation with keyframes before SetAnimation, got "
                   + ("no PoseAnimation" if self.animation is None else "no keyframe"))
            raise self.image.error(msg)
        length, loop = self.animation
        if not (math.isfinite(length) and length > 0.0):
            msg = f"expected an animation length > 0 s, got {length!r}"
            raise self.image.error(msg)
        frames: list[KeyFrame] = []
        for i, frame in enumerate(self.frames):
            where = f"keyframe {i} (t={frame['time']!r})"
            if "translation" not in frame or "rotation" not in frame:
                msg = (f"expected a translation and a rotation for {where}, got "
                       f"{sorted(k for k in frame if k != 'time')}")
                raise self.image.error(msg)
            if any(frame["rotation"]):
                msg = (f"expected an upright cylinder (rotation 0 0 0) for {where}, "
                       f"got {frame['rotation']}")
                raise self.image.error(msg)
            values = (frame["time"], *frame["translation"])
            if not all(math.isfinite(v) for v in values) or not 0.0 <= values[0] <= length:
                msg = (f"expected a finite time in [0, {length!r}] s and a finite "
                       f"translation for {where}, got {values}")
                raise self.image.error(msg)
            frames.append(KeyFrame(*values))
        # PoseAnimation::CreateKeyFrame inserts at std::upper_bound: sorted by time, ties in
        # the order they were created, which is what a stable sort gives.
        frames.sort(key=lambda k: k.time)
        return PoseAnimation(length, loop, tuple(frames), self.image.source)
