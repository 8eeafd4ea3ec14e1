"""Field rules: what each field of the scene model accepts, declared beside the field.

A rule is written once and used twice. :meth:`Rule.parse` turns a scene file's value (TOML
types: arrays are lists, numbers may be integers) into the model's value, checking it;
:meth:`Rule.check` holds a value already in the model (a scene built in code) to the same
rule. Both raise :class:`~pyshade.errors.SceneError` with one text for one problem, so a
scene reports the same key and the same words however it was made.

Fields declare their rule with :func:`ruled`: ``shininess: float = ruled(32.0,
Ranged(0, MAX_INTENSITY))``; :func:`check_fields` runs every declared rule of a dataclass.
"""

from __future__ import annotations

import math
import numbers
from abc import ABC, abstractmethod
from collections.abc import Sequence
from dataclasses import MISSING, dataclass, field, fields, is_dataclass
from functools import cache, lru_cache
from typing import Any, TypeVar

import numpy as np

from ...errors import SceneError

# Bounds that keep every float32 product in the shaders finite (see the README's table of
# extremes): coordinates up to 1e12 in magnitude, intensities and coefficients up to 1e6.
MAX_COORDINATE = 1e12
MAX_INTENSITY = 1e6
MAX_IMAGE_SIDE = 16384

T = TypeVar("T")


def kind_of(value: Any) -> str:
    """How a value is named in messages: TOML's words for TOML's types."""
    if isinstance(value, np.ndarray):
        return "an array"
    return {bool: "a boolean", int: "an integer", float: "a float", str: "a string",
            list: "an array", tuple: "an array", dict: "a table"}.get(
                type(value), type(value).__name__)


def is_number(value: Any) -> bool:
    """A real number, not a boolean (Python's or NumPy's)."""
    if type(value) in (float, int):  # the common case, before the slower ABC check
        return True
    return isinstance(value, numbers.Real) and not isinstance(value, bool | np.bool_)


def number(source: str, key: str, value: Any) -> float:
    """A finite number (integers become floats)."""
    if not is_number(value):
        raise SceneError(source, key, f"must be a number, got {kind_of(value)} {value!r}")
    if not math.isfinite(value):
        raise SceneError(source, key, f"must be finite, got {value!r}")
    return float(value)


def _sequence(value: Any) -> bool:
    return isinstance(value, list | tuple | np.ndarray)


class Rule(ABC):
    """What one field accepts. ``parse`` reads a scene file's value, ``check`` a model's."""

    @abstractmethod
    def parse(self, source: str, key: str, value: Any) -> Any:
        """The model's value of a scene file's ``value``; SceneError when it breaks the rule."""

    @abstractmethod
    def describe(self) -> str:
        """What the rule accepts, in words (the scene-model guide's table)."""

    def check(self, source: str, key: str, value: Any) -> None:
        self.parse(source, key, value)


@dataclass(frozen=True)
class Ranged(Rule):
    """A number in [low, high] (an open end with ``low_open`` / ``high_open``; None: none)."""

    low: float | None = None
    high: float | None = None
    low_open: bool = False
    high_open: bool = False

    def span(self) -> str:
        left, right = "(" if self.low_open else "[", ")" if self.high_open else "]"
        lowest = "-inf" if self.low is None else self.low
        highest = "inf" if self.high is None else self.high
        return f"{left}{lowest}, {highest}{right}"

    def describe(self) -> str:
        left, right = "(" if self.low_open else "[", ")" if self.high_open else "]"
        lowest = "-inf" if self.low is None else f"{self.low:g}"
        highest = "inf" if self.high is None else f"{self.high:g}"
        return f"a number in {left}{lowest}, {highest}{right}"

    def parse(self, source: str, key: str, value: Any) -> float:
        n = number(source, key, value)
        low, high = self.low, self.high
        too_low = low is not None and (n <= low if self.low_open else n < low)
        too_high = high is not None and (n >= high if self.high_open else n > high)
        if too_low or too_high:
            raise SceneError(source, key, f"{n!r} is out of range", self.span())
        return n


