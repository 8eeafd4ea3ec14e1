/*
Gouraud shading, fragment stage: writes the interpolated vertex colour; with shadow maps
adds each shadow-casting light's interpolated diffuse and specular terms scaled by its
visibility at this fragment.
*/
#include "lighting/light.glsl"
#include "lighting/material.glsl"
#ifdef PYSHADE_NUM_SHADOWS
#include "lighting/map_visibilities.glsl"
#include "lighting/shadowed_sum.glsl"
#endif
#include "lighting/uniform_blocks.glsl"
#include "lighting/textured.glsl"

in vec3 v_color;
#ifdef PYSHADE_WITH_TEXTURE
in vec2 v_uv;
in vec3 v_specular;
uniform sampler2D u_texture;
uniform vec2 u_texture_scale;
#endif
#if defined(PYSHADE_SURFACE_OUTPUTS) || defined(PYSHADE_NUM_SHADOWS)
in vec3 v_position;
#endif
#ifdef PYSHADE_SURFACE_OUTPUTS
in vec3 v_normal;
#endif
#ifdef PYSHADE_NUM_SHADOWS
in vec3 v_shadowed[PYSHADE_NUM_SHADOWS];
#ifdef PYSHADE_WITH_TEXTURE
in vec3 v_shadowed_specular[PYSHADE_NUM_SHADOWS];
#endif
#endif

uniform float u_alpha;
uniform int u_object_id;

layout(location = 0) out vec4 out_color;
#ifdef PYSHADE_SURFACE_OUTPUTS
#include "outputs/surface_outputs.glsl"
#endif

void main() {
    vec2 uv = vec2(0.0);
    vec3 color = v_color;
    float shown_visibility = 1.0;
#ifdef PYSHADE_NUM_SHADOWS
    vec4 visibility = map_visibilities(v_position);
    shown_visibility = visibility[0];
    color = shadowed_sum(v_color, v_shadowed, visibility);
#endif
#ifdef PYSHADE_WITH_TEXTURE
    uv = v_uv;
    vec3 texel = sample_texture(u_texture, v_uv, u_texture_scale,
                                PYSHADE_WITH_TEXTURE_MIRROR).rgb;
    vec3 specular = v_specular;
#ifdef PYSHADE_NUM_SHADOWS
    specular = shadowed_sum(v_specular, v_shadowed_specular, visibility);
#endif
    out_color = vec4(u_material.emission + texel * color + specular, u_alpha);
#else
    out_color = vec4(color, u_alpha);
#endif
#ifdef PYSHADE_SURFACE_OUTPUTS
    surface_outputs(v_position, v_normal, u_object_id, uv, shown_visibility);
#endif
}
