"""What a variant is, seen from outside the compiler: the uber program's run-time switches
for one object and the ``explain()`` report of a variant."""

from __future__ import annotations

from dataclasses import dataclass

import moderngl

from .scene import MAX_SHADOW_LIGHTS
from .shaders import ALPHA_MODE_IDS, SHADING_IDS, ShaderFeatures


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
        f = self.features
        sizes = ", ".join(f"{stage.split('_')[0]} {size / 1024:.1f} KiB"
                          for stage, size in self.source_bytes.items())
        where = "from the in-process cache" if self.cached else \
            f"compiled now in {1000 * self.compile_seconds:.0f} ms"
        lights = ", ".join(f.light_types) or "none (one dark slot)"
        maps = [name for name, on in (("emission", f.emission_texture),
                                      ("specular", f.specular_texture),
                                      ("opacity", f.opacity_texture)) if on]
        return [
            f"{self.object_name}: program {self.program} ({sizes}), {where}",
            f"  features: shading={f.shading} lights=[{lights}] attenuation={f.attenuation} "
            f"specular={f.specular_model} fresnel={f.fresnel} two_sided={f.two_sided} "
            f"viewer={'infinite' if f.infinite_viewer else 'local'} "
            f"gated_specular={f.gated_specular} gl21={f.gl21} "
            f"surface_outputs={f.surface_outputs} texture={f.texture} "
            f"shadows={[light for light, _, _ in f.shadows]} reflection={f.reflection} "
            f"mirror={f.mirror} clip_plane={f.clip_plane} vertex_colors={f.vertex_colors} "
            f"alpha_mode={f.alpha_mode} unlit={f.unlit} maps={maps}",
            "  defines: " + "; ".join(self.defines),
        ]


def set_uniform(program: moderngl.Program, name: str, value: object) -> None:
    # The GLSL compiler drops unused uniforms (u_view_direction for a local viewer, ...).
    member = program.get(name, None)
    if not isinstance(member, moderngl.Uniform):
        return
    if isinstance(value, bytes):
        member.write(value)
    else:
        member.value = value



def set_switches(program: moderngl.Program, features: ShaderFeatures, lights: int) -> None:
    """The uber program's run-time choices for one object: features.glsl's switches."""
    shading = "phong" if features.shading == "wireframe" and features.lit_edges \
        else features.shading
    set_uniform(program, "u_shading", SHADING_IDS[shading])
    set_uniform(program, "u_light_count", lights)
    set_uniform(program, "u_attenuation", features.attenuation)
    set_uniform(program, "u_specular_phong", features.specular_model == "phong")
    set_uniform(program, "u_ungated_specular", not features.gated_specular)
    set_uniform(program, "u_fresnel", features.fresnel)
    set_uniform(program, "u_two_sided", features.two_sided)
    set_uniform(program, "u_infinite_viewer", features.infinite_viewer)
    set_uniform(program, "u_with_texture", features.texture)
    set_uniform(program, "u_texture_mirror", features.texture_mirror)
    set_uniform(program, "u_textured_specular", features.textured_specular)
    set_uniform(program, "u_shadow_count", len(features.shadows))
    padded = (*features.shadows, *[(0, 1, False)] * MAX_SHADOW_LIGHTS)[:MAX_SHADOW_LIGHTS]
    for name, column in (("u_shadow_light", 0), ("u_shadow_pcf", 1), ("u_shadow_cube", 2)):
        set_uniform(program, name, tuple(entry[column] for entry in padded))
    set_uniform(program, "u_with_vertex_color", features.vertex_colors)
    set_uniform(program, "u_with_uv", features.uv)
    set_uniform(program, "u_with_emission_texture", features.emission_texture)
    set_uniform(program, "u_with_specular_texture", features.specular_texture)
    set_uniform(program, "u_with_opacity_texture", features.opacity_texture)
    set_uniform(program, "u_unlit", features.unlit)
    set_uniform(program, "u_alpha_mode", ALPHA_MODE_IDS[features.alpha_mode])
    set_uniform(program, "u_with_environment", features.reflection)
    set_uniform(program, "u_with_mirror", features.mirror)
    set_uniform(program, "u_reflect_fresnel", features.reflect_fresnel)
