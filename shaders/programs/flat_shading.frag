/*
Flat shading, fragment stage: the face's colour (and, with texture coordinates, its
second sum); with shadow maps each shadow-casting light's diffuse and specular terms of
the face added, scaled by its visibility at this fragment (shadowed_sum). The rest,
texels, alpha and unlit colour, is vertex_lit_fragment, shared with gouraud_shading.frag,
which passes the interpolated values instead.
*/
#include "interface/features.glsl"
#include "interface/light.glsl"
#include "interface/material.glsl"
#ifdef PYSHADE_NUM_SHADOWS
#include "shadow/map_visibilities.glsl"
#include "shadow/shadowed_sum.glsl"
#endif
#include "interface/uniform_blocks.glsl"
#include "texture/sample_texture.glsl"
#include "lighting/vertex_lit_fragment.glsl"

flat in vec3 g_color;
// Stand-ins where the stage has no such input: no map (0), no vertex colours (1).
#ifdef PYSHADE_WITH_UV
in vec2 g_uv;
flat in vec3 g_specular;
#else
const vec2 g_uv = vec2(0.0);
const vec3 g_specular = vec3(0.0);
#endif
#ifdef PYSHADE_WITH_TEXTURE
uniform sampler2D u_texture;
uniform vec2 u_texture_scale;
#endif
#ifdef PYSHADE_WITH_VERTEX_COLOR
flat in vec4 g_vertex_color;
#else
const vec4 g_vertex_color = vec4(1.0);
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
    vec3 color = g_color;
    vec3 specular = g_specular;
    float shown_visibility = 1.0;
#ifdef PYSHADE_NUM_SHADOWS
    vec4 visibility = map_visibilities(g_position);
    shown_visibility = visibility[0];
    color = shadowed_sum(g_color, g_shadowed, visibility);
#ifdef PYSHADE_WITH_UV
    specular = shadowed_sum(g_specular, g_shadowed_specular, visibility);
#endif
#endif
    vec4 texel = vec4(1.0);
#ifdef PYSHADE_WITH_TEXTURE
    texel = sample_texture(u_texture, g_uv, u_texture_scale, PYSHADE_WITH_MIRRORED_REPEAT);
#endif
    out_color = vertex_lit_fragment(u_material, color, specular, texel, g_vertex_color,
                                    g_uv, u_alpha, u_alpha_cutoff);
#ifdef PYSHADE_SURFACE_OUTPUTS
    surface_outputs(g_position, g_normal, u_object_id, g_uv, shown_visibility,
                    surface_albedo(u_material.diffuse, g_vertex_color.rgb, texel.rgb));
#endif
}
