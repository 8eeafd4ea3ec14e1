"""GLSL sources: finding shaders/, resolving ``#include``, building variants, compiling.

A variant is the program text for one :class:`ShaderFeatures` value: ``#define`` lines
chosen from the scene, then the program's source with every ``#include "file"`` replaced
by that file (once; the files carry include guards too). The assembled text keeps a map
from each of its lines back to (file, line), so a compile error names the line in the
original file, not in the assembled text.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from functools import lru_cache
from pathlib import Path
from typing import Literal

import moderngl

from ..errors import ShaderCompileError
from ..scene.model.types import AlphaMode, Shading, SpecularModel
from .switch_table import UBER_MAX_LIGHTS, variant_defines

GLSL_VERSION = "#version 330 core"
_INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"\s*$')
# Mesa: "0:12(5): error: ..."; NVIDIA: "0(12) : error ..."
_MESA_LINE = re.compile(r"^\s*(\d+):(\d+)\((\d+)\):\s*(.*)$")
_NVIDIA_LINE = re.compile(r"^\s*(\d+)\((\d+)\)\s*:\s*(.*)$")


def shader_root() -> Path:
    """The shaders/ folder: inside the installed package, or at the repository's top."""
    here = Path(__file__).resolve().parents[1]  # the pyshade package
    for candidate in (here / "shaders", here.parent / "shaders"):
        if (candidate / "lighting").is_dir():
            return candidate
    raise FileNotFoundError(
        f"pyshade's GLSL folder was not found next to {here}; reinstall pyshade "
        "(`pip install -e .` from the repository or a wheel that contains pyshade/shaders)"
    )


@dataclass(frozen=True)
class AssembledSource:
    """GLSL text with its includes resolved and a line map back to the original files."""

    text: str
    origins: tuple[tuple[str, int], ...]  # for assembled line i (1-based): (file, line)

    def origin(self, line: int) -> tuple[str, int]:
        if 1 <= line <= len(self.origins):
            return self.origins[line - 1]
        return ("<assembled>", line)


def assemble(name: str, defines: tuple[str, ...] = (), root: Path | None = None,
             header: tuple[str, ...] = (GLSL_VERSION,)) -> AssembledSource:
    """Return the ``header`` (``#version``, and the precision statements of GLSL ES), the
    defines and the program ``name`` with includes resolved under ``root`` (default:
    pyshade's shaders/)."""
    root = root or shader_root()

    def label(path: Path) -> str:
        return str(path.relative_to(root)) if path.is_relative_to(root) else str(path)

    def find(relative: str, including: Path | None) -> Path:
        path = root / relative
        if not path.is_file():
            where = f" (included from {label(including)})" if including else ""
            if Path(relative).is_absolute():  # root / an absolute path is that path
                raise ShaderCompileError(f"GLSL file {relative!r} does not exist{where}")
            raise ShaderCompileError(f"GLSL file {relative!r} not found under {root}{where}")
        return path

    return paste_includes(find(name, None), find, label, header, defines)


def paste_includes(first: Path, find: Callable[[str, Path], Path], label: Callable[[Path], str],
                   header: Sequence[str], defines: Sequence[str]) -> AssembledSource:
    """``header``, ``#define`` lines, then ``first`` with every ``#include "name"`` replaced
    by the file ``find(name, including_file)`` gives; each line remembers its file
    (``label``) and line, so compile errors name the original file."""
    lines: list[str] = list(header)
    origins: list[tuple[str, int]] = [("<version>", i) for i in range(1, len(header) + 1)]
    for index, define in enumerate(defines, start=1):
        lines.append(f"#define {define}")
        origins.append(("<defines>", index))
    # A file is pasted once when its first paste was unconditional. A first paste inside
    # an #if/#ifdef block (a feature's include) may be dropped by the preprocessor, so a
    # later include pastes it again; its include guard keeps a second copy inert.
    unconditional: set[Path] = set()

    def visit(path: Path, stack: tuple[Path, ...], depth: int) -> None:
        if path in stack:
            chain = " -> ".join(label(p) for p in (*stack, path))
            raise ShaderCompileError(f"GLSL include cycle: {chain}")
        if path in unconditional:
            return
        if depth == 0:
            unconditional.add(path)
        text = path.read_text().splitlines()
        guard = _include_guard(text)
        open_blocks = 0
        for number, line in enumerate(text, start=1):
            match = _INCLUDE.match(line)
            if match:
                visit(find(match.group(1), path), (*stack, path), depth + open_blocks)
                continue
            lines.append(line)
            origins.append((label(path), number))
            directive = line.strip()
            if directive.startswith("#if") and number != guard:
                open_blocks += 1
            elif directive.startswith("#endif") and open_blocks:
                open_blocks -= 1

    visit(first, (), 0)
    return AssembledSource("\n".join(lines) + "\n", tuple(origins))


def _include_guard(lines: list[str]) -> int | None:
    """The line number of a file's include guard (#ifndef X then #define X), if any."""
    directives = [(i, line.split()) for i, line in enumerate(lines, start=1)
                  if line.strip().startswith("#")]
    if len(directives) >= 2:
        (i, first), (_, second) = directives[0], directives[1]
        if first[:1] == ["#ifndef"] and second[:1] == ["#define"] and first[1:2] == second[1:2]:
            return i
    return None


