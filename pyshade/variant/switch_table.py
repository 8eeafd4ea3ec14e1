"""The switch table: every choice a shader variant is built with, written once.

Each row of :data:`SWITCHES` turns one choice of a
:class:`~pyshade.variant.source.ShaderFeatures` into the ``#define`` lines of a specialised
variant, the uber program's uniforms for one object and the ``--explain`` report's
``label=value`` (the row kinds are in :mod:`pyshade.variant.switch_kinds`). The rows are in the
order the defines are written: that order is part of each variant's source text.

``shaders/interface/features.glsl`` turns each define or uniform into the one name the
shading code reads; ``tests/variant/test_switch_table.py`` checks the two agree. Adding a
switch: a ShaderFeatures field, a row here, its name in features.glsl (docs/variants.md).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from ..scene import MAX_SHADOW_LIGHTS
from .output_layout import DATA_OUTPUTS
from .switch_kinds import Choice, Flag, FlagGroup, Switch, Toggle, Uniforms, glsl_bool

if TYPE_CHECKING:
    from .source import ShaderFeatures

LIGHT_TYPE_IDS = {"directional": 0, "point": 1, "spot": 2}  # interface/light.glsl
SHADING_IDS = {"wireframe": 0, "flat": 1, "gouraud": 2, "phong": 3}  # shading_models.glsl
ALPHA_MODE_IDS = {"opaque": 0, "mask": 1, "blend": 2}  # texture/alpha_test.glsl
UBER_MAX_LIGHTS = 8


@dataclass(frozen=True, kw_only=True)
class ShadingSwitch(Switch):
    """The shading model: a program of its own when specialised, ``u_shading`` in the
    uber program. Lit wireframe edges are the Phong program drawn in line mode."""

    def uniforms(self, f: ShaderFeatures, lights: int) -> Uniforms:
        shading = "phong" if f.shading == "wireframe" and f.lit_edges else f.shading
        return (("u_shading", SHADING_IDS[shading]),)

    def shown(self, f: ShaderFeatures) -> str:
        return f"{f.shading} lit_edges=True" if f.lit_edges else f.shading


@dataclass(frozen=True, kw_only=True)
class LightListSwitch(Switch):
    """The lights summed: specialised, their count and each one's type as constants
    (``PYSHADE_LIGHT_TYPE(j, light)``); uber, room for UBER_MAX_LIGHTS and a count."""

    def defines(self, f: ShaderFeatures) -> tuple[str, ...]:
        # A scene lit only by ambient light still has one (dark) light slot.
        types = [LIGHT_TYPE_IDS[t] for t in f.light_types] or [0]
        listed = ", ".join(str(t) for t in types)
        return (f"PYSHADE_NUM_LIGHTS {len(types)}",
                f"PYSHADE_LIGHT_TYPE(j, light) int[{len(types)}]({listed})[j]")

    def uber_defines(self, f: ShaderFeatures) -> tuple[str, ...]:
        return ("PYSHADE_UBER", f"PYSHADE_NUM_LIGHTS {UBER_MAX_LIGHTS}")

    def uniforms(self, f: ShaderFeatures, lights: int) -> Uniforms:
        return (("u_light_count", lights),)

    def shown(self, f: ShaderFeatures) -> str:
        return f"[{', '.join(f.light_types) or 'none (one dark slot)'}]"


@dataclass(frozen=True, kw_only=True)
class ShadowSwitch(Switch):
    """The shadow maps: per map k its light, PCF kernel and whether it holds six faces,
    as constants (specialised) or arrays padded to MAX_SHADOW_LIGHTS (uber)."""

    def defines(self, f: ShaderFeatures) -> tuple[str, ...]:
        if not f.shadows:
            return ()
        listed = ", ".join(str(light) for light, _, _ in f.shadows)
        defines = [f"PYSHADE_NUM_SHADOWS {len(f.shadows)}",
                   f"PYSHADE_SHADOW_LIGHTS int[{len(f.shadows)}]({listed})"]
        for k, (_, kernel, cube) in enumerate(f.shadows):
            defines += [f"PYSHADE_SHADOW_PCF_{k} {kernel}",
                        f"PYSHADE_SHADOW_CUBE_{k} {glsl_bool(cube)}"]
        return tuple(defines)

    def uniforms(self, f: ShaderFeatures, lights: int) -> Uniforms:
        padded = (*f.shadows, *[(0, 1, False)] * MAX_SHADOW_LIGHTS)[:MAX_SHADOW_LIGHTS]
        return (("u_shadow_count", len(f.shadows)),
                ("u_shadow_light", tuple(light for light, _, _ in padded)),
                ("u_shadow_pcf", tuple(kernel for _, kernel, _ in padded)),
                ("u_shadow_cube", tuple(cube for _, _, cube in padded)))

    def shown(self, f: ShaderFeatures) -> str:
        return str([light for light, _, _ in f.shadows])


@dataclass(frozen=True, kw_only=True)
class OutputPlanSwitch(Switch):
    """The data outputs besides colour (pyshade.render.readback's OutputPlan): an attachment
    location per output, in both programs (a layout, not a branch)."""

    def defines(self, f: ShaderFeatures) -> tuple[str, ...]:
        if not f.outputs:
            return ()
        # The attachments of pyshade.plan.outputs.OutputPlan: colour at 0, then these.
        return ("PYSHADE_OUTPUT_PLAN", *(f"PYSHADE_OUT_{name.upper()} {location}"
                                         for location, name in enumerate(f.outputs, start=1)))

    def uber_defines(self, f: ShaderFeatures) -> tuple[str, ...]:
        return self.defines(f)

    def shown(self, f: ShaderFeatures) -> str:
        return str(list(f.outputs))


_FRAGMENT_STAGES = "programs/phong_shading.frag", "programs/gouraud_shading.frag", \
    "programs/flat_shading.frag"
_VERTEX_STAGES = "programs/phong_shading.vert", "programs/gouraud_shading.vert", \
    "programs/flat_shading.vert", "programs/flat_shading.geom"
_SHADOWS = tuple(f"PYSHADE_SHADOW_{kind}_{k}" for k in range(MAX_SHADOW_LIGHTS)
                 for kind in ("PCF", "CUBE"))

SWITCHES: tuple[Switch, ...] = (
    ShadingSwitch(label="shading", fields=("shading", "lit_edges"), uniform_names=("u_shading",),
                  always_reported=True),
    LightListSwitch(
        label="lights", fields=("light_types",), always_reported=True,
        glsl=("PYSHADE_UBER", "PYSHADE_NUM_LIGHTS", "PYSHADE_LIGHT_TYPE", "PYSHADE_LIGHT_COUNT"),
        uniform_names=("u_light_count",)),
    Toggle(label="attenuation", fields=("attenuation",), define="PYSHADE_WITH_ATTENUATION",
           uniform="u_attenuation"),
    Toggle(label="specular", fields=("specular_model",), define="PYSHADE_WITH_SPECULAR_PHONG",
           uniform="u_specular_phong", on=lambda f: f.specular_model == "phong"),
    Toggle(label="gated_specular", fields=("gated_specular",),
           define="PYSHADE_WITH_UNGATED_SPECULAR", uniform="u_ungated_specular",
           on=lambda f: not f.gated_specular),
    Toggle(label="fresnel", fields=("fresnel",), define="PYSHADE_WITH_FRESNEL",
           uniform="u_fresnel"),
    Toggle(label="two_sided", fields=("two_sided",), define="PYSHADE_WITH_TWO_SIDED",
           uniform="u_two_sided"),
    Toggle(label="viewer", fields=("infinite_viewer",), define="PYSHADE_WITH_INFINITE_VIEWER",
           uniform="u_infinite_viewer",
           show=lambda f: "infinite" if f.infinite_viewer else "local"),
    # The compatibility program's (the uber program refuses gl21 scenes).
    Flag(label="separate_specular", fields=("separate_specular",),
         define="PYSHADE_SEPARATE_SPECULAR", read_in=("programs/gl21_gouraud.vert",)),
    Flag(label="gl21", fields=("gl21",), define="PYSHADE_GL21_FLAT",  # glShadeModel(GL_FLAT)
         on=lambda f: f.gl21 and f.shading == "flat",
         read_in=("lighting/gl21_color_interpolation.glsl",)),
    ShadowSwitch(
        label="shadows", fields=("shadows",),
        glsl=("PYSHADE_NUM_SHADOWS", "PYSHADE_SHADOW_LIGHTS", *_SHADOWS),
        uniform_names=("u_shadow_count", "u_shadow_light", "u_shadow_pcf", "u_shadow_cube"),
        read_in=("shadow/map_visibilities.glsl", "shadow/shadowed_split.glsl",
                 "programs/phong_shading.frag")),
    # Read in features.glsl (PYSHADE_ENVIRONMENT_MAP, PYSHADE_MIRROR_IMAGE).
    Flag(label="reflection", fields=("reflection",), define="PYSHADE_WITH_ENVIRONMENT",
         uniform="u_with_environment"),
    Flag(label="mirror", fields=("mirror",), define="PYSHADE_WITH_MIRROR",
         uniform="u_with_mirror", only_if=lambda f: not f.reflection),
    Toggle(label="reflect_fresnel", fields=("reflect_fresnel",),
           define="PYSHADE_WITH_REFLECT_FRESNEL", uniform="u_reflect_fresnel",
           only_if=lambda f: f.reflection or f.mirror),
    # A mirror's reflection pass; the uber program always clips (at a plane of 0s).
    Flag(label="clip_plane", fields=("clip_plane",), define="PYSHADE_WITH_CLIP_PLANE",
         read_in=(*_VERTEX_STAGES, "programs/wireframe.vert")),
    Flag(label="texture", fields=("texture",), define="PYSHADE_WITH_TEXTURE",
         uniform="u_with_texture", read_in=_FRAGMENT_STAGES),
    Toggle(label="texture_mirrored_repeat", fields=("texture_mirrored_repeat",),
           define="PYSHADE_WITH_MIRRORED_REPEAT", uniform="u_texture_mirrored_repeat",
           only_if=lambda f: f.texture),
    Toggle(label="textured_specular", fields=("textured_specular",),
           define="PYSHADE_WITH_TEXTURED_SPECULAR", uniform="u_textured_specular",
           only_if=lambda f: f.texture),
    # Derived from the maps (ShaderFeatures.uv): not reported on its own.
    Flag(label="uv", define="PYSHADE_WITH_UV", uniform="u_with_uv", on=lambda f: f.uv,
         read_in=_VERTEX_STAGES),
    FlagGroup(label="maps", members=(  # read in features.glsl (PYSHADE_*_MAP)
        Flag(label="emission", fields=("emission_texture",),
             define="PYSHADE_WITH_EMISSION_TEXTURE", uniform="u_with_emission_texture"),
        Flag(label="specular", fields=("specular_texture",),
             define="PYSHADE_WITH_SPECULAR_TEXTURE", uniform="u_with_specular_texture"),
        Flag(label="opacity", fields=("opacity_texture",),
             define="PYSHADE_WITH_OPACITY_TEXTURE", uniform="u_with_opacity_texture"))),
    Flag(label="vertex_colors", fields=("vertex_colors",), define="PYSHADE_WITH_VERTEX_COLOR",
         uniform="u_with_vertex_color", read_in=_VERTEX_STAGES),
    # Read in features.glsl (PYSHADE_VERTEX_COLORED_SPECULAR): where it is named,
    # lighting/vertex_colored.glsl declares u_vertex_color_specular and adds its term.
    Flag(label="vertex_colored_specular", fields=("vertex_colored_specular",),
         define="PYSHADE_WITH_VERTEX_COLORED_SPECULAR",
         uniform="u_with_vertex_colored_specular"),
    Flag(label="unlit", fields=("unlit",), define="PYSHADE_WITH_UNLIT", constant="true",
         uniform="u_unlit"),
    Choice(label="alpha_mode", fields=("alpha_mode",), define="PYSHADE_ALPHA_MODE",
           uniform="u_alpha_mode", ids=ALPHA_MODE_IDS, unwritten="opaque"),
    Flag(label="surface_outputs", fields=("surface_outputs",), define="PYSHADE_SURFACE_OUTPUTS",
         in_uber=True, read_in=(*_FRAGMENT_STAGES, "programs/wireframe.frag")),
    OutputPlanSwitch(
        label="outputs", fields=("outputs",),
        glsl=("PYSHADE_OUTPUT_PLAN", *(f"PYSHADE_OUT_{name.upper()}" for name in DATA_OUTPUTS)),
        read_in=("outputs/surface_outputs.glsl",)),
    # Program choices (ShaderFeatures.program): no GLSL name.
    Switch(label="uber", fields=("uber",)),
    Switch(label="shadow_pass", fields=("shadow_pass",)),
)


def variant_defines(f: ShaderFeatures) -> tuple[str, ...]:
    """The ``#define`` lines of variant ``f``, row by row (the uber program's for uber)."""
    if f.uber:
        return tuple(d for row in SWITCHES for d in row.uber_defines(f))
    return tuple(d for row in SWITCHES for d in row.defines(f))


def uber_uniforms(f: ShaderFeatures, lights: int) -> Uniforms:
    """The uber program's switch uniforms for an object whose variant would be ``f``,
    summing ``lights`` lights."""
    return tuple(u for row in SWITCHES for u in row.uniforms(f, lights))


def report_features(f: ShaderFeatures) -> str:
    """``label=value`` of each row whose value is not the default (shading and lights
    always), in table order."""
    return " ".join(text for row in SWITCHES if (text := row.report(f)) is not None)