@dataclass(frozen=True)
class Choice(Rule):
    """One of a few strings."""

    choices: tuple[str, ...]

    def parse(self, source: str, key: str, value: Any) -> str:
        if not isinstance(value, str) or value not in self.choices:
            raise SceneError(source, key, f"unknown value {value!r}", ", ".join(self.choices))
        return value

    def describe(self) -> str:
        return " / ".join(f"`{c}`" for c in self.choices)


@dataclass(frozen=True)
class Boolean(Rule):
    def parse(self, source: str, key: str, value: Any) -> bool:
        if not isinstance(value, bool | np.bool_):
            raise SceneError(source, key, f"must be true or false, got {kind_of(value)} "
                             f"{value!r}")
        return bool(value)

    def describe(self) -> str:
        return "true or false"


@dataclass(frozen=True)
class Text(Rule):
    """A non-empty string."""

    def parse(self, source: str, key: str, value: Any) -> str:
        if not isinstance(value, str) or not value:
            raise SceneError(source, key, f"must be a non-empty string, got {kind_of(value)} "
                             f"{value!r}")
        return value

    def describe(self) -> str:
        return "a non-empty string"


@dataclass(frozen=True)
class Vector(Rule):
    """``length`` finite numbers, magnitudes up to ``limit`` (``non_negative``: >= 0)."""

    length: int
    non_negative: bool = False
    limit: float = MAX_COORDINATE

    def parse(self, source: str, key: str, value: Any) -> tuple[float, ...]:
        if not _sequence(value) or len(value) != self.length:
            raise SceneError(source, key, f"must be an array of {self.length} numbers, got "
                             f"{kind_of(value)} {value!r}")
        values = tuple(number(source, f"{key}[{i}]", v) for i, v in enumerate(value))
        if self.non_negative and any(n < 0 for n in values):
            raise SceneError(source, key, f"must not be negative, got {list(values)}",
                             "numbers >= 0")
        if any(abs(n) > self.limit for n in values):
            raise SceneError(source, key, f"{list(values)} is too large for float32 "
                             "shading", f"magnitudes up to {self.limit:g}")
        return values

    def check(self, source: str, key: str, value: Any) -> None:
        # A scene built in code mostly holds tuples of floats, and a dataset checks one
        # camera per view: those in range pass here without parse's per-number steps.
        # Anything else (NaN and inf fail the range test) gets parse's verdict and words.
        if type(value) is tuple and len(value) == self.length:
            low, high = (0.0 if self.non_negative else -self.limit), self.limit
            for v in value:
                if type(v) is not float or not low <= v <= high:
                    break
            else:
                return
        self.parse(source, key, value)

    def describe(self) -> str:
        sign = " >= 0" if self.non_negative else ""
        return f"{self.length} numbers{sign}, magnitudes up to {self.limit:g}"


VEC3 = Vector(3)
RGB = Vector(3, non_negative=True, limit=MAX_INTENSITY)


@dataclass(frozen=True)
class Color(Rule):
    """An RGB colour [r, g, b] >= 0; a scene file may give one number for a grey."""

    def parse(self, source: str, key: str, value: Any) -> tuple[float, float, float]:
        if is_number(value):
            grey = Ranged(0, MAX_INTENSITY).parse(source, key, value)
            return (grey, grey, grey)
        r, g, b = RGB.parse(source, key, value)
        return (r, g, b)

    def check(self, source: str, key: str, value: Any) -> None:
        RGB.parse(source, key, value)

    def describe(self) -> str:
        return f"RGB, each in [0, {MAX_INTENSITY:g}] (a file may give one number: a grey)"


COLOR = Color()


@dataclass(frozen=True)
class Rgba(Rule):
    """Four numbers in [0, 1]."""

    def parse(self, source: str, key: str, value: Any) -> tuple[float, ...]:
        values = Vector(4, non_negative=True).parse(source, key, value)
        if any(n > 1 for n in values):
            raise SceneError(source, key, f"must lie in [0, 1], got {list(values)}")
        return values

    def describe(self) -> str:
        return "4 numbers in [0, 1]"


