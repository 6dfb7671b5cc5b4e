"""YAML -> frozen dataclasses, with errors that name the file and the key.

A config class is a frozen dataclass. Each field may carry validation metadata built by
:func:`spec`: a closed/open numeric range or a set of choices. :func:`from_dict` converts a plain
mapping (from YAML or keyword arguments) into the dataclass, recursing into nested dataclasses, and
rejects unknown keys with the nearest valid name (difflib), wrong types and out-of-range values::

    configs/td3.yaml: td3.gamma: expected a float in (0, 1], got 'high'
"""

from __future__ import annotations

import dataclasses
import difflib
import math
import types
import typing
from collections.abc import Mapping
from pathlib import Path
from typing import Any, TypeVar

import yaml

from ros_jackal_ext.errors import ConfigError
from ros_jackal_ext.files import NotRegularFileError, read_regular_bytes

__all__ = ["from_dict", "load_yaml", "parse_yaml", "spec", "to_dict", "yaml_error_text"]

T = TypeVar("T")


def spec(
    default: Any = dataclasses.MISSING,
    *,
    doc: str = "",
    low: float | None = None,
    high: float | None = None,
    low_open: bool = False,
    high_open: bool = False,
    choices: tuple[Any, ...] | None = None,
    default_factory: Any = dataclasses.MISSING,
) -> Any:
    """A dataclass field with a docstring and validation bounds (used by from_dict)."""
    meta = {"doc": doc, "low": low, "high": high, "low_open": low_open, "high_open": high_open,
            "choices": choices}
    if default_factory is not dataclasses.MISSING:
        return dataclasses.field(default_factory=default_factory, metadata=meta)
    return dataclasses.field(default=default, metadata=meta)


MAX_YAML_BYTES = 16 << 20
"""Configs, task and path files are kilobytes; a bigger file is not one of them."""


class _NoAliasLoader(yaml.SafeLoader):  # type: ignore[misc]  # PyYAML ships no types
    """safe_load's loader without aliases.

    A 2.8 KB file of nested ``*a`` references expands to billions of nodes (the "billion
    laughs"), hanging the reader or exhausting memory. No config, card or path file of the
    project needs an alias, so one is an error at its first use.
    """

    def compose_node(self, parent: Any, index: Any) -> Any:
        if self.check_event(yaml.AliasEvent):
            event = self.peek_event()
            raise yaml.composer.ComposerError(
                None, None, f"found alias *{event.anchor}: YAML aliases are not accepted "
                "(write the value out)", event.start_mark)
        return super().compose_node(parent, index)


def yaml_error_text(err: yaml.YAMLError) -> str:
    """One line for a YAML error: what went wrong and where (PyYAML's own text spans lines)."""
    mark = getattr(err, "problem_mark", None)
    problem = getattr(err, "problem", None) or str(err).splitlines()[0]
    where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark is not None else ""
    return f"invalid YAML{where}: {problem}"


def parse_yaml(text: str) -> Any:
    """``yaml.safe_load`` without aliases (see :class:`_NoAliasLoader`); raises yaml.YAMLError."""
    return yaml.load(text, Loader=_NoAliasLoader)


def load_yaml(path: str | Path) -> dict[str, Any]:
    """Read a YAML mapping; errors name the file.

    Only a regular file is read (a directory or FIFO is an error, never a hang), as UTF-8.
    """
    file = Path(path)
    try:
        data = parse_yaml(read_regular_bytes(file, limit=MAX_YAML_BYTES).decode("utf-8"))
    except FileNotFoundError as err:
        msg = "file not found"
        raise ConfigError(msg, where=file) from err
    except NotRegularFileError as err:
        raise ConfigError(str(err).removeprefix(f"{file}: "), where=file) from err
    except UnicodeDecodeError as err:
        msg = f"expected UTF-8 text, got byte {err.object[err.start]:#04x} at offset {err.start}"
        raise ConfigError(msg, where=file) from err
    except OSError as err:
        msg = f"expected a readable YAML file, got {err.strerror or err}"
        raise ConfigError(msg, where=file) from err
    except yaml.YAMLError as err:
        raise ConfigError(yaml_error_text(err), where=file) from err
    if data is None:
        return {}
    if not isinstance(data, dict):
        msg = f"expected a mapping at the top level, got {type(data).__name__}"
        raise ConfigError(msg, where=file)
    return data


def from_dict(cls: type[T], data: Mapping[str, Any], *, where: str | Path | None = None,
              prefix: str = "") -> T:
    """Build dataclass ``cls`` from ``data``, validating every key.

    Args:
        cls: a dataclass type.
        data: mapping of field names to values (nested mappings for nested dataclasses).
        where: the file or source named in errors.
        prefix: dotted path of this mapping inside the file, for error messages.

    Raises:
        ConfigError: unknown key, wrong type, or value outside the field's range/choices.
    """
    if not isinstance(data, Mapping):
        msg = f"expected a mapping, got {data!r}"
        raise ConfigError(msg, where=where, field=prefix or None)
    hints = typing.get_type_hints(cls)
    fields = {f.name: f for f in dataclasses.fields(cls)}  # type: ignore[arg-type]
    kwargs: dict[str, Any] = {}
    for key, value in data.items():
        name = f"{prefix}.{key}" if prefix else str(key)
        if key not in fields:
            close = difflib.get_close_matches(str(key), list(fields), n=1)
            hint = f" (did you mean '{close[0]}'?)" if close else ""
            msg = f"unknown key{hint}; valid keys: {', '.join(fields)}"
            raise ConfigError(msg, where=where, field=name)
        kwargs[key] = _convert(hints[key], value, fields[key].metadata, where, name)
    missing = [n for n, f in fields.items() if n not in kwargs and f.default is dataclasses.MISSING
               and f.default_factory is dataclasses.MISSING]
    if missing:
        field = f"{prefix}.{missing[0]}" if prefix else missing[0]
        msg = "required key is missing"
        raise ConfigError(msg, where=where, field=field)
    try:
        return cls(**kwargs)
    except ConfigError as err:  # a __post_init__ check names its class: name the file instead
        if where is None or err.where != cls.__name__:
            raise
        field = f"{prefix}.{err.field}" if prefix and err.field else (err.field or prefix)
        raise ConfigError(err.message, where=where, field=field or None) from err


