"""Configuration files: frozen dataclasses read from YAML with Drake's ``yaml_load_typed``, and
the one check of a configuration's numbers.

The YAML keys of a file are the field names of its dataclass, nested sections nested
dataclasses; unknown keys, values of the wrong type and missing required fields (those
without a default) are errors. Every message is one line naming the file and the key or
value (e.g. ``scene.yaml: guidance.apf has unknown keys ['eta']``).

``yaml_load_typed`` fills a default-constructed object field by field, which a frozen
dataclass refuses, and it knows no tuples, ``Literal`` or string annotations. So
:func:`load_config` loads into a mutable mirror of the schema (tuples as lists, ``Literal`` as
``str``, every field defaulted) and then builds the frozen dataclasses through their
constructors: ``__post_init__`` checks the values that were read.
"""

from __future__ import annotations

import dataclasses
import functools
import math
import os
import types
import typing
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any, TypeVar

import yaml
from pydrake.common.yaml import yaml_load_data, yaml_load_typed

T = TypeVar("T")

_MISSING = object()


class ConfigError(ValueError):
    """A configuration file or value that cannot be used (the message names it)."""


def check_number(
    label: str, value: Any, *, positive: bool | None, error: type[Exception] = ConfigError
) -> float:
    """``value`` as a float, if it is a finite number: > 0 if ``positive``, >= 0 if
    ``positive`` is False, of any sign if None.

    Raises:
        error: naming ``label`` and the value.
    """
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise error(f"{label} must be a finite number, got {value!r}")
    if positive is not None and ((value <= 0.0) if positive else (value < 0.0)):
        raise error(f"{label} must be {'> 0' if positive else '>= 0'}, got {value}")
    return float(value)


def require_numbers(
    config: object,
    names: Iterable[str],
    *,
    positive: bool | None,
    error: type[Exception] = ConfigError,
    where: str | None = None,
) -> None:
    """:func:`check_number` on each attribute ``names`` of ``config``, labelled
    ``where.name`` (``where`` defaults to the class name; ``""`` labels by the name alone).

    >>> @dataclasses.dataclass
    ... class Gains:
    ...     k_per_s: float = -1.0
    >>> require_numbers(Gains(), ["k_per_s"], positive=False)
    Traceback (most recent call last):
    ...
    common.config.ConfigError: Gains.k_per_s must be >= 0, got -1.0
    """
    prefix = type(config).__name__ if where is None else where
    for name in names:
        label = f"{prefix}.{name}" if prefix else name
        check_number(label, getattr(config, name), positive=positive, error=error)


def load_config(
    schema: type[T],
    *,
    path: str | os.PathLike[str] | None = None,
    document: Any = None,
    error: type[Exception] = ConfigError,
    what: str = "",
    list_field: str | None = None,
    allow_unknown: bool = False,
) -> T:
    """The frozen dataclass ``schema`` read from the YAML file ``path`` (UTF-8) or from an
    already parsed ``document``, through ``yaml_load_typed`` (a document, or a file read
    into ``list_field``, is handed to it as ``yaml.safe_dump`` text).

    Args:
        schema: a dataclass (frozen or not) whose fields are the file's keys.
        path: the YAML file; or
        document: its parsed content (a mapping; tuples are taken as lists).
        error: the exception type raised.
        what: a noun put before the file name in messages (e.g. ``"scene file"``).
        list_field: the document is a list, read as ``{list_field: document}``.
        allow_unknown: ignore keys the schema does not have (for reading a part of a file).

    Raises:
        error: an unreadable file, text that is not UTF-8 or not YAML, a document that is
            not a mapping, an unknown or missing key, a value of the wrong type, or a value
            its dataclass refuses; one line starting with ``what`` and the file.
    """
    label = f"{what} {path}".strip() if path is not None else (what or schema.__name__)
    text = None
    if path is not None:
        try:
            text = Path(path).read_bytes().decode("utf-8")
        except OSError as e:
            raise error(f"cannot read {label}: {e.strerror or e}") from None
        except UnicodeDecodeError as e:
            reason = f"utf-8 decoding fails at byte {e.start}: {e.reason}"
            raise error(f"cannot read {label}: not UTF-8 text ({reason})") from None
        try:
            document = yaml_load_data(text) if text.strip() else None
        except yaml.YAMLError as e:
            mark = getattr(e, "problem_mark", None)
            where = f" at line {mark.line + 1}" if mark is not None else ""
            problem = getattr(e, "problem", None) or str(e).splitlines()[0]
            raise error(f"{label}: not valid YAML{where}: {problem}") from None
    if list_field is not None:
        if not isinstance(document, list):
            raise error(f"{label}: the document must be a list, got {document!r}")
        document, text = {list_field: document}, None
    if document is None:
        document, text = {}, None
    if not isinstance(document, Mapping):
        raise error(f"{label}: the document must be a mapping, got {document!r}")
    try:
        mirror = yaml_load_typed(
            schema=_mirror(schema),
            data=yaml.safe_dump(_plain(document)) if text is None else text,
            allow_yaml_with_no_schema=allow_unknown,
        )
    except (RuntimeError, ValueError, TypeError, AssertionError) as e:
        problem = _diagnose(schema, document, "", allow_unknown) or _first_line(e)
        raise error(f"{label}: {problem}") from None
    try:
        return _build(schema, mirror, "", error)
    except error as e:
        raise error(f"{label}: {e}") from None