def map_compile_log(log: str, source: AssembledSource) -> str:
    """Rewrite a driver's compile log so each line number names the original file."""
    out = []
    for raw in log.splitlines():
        mesa = _MESA_LINE.match(raw)
        nvidia = _NVIDIA_LINE.match(raw)
        if mesa:
            file, line = source.origin(int(mesa.group(2)))
            out.append(f"{file}:{line}:{mesa.group(3)}: {mesa.group(4)}")
        elif nvidia:
            file, line = source.origin(int(nvidia.group(2)))
            out.append(f"{file}:{line}: {nvidia.group(3)}")
        elif raw.strip():
            out.append(raw.strip())
    return "\n".join(out)


# The lights the shaders loop over: ambient-type lights are merged into one term first.
LightType = Literal["directional", "point", "spot"]
_PROGRAMS = {"phong": "phong_shading", "gouraud": "gouraud_shading", "flat": "flat_shading",
             "wireframe": "wireframe"}
STAGES = (("vert", "vertex_shader"), ("geom", "geometry_shader"), ("frag", "fragment_shader"))


@dataclass(frozen=True)
class ShaderFeatures:
    """What a variant is compiled for; hashable, so it keys the program cache.

    ``light_types`` lists the scene's directional, point and spot lights in upload
    order: the variant sums exactly those, each light's type a compile-time constant.
    ``uber`` selects the one program that has every feature behind uniforms instead.
    """

    shading: Shading = "phong"
    lit_edges: bool = False
    light_types: tuple[LightType, ...] = ("directional",)
    attenuation: bool = True
    specular_model: SpecularModel = "blinn"
    infinite_viewer: bool = False
    two_sided: bool = False
    gated_specular: bool = True
    fresnel: bool = False
    gl21: bool = False
    separate_specular: bool = False
    # (light index, PCF kernel, point light's six-face map) per shadow map
    shadows: tuple[tuple[int, int, bool], ...] = ()
    reflection: bool = False
    reflect_fresnel: bool = False
    mirror: bool = False  # a planar mirror: mixes in the reflection pass's pixel
    clip_plane: bool = False  # drawn in a mirror's reflection pass: clipped by its plane
    texture: bool = False
    texture_mirrored_repeat: bool = False
    textured_specular: bool = False
    vertex_colors: bool = False  # the mesh has RGBA per vertex (in_color)
    # ... and they multiply part of rho_s (Material.vertex_color_specular: glTF metals)
    vertex_colored_specular: bool = False
    alpha_mode: AlphaMode = "opaque"
    unlit: bool = False
    emission_texture: bool = False
    specular_texture: bool = False
    opacity_texture: bool = False
    surface_outputs: bool = False
    # The data outputs drawn besides colour, in attachment order (pyshade.render.readback's
    # OutputPlan.data); empty with surface_outputs: the three raw planes tests read.
    outputs: tuple[str, ...] = ()
    uber: bool = False
    shadow_pass: bool = False  # the depth-only program of the shadow maps

    @classmethod
    def uber_program(cls, surface_outputs: bool = False) -> ShaderFeatures:
        """The uber variant: everything behind uniforms (one per output layout)."""
        return cls(light_types=(), uber=True, surface_outputs=surface_outputs)

    def with_outputs(self, outputs: tuple[str, ...]) -> ShaderFeatures:
        """This variant drawing the data outputs ``outputs`` (in attachment order)."""
        return replace(self, surface_outputs=bool(outputs), outputs=outputs)

    @property
    def num_lights(self) -> int:
        return UBER_MAX_LIGHTS if self.uber else max(len(self.light_types), 1)

    @property
    def uv(self) -> bool:
        """Whether some map samples texture coordinates (the mesh needs them)."""
        return (self.texture or self.emission_texture or self.specular_texture
                or self.opacity_texture)

    @property
    def program(self) -> str:
        """The program in shaders/programs/ this variant is built from."""
        if self.shadow_pass:
            return "shadow_depth"
        if self.uber:
            return "uber"
        if self.gl21:
            return "gl21_gouraud"
        if self.shading == "wireframe" and self.lit_edges:
            return _PROGRAMS["phong"]  # drawn in polygon-line mode
        return _PROGRAMS[self.shading]

    def defines(self) -> tuple[str, ...]:
        """The ``#define`` lines this variant is compiled with (pyshade.variant.switch_table)."""
        return variant_defines(self)


@lru_cache(maxsize=256)
def variant_sources(features: ShaderFeatures,
                    root: Path | None = None) -> dict[str, AssembledSource]:
    """The stages of a variant: {"vertex_shader": ..., ["geometry_shader": ...,] ...}."""
    root = root or shader_root()
    defines = features.defines()
    sources = {}
    for suffix, stage in STAGES:
        relative = f"programs/{features.program}.{suffix}"
        if (root / relative).is_file():
            sources[stage] = assemble(relative, defines, root)
    return sources


def compile_program(ctx: moderngl.Context, stages: dict[str, AssembledSource]) -> moderngl.Program:
    """Compile and link, raising :class:`ShaderCompileError` with original file lines."""
    try:
        texts = {stage: source.text for stage, source in stages.items()}
        return ctx.program(**texts)  # type: ignore[arg-type]
    except moderngl.Error as exc:
        message = str(exc)
        failed = [stage for stage in stages if stage in message]
        source = stages[failed[0]] if failed else next(iter(stages.values()))
        mapped = map_compile_log(message, source)
        raise ShaderCompileError(f"GLSL compile/link failed:\n{mapped}") from None
