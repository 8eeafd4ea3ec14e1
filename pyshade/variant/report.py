"""What a variant is, seen from outside the compiler: the uber program's run-time switches
for one object and the ``explain()`` report of a variant, both read from the switch
table (:mod:`pyshade.variant.switch_table`)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import moderngl

from .source import ShaderFeatures
from .switch_table import report_features, uber_uniforms


@dataclass(frozen=True)
class VariantReport:
    """``Renderer.explain``'s answer for one object."""

    object_name: str
    features: ShaderFeatures
    defines: tuple[str, ...]
    program: str
    source_bytes: dict[str, int]
    cached: bool
    compile_seconds: float

    def lines(self) -> list[str]:
        """The program and where it came from, the features (pyshade.variant.switch_table's
        rows away from their defaults), the defines."""
        sizes = ", ".join(f"{stage.split('_')[0]} {size / 1024:.1f} KiB"
                          for stage, size in self.source_bytes.items())
        where = "from the in-process cache" if self.cached else \
            f"compiled now in {1000 * self.compile_seconds:.0f} ms"
        return [
            f"{self.object_name}: program {self.program} ({sizes}), {where}",
            f"  features: {report_features(self.features)}",
            "  defines: " + "; ".join(self.defines),
        ]


def uniform_member(program: moderngl.Program, name: str) -> moderngl.Uniform | None:
    """``program``'s uniform ``name``, or None where the program has none (the GLSL
    compiler drops unused uniforms: u_view_direction for a local viewer, ...)."""
    member = program.get(name, None)
    return member if isinstance(member, moderngl.Uniform) else None


def write_member(member: moderngl.Uniform, value: object) -> None:
    """``member = value``: bytes written raw, anything else through ``.value``."""
    if isinstance(value, bytes):
        member.write(value)
    else:
        member.value = value


def set_uniform(program: moderngl.Program, name: str, value: object) -> None:
    """``program[name] = value`` (bytes written raw); nothing if the program has no such
    uniform."""
    member = uniform_member(program, name)
    if member is not None:
        write_member(member, value)


def set_switches(set_value: Callable[[str, object], None], features: ShaderFeatures,
                 lights: int) -> None:
    """The uber program's run-time choices for one object whose specialised variant would
    be ``features``, summing ``lights`` lights: each of the switch table's uniforms handed
    to ``set_value(name, value)`` (``set_uniform`` on a program, or a pass's recording of
    its draws, pyshade.render.draw.objects.UniformWrites.set)."""
    for name, value in uber_uniforms(features, lights):
        set_value(name, value)