def _first_line(e: Exception) -> str:
    lines = str(e).strip().splitlines()
    return lines[0] if lines else type(e).__name__


def _plain(value: Any) -> Any:
    """``value`` with tuples as lists (safe_dump writes no tuples)."""
    if isinstance(value, Mapping):
        return {key: _plain(item) for key, item in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(item) for item in value]
    return value


def _optional(hint: Any) -> Any:
    """``X`` of ``X | None``, else None."""
    args = typing.get_args(hint)
    if typing.get_origin(hint) in (typing.Union, types.UnionType) and type(None) in args:
        rest = [a for a in args if a is not type(None)]
        return rest[0] if len(rest) == 1 else None
    return None


def _items(hint: Any) -> Any:
    """The element type of ``list[X]``, ``tuple[X, ...]`` or a tuple of one type, else None."""
    origin, args = typing.get_origin(hint), typing.get_args(hint)
    if origin is list or (origin is tuple and args and len(set(args) - {Ellipsis}) == 1):
        return args[0]
    return None


@functools.cache
def _hints(schema: type) -> dict[str, Any]:
    return typing.get_type_hints(schema)


def _mirror_type(hint: Any) -> Any:
    if dataclasses.is_dataclass(hint):
        return _mirror(hint)
    inner = _optional(hint)
    if inner is not None:
        return _mirror_type(inner) | None
    item = _items(hint)
    if item is not None:
        return list[_mirror_type(item)]
    if typing.get_origin(hint) is typing.Literal:
        return type(typing.get_args(hint)[0])
    return hint


def _default(schema: type, item: dataclasses.Field) -> Any:
    if item.default is not dataclasses.MISSING:
        value = item.default
    elif item.default_factory is not dataclasses.MISSING:
        value = item.default_factory()
    else:
        return None
    return _to_mirror(_hints(schema)[item.name], value)


def _to_mirror(hint: Any, value: Any) -> Any:
    """A default ``value`` of type ``hint`` as the mirror holds it."""
    if value is None:
        return None
    hint = _optional(hint) or hint
    if dataclasses.is_dataclass(hint):
        names = [item.name for item in dataclasses.fields(hint) if item.init]
        return _mirror(hint)(
            **{name: _to_mirror(_hints(hint)[name], getattr(value, name)) for name in names}
        )
    item = _items(hint)
    if item is not None:
        return [_to_mirror(item, entry) for entry in value]
    return value


