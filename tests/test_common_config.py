"""common.config: frozen dataclasses read with yaml_load_typed, the one-line messages, and the
number check."""

from __future__ import annotations

import doctest
from dataclasses import dataclass, field
from typing import Literal

import pytest

import common.config
import planning.errors
from common.config import ConfigError, load_config


@dataclass(frozen=True)
class Inner:
    gain_per_s: float = 1.0
    mode: Literal["a", "b"] = "a"


@dataclass(frozen=True)
class Outer:
    point_m: tuple[float, float]
    values: tuple[float, ...] = (1.0, 2.0)
    inner: Inner = field(default_factory=Inner)
    count: int = 3
    label: str | None = None

    def __post_init__(self) -> None:
        if len(self.point_m) != 2:
            raise ConfigError(f"point_m must be a pair, got {self.point_m!r}")


def _load(tmp_path, text: str, **options):
    path = tmp_path / "config.yaml"
    path.write_text(text)
    return load_config(Outer, path=path, **options), path


def test_frozen_dataclasses_with_tuples_and_defaults_are_read(tmp_path):
    config, _ = _load(tmp_path, "point_m: [1, 2]\ninner: {mode: b}\n")
    assert config == Outer(point_m=(1.0, 2.0), inner=Inner(mode="b"))
    assert isinstance(config.point_m, tuple) and config.values == (1.0, 2.0)
    assert load_config(Outer, document={"point_m": (0, 1), "values": []}).values == ()


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("point_m: [1, 2]\nspeed: 1", "unknown keys ['speed']"),
        ("point_m: [1, 2]\ninner: {gain: 1}", "inner has unknown keys ['gain']"),
        (
            "point_m: [1, 2]\ninner: {gain_per_s: fast}",
            "inner.gain_per_s must be a number, got 'fast'",
        ),
        (
            "point_m: [1, 2]\ninner: {gain_per_s: true}",
            "inner.gain_per_s must be a number, got True",
        ),
        ("point_m: [1, 2]\ncount: 2.5", "count must be an integer, got 2.5"),
        ("point_m: [1, x]", "point_m must be a number, got 'x'"),
        ("point_m: 3", "point_m must be a list of numbers, got 3"),
        ("point_m: [1, 2]\ninner: 4", "inner must be a mapping, got 4"),
        ("point_m: [1, 2]\nlabel: [a]", "label must be a string, got ['a']"),
        ("values: [1]", "missing keys ['point_m']"),
        ("point_m: [1, 2, 3]", "point_m must be a pair"),
        ("- 1", "the document must be a mapping, got [1]"),
        ("point_m: [1", "not valid YAML at line 1"),
    ],
)
def test_bad_files_are_named_in_one_line(tmp_path, text, message):
    with pytest.raises(ConfigError) as caught:
        _load(tmp_path, text, what="test file")
    text = str(caught.value)
    assert message in text and text.startswith(f"test file {tmp_path}") and "\n" not in text


def test_unreadable_and_non_utf8_files_and_the_error_type(tmp_path):
    with pytest.raises(ValueError, match="cannot read .*absent.yaml"):
        load_config(Outer, path=tmp_path / "absent.yaml", error=ValueError)
    path = tmp_path / "latin.yaml"
    path.write_bytes("point_m: [1, 2]\nlabel: caf\xe9\n".encode("latin-1"))
    with pytest.raises(ConfigError, match=r"not UTF-8 text \(utf-8 decoding fails at byte 26"):
        load_config(Outer, path=path)


@dataclass(frozen=True)
class Numbers:
    values: tuple[float, ...]


def test_a_list_document_is_read_into_its_list_field(tmp_path):
    path = tmp_path / "list.yaml"
    path.write_text("- 4\n- 5\n")
    assert load_config(Numbers, path=path, list_field="values") == Numbers((4.0, 5.0))
    path.write_text("- 4\n- a\n")
    with pytest.raises(ConfigError, match="values must be a number, got 'a'"):
        load_config(Numbers, path=path, list_field="values")


def test_allow_unknown_reads_a_part_of_a_file():
    config = load_config(Numbers, document={"values": [1], "other": {"x": 1}}, allow_unknown=True)
    assert config == Numbers((1.0,))


@pytest.mark.parametrize("module", [common.config, planning.errors])
def test_doctests(module):
    result = doctest.testmod(module)
    assert result.attempted > 0 and result.failed == 0
