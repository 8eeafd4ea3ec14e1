/*
Flat shading, fragment stage: writes the face's colour; with shadow maps adds each
shadow-casting light's diffuse and specular terms of the face scaled by its visibility at
this fragment.
*/
#include "interface/features.glsl"
#include "interface/light.glsl"
#include "interface/material.glsl"
#ifdef PYSHADE_NUM_SHADOWS
#include "shadow/map_visibilities.glsl"
#include "shadow/shadowed_sum.glsl"
#endif
#include "interface/uniform_blocks.glsl"
#include "texture/textured.glsl"
#include "lighting/surface_material.glsl"
#include "texture/textured_sums.glsl"
#include "texture/material_maps.glsl"
#include "texture/surface_alpha.glsl"
#include "texture/alpha_test.glsl"
#include "lighting/unlit_color.glsl"

flat in vec3 g_color;
#ifdef PYSHADE_WITH_UV
in vec2 g_uv;
flat in vec3 g_specular;
#endif
#ifdef PYSHADE_WITH_TEXTURE
uniform sampler2D u_texture;
uniform vec2 u_texture_scale;
#endif
#ifdef PYSHADE_WITH_VERTEX_COLOR
flat in vec4 g_vertex_color;
#endif
#if defined(PYSHADE_SURFACE_OUTPUTS) || defined(PYSHADE_NUM_SHADOWS)
flat in vec3 g_normal;
in vec3 g_position;
#endif
#ifdef PYSHADE_NUM_SHADOWS
flat in vec3 g_shadowed[PYSHADE_NUM_SHADOWS];
#ifdef PYSHADE_WITH_UV
flat in vec3 g_shadowed_specular[PYSHADE_NUM_SHADOWS];
#endif
#endif

uniform float u_alpha;         // the material's opacity
uniform float u_alpha_cutoff;  // alpha mode "mask": fragments below it are discarded
uniform int u_object_id;

layout(location = 0) out vec4 out_color;
#ifdef PYSHADE_SURFACE_OUTPUTS
#include "outputs/surface_albedo.glsl"
#include "outputs/surface_outputs.glsl"
#endif

void main() {
    vec2 uv = vec2(0.0);
    vec3 color = g_color;
    float shown_visibility = 1.0;
#ifdef PYSHADE_NUM_SHADOWS
    vec4 visibility = map_visibilities(g_position);
    shown_visibility = visibility[0];
    color = shadowed_sum(g_color, g_shadowed, visibility);
#endif
    vec4 vertex_color = vec4(1.0);
#ifdef PYSHADE_WITH_VERTEX_COLOR
    vertex_color = g_vertex_color;
#endif
    vec4 texel = vec4(1.0);
#ifdef PYSHADE_WITH_TEXTURE
    texel = sample_texture(u_texture, g_uv, u_texture_scale, PYSHADE_WITH_MIRRORED_REPEAT);
#endif
#ifdef PYSHADE_WITH_UV
    uv = g_uv;
    vec3 specular = g_specular;
#ifdef PYSHADE_NUM_SHADOWS
    specular = shadowed_sum(g_specular, g_shadowed_specular, visibility);
#endif
    color = textured_sums(u_material.emission, emission_map(uv), texel.rgb, color,
                          specular_map(uv), specular);
#endif
    float alpha = surface_alpha(u_alpha, texel.a, opacity_map(uv), vertex_color.a);
    if (!alpha_test(alpha, PYSHADE_ALPHA_MODE, u_alpha_cutoff)) discard;
    if (PYSHADE_WITH_UNLIT) {
        // Colour only: the face's vertex colour and the fragment's texel.
        color = unlit_color(surface_material(u_material, vertex_color.rgb, texel.rgb,
                                             emission_map(uv), specular_map(uv)));
    }
    out_color = vec4(color, PYSHADE_ALPHA_MODE == ALPHA_BLEND ? alpha : 1.0);
#ifdef PYSHADE_SURFACE_OUTPUTS
    surface_outputs(g_position, g_normal, u_object_id, uv, shown_visibility,
                    surface_albedo(u_material.diffuse, vertex_color.rgb, texel.rgb));
#endif
}