@functools.cache
def _mirror(schema: type) -> type:
    """A mutable dataclass with the fields of ``schema``, every one defaulted (a required
    field to None), the types those ``yaml_load_typed`` reads."""
    specs = []
    for item in dataclasses.fields(schema):
        if not item.init:
            continue
        hint = _mirror_type(_hints(schema)[item.name])
        if _default(schema, item) is None and _optional(hint) is None:
            hint = hint | None
        factory = functools.partial(_default, schema, item)
        specs.append((item.name, hint, dataclasses.field(default_factory=factory)))
    return dataclasses.make_dataclass(f"{schema.__name__}Yaml", specs)


def _required(item: dataclasses.Field) -> bool:
    return item.default is dataclasses.MISSING and item.default_factory is dataclasses.MISSING


def _build(hint: Any, value: Any, where: str, error: type[Exception]) -> Any:
    """The value of type ``hint`` (frozen dataclasses, tuples) from the mirror's ``value``."""
    if value is None:
        return None
    hint = _optional(hint) or hint
    if dataclasses.is_dataclass(hint):
        items = [item for item in dataclasses.fields(hint) if item.init]
        missing = [i.name for i in items if _required(i) and getattr(value, i.name) is None]
        if missing:
            raise error(f"{where} is missing keys {missing}" if where else
                        f"missing keys {missing}")  # fmt: skip
        return hint(**{
            i.name: _build(_hints(hint)[i.name], getattr(value, i.name), _join(where, i.name),
                           error)
            for i in items
        })  # fmt: skip
    item = _items(hint)
    if item is not None:
        entries = [_build(item, entry, f"{where}[{k}]", error) for k, entry in enumerate(value)]
        return tuple(entries) if typing.get_origin(hint) is tuple else entries
    return value


def _join(where: str, name: str) -> str:
    return f"{where}.{name}" if where else name


_NOUNS = {float: "a number", int: "an integer", str: "a string", bool: "true or false"}


def _diagnose(hint: Any, value: Any, where: str, allow_unknown: bool) -> str | None:
    """The first key or value of ``value`` that ``hint`` does not take, named; None if none
    is found (the caller then reports ``yaml_load_typed``'s own message)."""
    inner = _optional(hint)
    if inner is not None:
        return None if value is None else _diagnose(inner, value, where, allow_unknown)
    if dataclasses.is_dataclass(hint):
        if not isinstance(value, Mapping):
            return f"{where} must be a mapping, got {value!r}"
        known = {item.name for item in dataclasses.fields(hint) if item.init}
        unknown = sorted(set(map(str, value)) - known)
        if unknown and not allow_unknown:
            return f"{where} has unknown keys {unknown}" if where else f"unknown keys {unknown}"
        found = (_diagnose(_hints(hint)[name], value[name], _join(where, name), allow_unknown)
                 for name in known if name in value)  # fmt: skip
        return next((problem for problem in found if problem), None)
    item = _items(hint)
    if item is not None:
        if not isinstance(value, list):
            of = " of numbers" if item in (float, int) else ""
            return f"{where} must be a list{of}, got {value!r}"
        # entries that are sections are named by index, numbers by the list
        indexed = dataclasses.is_dataclass(_optional(item) or item)
        found = (_diagnose(item, entry, f"{where}[{k}]" if indexed else where, allow_unknown)
                 for k, entry in enumerate(value))  # fmt: skip
        return next((problem for problem in found if problem), None)
    if typing.get_origin(hint) is typing.Literal:
        hint = type(typing.get_args(hint)[0])
    if hint in _NOUNS:
        if isinstance(value, bool) != (hint is bool) or not _takes(hint, value):
            return f"{where} must be {_NOUNS[hint]}, got {value!r}"
    return None


def _takes(hint: type, value: Any) -> bool:
    """Whether ``yaml_load_typed`` reads ``value`` as a ``hint`` (it parses numbers in text)."""
    if hint in (float, int) and isinstance(value, str):
        try:
            hint(value)
        except ValueError:
            return False
        return True
    if hint is float:
        return isinstance(value, (int, float))
    if hint is int:
        return isinstance(value, int) or (isinstance(value, float) and value.is_integer())
    return isinstance(value, hint)