@dataclass(frozen=True)
class Colors(Rule):
    """A fixed number of colours (a checker's two, a sky's zenith, horizon and ground)."""

    count: int
    meaning: str

    def parse(self, source: str, key: str, value: Any) -> tuple[tuple[float, ...], ...]:
        if not _sequence(value) or len(value) != self.count:
            raise SceneError(source, key, f"must be {self.meaning}, got {value!r}")
        return tuple(COLOR.parse(source, f"{key}[{i}]", v) for i, v in enumerate(value))

    def check(self, source: str, key: str, value: Any) -> None:
        if not _sequence(value) or len(value) != self.count:
            raise SceneError(source, key, f"must be {self.meaning}, got {value!r}")
        for i, v in enumerate(value):
            COLOR.check(source, f"{key}[{i}]", v)

    def describe(self) -> str:
        return self.meaning


def _is_int(value: Any) -> bool:
    return isinstance(value, numbers.Integral) and not isinstance(value, bool | np.bool_)


@dataclass(frozen=True)
class IntPair(Rule):
    """Two integers, each in low..high."""

    low: int
    high: int

    def parse(self, source: str, key: str, value: Any) -> tuple[int, int]:
        if not (_sequence(value) and len(value) == 2 and all(_is_int(v) for v in value)):
            raise SceneError(source, key, f"must be an array of 2 integers, got {value!r}")
        if not all(self.low <= v <= self.high for v in value):
            raise SceneError(source, key, f"{value!r} is out of range",
                             f"integers {self.low}..{self.high}")
        return (int(value[0]), int(value[1]))

    def describe(self) -> str:
        return f"2 integers, {self.low}..{self.high}"


SIZE = IntPair(1, MAX_IMAGE_SIDE)


@dataclass(frozen=True)
class PowerOfTwo(Rule):
    """A power of two in low..high (map and face sizes)."""

    low: int = 16
    high: int = 8192

    def parse(self, source: str, key: str, value: Any) -> int:
        ok = _is_int(value) and self.low <= value <= self.high and value & (value - 1) == 0
        if not ok:
            raise SceneError(source, key, f"{value!r} is not a positive power of two",
                             f"{self.low}, {self.low * 2}, ..., {self.high}")
        return int(value)

    def describe(self) -> str:
        return f"a power of two, {self.low}..{self.high}"


@dataclass(frozen=True)
class OddKernel(Rule):
    """A filter kernel's side: 1, 3, 5, 7 or 9."""

    def parse(self, source: str, key: str, value: Any) -> int:
        if not (_is_int(value) and value in (1, 3, 5, 7, 9)):
            raise SceneError(source, key, f"{value!r} is not an odd kernel size",
                             "1, 3, 5, 7, 9")
        return int(value)

    def describe(self) -> str:
        return "1, 3, 5, 7 or 9"


@dataclass(frozen=True)
class OrNone(Rule):
    """``None`` (the field unset), or what ``rule`` accepts."""

    rule: Rule

    def parse(self, source: str, key: str, value: Any) -> Any:
        return None if value is None else self.rule.parse(source, key, value)

    def check(self, source: str, key: str, value: Any) -> None:
        if value is not None:
            self.rule.check(source, key, value)

    def describe(self) -> str:
        return f"unset, or {self.rule.describe()}"


@dataclass(frozen=True)
class Paths(Rule):
    """A fixed number of non-empty strings (file names)."""

    count: int
    meaning: str

    def parse(self, source: str, key: str, value: Any) -> tuple[str, ...]:
        if not _sequence(value) or len(value) != self.count:
            raise SceneError(source, key, f"must list {self.meaning}")
        return tuple(Text().parse(source, f"{key}[{i}]", v) for i, v in enumerate(value))

    def describe(self) -> str:
        return self.meaning


