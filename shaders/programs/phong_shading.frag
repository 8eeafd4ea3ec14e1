/*
Phong shading, fragment stage: the lighting equation once per fragment with the
interpolated normal, re-normalised (illumination() divides by |m| itself).
With PYSHADE_SURFACE_OUTPUTS it also writes the exact inputs it lit with, so tests can
evaluate the NumPy twin on them: world position (w = object id + 1) and the interpolated
normal before re-normalisation.
*/
#include "lighting/light.glsl"
#include "lighting/material.glsl"
#include "lighting/view_vector.glsl"
#include "lighting/illumination.glsl"
#include "lighting/uniform_blocks.glsl"
#include "lighting/textured.glsl"

in vec3 v_position;
in vec3 v_normal;
#ifdef PYSHADE_WITH_TEXTURE
in vec2 v_uv;
uniform sampler2D u_texture;
uniform vec2 u_texture_scale;
#endif

uniform float u_alpha;
uniform int u_object_id;

layout(location = 0) out vec4 out_color;
#ifdef PYSHADE_SURFACE_OUTPUTS
layout(location = 1) out vec4 out_position;
layout(location = 2) out vec4 out_normal;
layout(location = 3) out vec4 out_uv;
#endif

void main() {
    vec3 v = view_vector(v_position, u_eye, u_view_direction);
    Material material = u_material;
    vec2 uv = vec2(0.0);
#ifdef PYSHADE_WITH_TEXTURE
    uv = v_uv;
    vec3 texel = sample_texture(u_texture, v_uv, u_texture_scale,
                                PYSHADE_WITH_TEXTURE_MIRROR).rgb;
    material.ambient *= texel;
    material.diffuse *= texel;
    if (PYSHADE_WITH_TEXTURED_SPECULAR) material.specular *= texel;
#endif
    vec3 color = illumination(v_position, v_normal, v, material, u_global_ambient, u_lights);
    out_color = vec4(color, u_alpha);
#ifdef PYSHADE_SURFACE_OUTPUTS
    out_position = vec4(v_position, float(u_object_id + 1));
    out_normal = vec4(v_normal, float(gl_PrimitiveID));
    out_uv = vec4(uv, 0.0, 0.0);
#endif
}
