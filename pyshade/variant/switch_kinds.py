"""The kinds of row in the switch table (:mod:`pyshade.variant.switch_table`).

A row is one choice of :class:`~pyshade.variant.source.ShaderFeatures` seen from every side:

- ``defines(f)``: the ``#define`` lines of the specialised variant ``f`` (constants the
  GLSL compiler folds, so the dead branches disappear);
- ``uber_defines(f)``: the uber program's ``#define`` lines (most rows: none, there the
  choice is a uniform);
- ``uniforms(f, lights)``: the uber program's uniforms drawing one object whose
  specialised variant would be ``f``;
- ``report(f)``: ``label=value`` for ``explain()`` and ``--explain`` (None at the default).

``glsl`` names the preprocessor names the shaders read for the row and
``uniform_names`` its uber uniforms (all declared in ``shaders/interface/features.glsl``);
``read_in`` lists the files under ``shaders/`` that read a define features.glsl does not
(compile-only switches). ``tests/variant/test_switch_table.py`` holds the GLSL to these lists.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from .source import ShaderFeatures

FeatureTest = Callable[["ShaderFeatures"], bool]
UniformValue = bool | int | tuple[int, ...] | tuple[bool, ...]
Uniforms = tuple[tuple[str, UniformValue], ...]


def glsl_bool(value: bool) -> str:
    """A Python truth value as a GLSL literal."""
    return "true" if value else "false"


@dataclass(frozen=True, kw_only=True)
class Switch:
    """A row of the switch table; this base row only chooses a program (no GLSL name)."""

    label: str  # its name in the report
    fields: tuple[str, ...] = ()  # the ShaderFeatures fields it follows
    glsl: tuple[str, ...] = ()
    uniform_names: tuple[str, ...] = ()
    read_in: tuple[str, ...] = ()
    always_reported: bool = False
    # The value the report shows (default: the first field's value).
    show: Callable[[ShaderFeatures], str] | None = None

    def defines(self, f: ShaderFeatures) -> tuple[str, ...]:
        return ()

    def uber_defines(self, f: ShaderFeatures) -> tuple[str, ...]:
        return ()

    def uniforms(self, f: ShaderFeatures, lights: int) -> Uniforms:
        return ()

    def shown(self, f: ShaderFeatures) -> str:
        return self.show(f) if self.show else str(getattr(f, self.fields[0]))

    def report(self, f: ShaderFeatures) -> str | None:
        """``label=value``; None where the value is the default's and need not be read."""
        if not self.fields:
            return None  # derived from other rows (texture coordinates)
        value = self.shown(f)
        if not self.always_reported and value == self.shown(type(f)()):
            return None
        return f"{self.label}={value}"


@dataclass(frozen=True, kw_only=True)
class OnOff(Switch):
    """A row that is on or off: ``on`` (default: its bool field) says which; ``only_if``
    limits where its define is written (a group's members, where the head is on)."""

    define: str
    on: FeatureTest | None = None
    only_if: FeatureTest | None = None

    def is_on(self, f: ShaderFeatures) -> bool:
        return self.on(f) if self.on is not None else bool(getattr(f, self.fields[0]))

    def written(self, f: ShaderFeatures) -> bool:
        return self.only_if is None or self.only_if(f)


@dataclass(frozen=True, kw_only=True)
class Toggle(OnOff):
    """``DEFINE true|false`` in every specialised variant, a bool uniform in the uber
    program: a branch the shading code takes or skips. Where ``only_if`` leaves the define
    out, the variant reads features.glsl's default, false, and the uniform is false too."""

    uniform: str

    def __post_init__(self) -> None:
        object.__setattr__(self, "glsl", (self.define,))
        object.__setattr__(self, "uniform_names", (self.uniform,))

    def defines(self, f: ShaderFeatures) -> tuple[str, ...]:
        return (f"{self.define} {glsl_bool(self.is_on(f))}",) if self.written(f) else ()

    def uniforms(self, f: ShaderFeatures, lights: int) -> Uniforms:
        return ((self.uniform, self.is_on(f) and self.written(f)),)


@dataclass(frozen=True, kw_only=True)
class Flag(OnOff):
    """``DEFINE`` (or ``DEFINE constant``) present only where on: it adds inputs,
    samplers or outputs to a specialised variant. In the uber program a bool uniform
    (``uniform``), or, with ``in_uber``, the same define (a layout choice)."""

    uniform: str | None = None
    constant: str = ""  # written after the name: "true" for a switch tested with `if`
    in_uber: bool = False

    def __post_init__(self) -> None:
        object.__setattr__(self, "glsl", (self.define,))
        object.__setattr__(self, "uniform_names", (self.uniform,) if self.uniform else ())

    def defines(self, f: ShaderFeatures) -> tuple[str, ...]:
        if not (self.is_on(f) and self.written(f)):
            return ()
        return (f"{self.define} {self.constant}" if self.constant else self.define,)

    def uber_defines(self, f: ShaderFeatures) -> tuple[str, ...]:
        return self.defines(f) if self.in_uber else ()

    def uniforms(self, f: ShaderFeatures, lights: int) -> Uniforms:
        return ((self.uniform, self.is_on(f)),) if self.uniform else ()


@dataclass(frozen=True, kw_only=True)
class FlagGroup(Switch):
    """Flags reported together as ``label=[labels of those on]`` (the material maps)."""

    members: tuple[Flag, ...]

    def __post_init__(self) -> None:
        for name in ("glsl", "uniform_names", "fields"):
            object.__setattr__(self, name, tuple(
                value for flag in self.members for value in getattr(flag, name)))

    def defines(self, f: ShaderFeatures) -> tuple[str, ...]:
        return tuple(d for flag in self.members for d in flag.defines(f))

    def uniforms(self, f: ShaderFeatures, lights: int) -> Uniforms:
        return tuple(u for flag in self.members for u in flag.uniforms(f, lights))

    def shown(self, f: ShaderFeatures) -> str:
        return str([flag.label for flag in self.members if flag.is_on(f)])


@dataclass(frozen=True, kw_only=True)
class Choice(Switch):
    """One of a few named values: ``DEFINE id`` in a specialised variant where the value
    is not ``unwritten`` (features.glsl's default), an int uniform in the uber program."""

    define: str
    uniform: str
    ids: Mapping[str, int]
    unwritten: str

    def __post_init__(self) -> None:
        object.__setattr__(self, "glsl", (self.define,))
        object.__setattr__(self, "uniform_names", (self.uniform,))

    def _value(self, f: ShaderFeatures) -> str:
        value: str = getattr(f, self.fields[0])
        return value

    def defines(self, f: ShaderFeatures) -> tuple[str, ...]:
        value = self._value(f)
        return () if value == self.unwritten else (f"{self.define} {self.ids[value]}",)

    def uniforms(self, f: ShaderFeatures, lights: int) -> Uniforms:
        return ((self.uniform, self.ids[self._value(f)]),)