def ruled(default: T, rule: Rule, key: str | None = None, in_code: bool = True) -> T:
    """A dataclass field with ``default`` whose values ``rule`` accepts; ``key`` is its
    name in a scene file when that differs from the field's. ``in_code`` False: a scene
    file's value is read by the rule, a scene built in code is checked where the value is
    used (a render parameter's default that the renderer checks with the parameter)."""
    made: T = field(default=default, metadata={"rule": rule, "key": key, "in_code": in_code})
    return made


def rule_of(cls: type, name: str) -> Rule:
    """The rule declared on field ``name`` of dataclass ``cls``."""
    for f in fields(cls):
        if f.name == name and "rule" in f.metadata:
            rule: Rule = f.metadata["rule"]
            return rule
    raise KeyError(f"{cls.__name__}.{name} declares no rule")


def key_of(cls: type, name: str) -> str:
    """The scene file's key of field ``name`` of ``cls``."""
    for f in fields(cls):
        if f.name == name:
            return f.metadata.get("key") or name
    raise KeyError(f"{cls.__name__} has no field {name!r}")


def default_of(cls: type, name: str) -> Any:
    for f in fields(cls):
        if f.name == name and f.default is not MISSING:
            return f.default
    raise KeyError(f"{cls.__name__}.{name} has no default")


def join(prefix: str, key: str) -> str:
    return f"{prefix}.{key}" if prefix else key


@cache
def _checked_fields(cls: type) -> tuple[tuple[str, str, Rule], ...]:
    """(field name, scene-file key, rule) of every field of ``cls`` checked in code."""
    return tuple((f.name, f.metadata.get("key") or f.name, f.metadata["rule"])
                 for f in fields(cls)
                 if "rule" in f.metadata and f.metadata.get("in_code", True))


@lru_cache(maxsize=256)
def _checked_keys(cls: type, prefix: str) -> tuple[tuple[str, str, Rule], ...]:
    """:func:`_checked_fields` with each key joined to ``prefix``: a dataset checks a
    camera per view under the same prefix, and the keys are the same strings each time."""
    return tuple((name, join(prefix, key), rule) for name, key, rule in _checked_fields(cls))


def check_fields(obj: Any, source: str, prefix: str) -> None:
    """Hold every field of dataclass ``obj`` that declares a rule to it (in field order).

    A field's rule depends on its value alone (``source`` and the key only word the
    error), so a value that passed once passes again: the last passing value of each
    field of each class is kept, and the very same object (``is``) is not checked twice
    when it cannot have changed (numbers, strings, None and flat tuples of those). A
    dataset's cameras share their lens, size and up vector with the camera they were
    made from; each new eye is still checked."""
    assert is_dataclass(obj)
    cls: type = type(obj)
    keys = _checked_keys(cls, prefix)
    passed = _passed.get(cls)
    if passed is None:
        passed = _passed[cls] = [_NOTHING] * len(keys)
    for i, (name, key, rule) in enumerate(keys):
        value = getattr(obj, name)
        if value is passed[i]:
            continue
        rule.check(source, key, value)
        if _unchangeable(value):
            passed[i] = value


_NOTHING = object()
# Per dataclass, the last value of each checked field that passed its rule (kept alive
# here, so that an ``is`` test can never meet a new object at a reused address).
_passed: dict[type, list[object]] = {}
_SCALARS = (float, int, str, bool, type(None))


def _unchangeable(value: object) -> bool:
    """Whether ``value`` can never hold other contents: a number, string or None, or a
    tuple of those."""
    kind = type(value)
    if kind in _SCALARS:
        return True
    return kind is tuple and all(type(v) in _SCALARS for v in value)  # type: ignore[attr-defined]


def nonzero(source: str, key: str, vector: Sequence[float]) -> None:
    """A direction must have one: not the zero vector."""
    if not any(vector):
        raise SceneError(source, key, "must not be the zero vector (it has no direction)")