def to_dict(obj: Any) -> Any:
    """Inverse of from_dict: dataclasses to plain dicts, tuples to lists (YAML/JSON friendly)."""
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        return {f.name: to_dict(getattr(obj, f.name)) for f in dataclasses.fields(obj)}
    if isinstance(obj, tuple | list):
        return [to_dict(v) for v in obj]
    if isinstance(obj, Path):
        return str(obj)
    return obj


def _type_name(tp: Any) -> str:
    return getattr(tp, "__name__", str(tp))


def _convert(tp: Any, value: Any, meta: Mapping[str, Any], where: str | Path | None,
             name: str) -> Any:
    origin = typing.get_origin(tp)
    args = typing.get_args(tp)
    if origin in (typing.Union, types.UnionType):
        if value is None and type(None) in args:
            return None
        errors = []
        for option in (a for a in args if a is not type(None)):
            try:
                return _convert(option, value, meta, where, name)
            except ConfigError as err:
                errors.append(str(err))
        msg = f"expected {' or '.join(_type_name(a) for a in args)}, got {value!r}"
        raise ConfigError(msg, where=where, field=name)
    if dataclasses.is_dataclass(tp):
        return from_dict(tp, value, where=where, prefix=name)  # type: ignore[arg-type]
    if origin is typing.Literal:
        if value not in args:
            msg = f"expected one of {list(args)}, got {value!r}"
            raise ConfigError(msg, where=where, field=name)
        return value
    if origin in (tuple, list):
        if not isinstance(value, list | tuple):
            msg = f"expected a list, got {value!r}"
            raise ConfigError(msg, where=where, field=name)
        if origin is tuple and args and args[-1] is not Ellipsis and len(args) != len(value):
            msg = f"expected a list of {len(args)} values, got {value!r}"
            raise ConfigError(msg, where=where, field=name)
        item_types = [args[0]] * len(value) if (origin is list or args[-1] is Ellipsis) else args
        items = [_convert(t, v, meta, where, f"{name}[{i}]")
                 for i, (t, v) in enumerate(zip(item_types, value, strict=True))]
        return tuple(items) if origin is tuple else items
    if tp is float:
        if isinstance(value, bool) or not isinstance(value, int | float):
            msg = f"expected a float{_range_text(meta)}, got {value!r}"
            raise ConfigError(msg, where=where, field=name)
        if not math.isfinite(value):  # NaN passes every range check: reject it here
            msg = f"expected a finite float{_range_text(meta)}, got {value!r}"
            raise ConfigError(msg, where=where, field=name)
        value = float(value)
    elif tp is int:
        if isinstance(value, bool) or not isinstance(value, int):
            if isinstance(value, float) and value.is_integer():  # YAML 4e6 is a float
                value = int(value)
            else:
                msg = f"expected an integer{_range_text(meta)}, got {value!r}"
                raise ConfigError(msg, where=where, field=name)
    elif tp is bool:
        if not isinstance(value, bool):
            msg = f"expected true or false, got {value!r}"
            raise ConfigError(msg, where=where, field=name)
    elif tp is str:
        if not isinstance(value, str):
            msg = f"expected a string, got {value!r}"
            raise ConfigError(msg, where=where, field=name)
    elif tp is Path:
        if not isinstance(value, str | Path):
            msg = f"expected a path, got {value!r}"
            raise ConfigError(msg, where=where, field=name)
        value = Path(value)
    _check_range(value, meta, where, name, tp)
    return value


def _range_text(meta: Mapping[str, Any]) -> str:
    low, high = meta.get("low"), meta.get("high")
    if low is None and high is None:
        return ""
    left = "(" if meta.get("low_open") else "["
    right = ")" if meta.get("high_open") else "]"
    lo = "-inf" if low is None else _num(low)
    hi = "inf" if high is None else _num(high)
    return f" in {left}{lo}, {hi}{right}"


def _num(x: float) -> str:
    return f"{x:g}"


def _check_range(value: Any, meta: Mapping[str, Any], where: str | Path | None, name: str,
                 tp: Any) -> None:
    choices = meta.get("choices")
    if choices is not None and value not in choices:
        msg = f"expected one of {list(choices)}, got {value!r}"
        raise ConfigError(msg, where=where, field=name)
    if not isinstance(value, int | float) or isinstance(value, bool):
        return
    low, high = meta.get("low"), meta.get("high")
    too_low = low is not None and (value <= low if meta.get("low_open") else value < low)
    too_high = high is not None and (value >= high if meta.get("high_open") else value > high)
    if too_low or too_high:
        kind = "an integer" if tp is int else "a float"
        msg = f"expected {kind}{_range_text(meta)}, got {value!r}"
        raise ConfigError(msg, where=where, field=name)
