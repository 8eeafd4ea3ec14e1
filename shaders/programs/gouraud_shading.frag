/*
Gouraud shading, fragment stage: the interpolated vertex colour (and, with texture
coordinates, the interpolated second sum); with shadow maps each shadow-casting light's
interpolated diffuse and specular terms added, scaled by its visibility at this fragment
(shadowed_sum). The rest, texels, alpha and unlit colour, is vertex_lit_fragment, shared
with flat_shading.frag, which passes the face's values instead.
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
#include "outputs/vertex_view_depth.glsl"

in vec3 v_color;
// Stand-ins where the stage has no such input: no map (0), no vertex colours (1).
#ifdef PYSHADE_WITH_UV
in vec2 v_uv;
in vec3 v_specular;
#else
const vec2 v_uv = vec2(0.0);
const vec3 v_specular = vec3(0.0);
#endif
#ifdef PYSHADE_WITH_TEXTURE
uniform sampler2D u_texture;
uniform vec2 u_texture_scale;
#endif
#ifdef PYSHADE_WITH_VERTEX_COLOR
in vec4 v_vertex_color;
#else
const vec4 v_vertex_color = vec4(1.0);
#endif
#ifdef PYSHADE_VERTEX_VIEW_DEPTH
in float v_view_depth;  // surface_outputs writes it as the metric depth
const vec3 v_position = vec3(0.0);  // read by no output of this variant
#elif defined(PYSHADE_SURFACE_OUTPUTS) || defined(PYSHADE_NUM_SHADOWS)
in vec3 v_position;
#endif
#ifdef PYSHADE_SURFACE_OUTPUTS
in vec3 v_normal;
#endif
#ifdef PYSHADE_NUM_SHADOWS
in vec3 v_shadowed[PYSHADE_NUM_SHADOWS];
#ifdef PYSHADE_WITH_UV
in vec3 v_shadowed_specular[PYSHADE_NUM_SHADOWS];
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
    vec3 color = v_color;
    vec3 specular = v_specular;
    float shown_visibility = 1.0;
#ifdef PYSHADE_NUM_SHADOWS
    vec4 visibility = map_visibilities(v_position);
    shown_visibility = visibility[0];
    color = shadowed_sum(v_color, v_shadowed, visibility);
#ifdef PYSHADE_WITH_UV
    specular = shadowed_sum(v_specular, v_shadowed_specular, visibility);
#endif
#endif
    vec4 texel = vec4(1.0);
#ifdef PYSHADE_WITH_TEXTURE
    texel = sample_texture(u_texture, v_uv, u_texture_scale, PYSHADE_WITH_MIRRORED_REPEAT);
#endif
    out_color = vertex_lit_fragment(u_material, color, specular, texel, v_vertex_color,
                                    v_uv, u_alpha, u_alpha_cutoff);
#ifdef PYSHADE_SURFACE_OUTPUTS
    surface_outputs(v_position, v_normal, u_object_id, v_uv, shown_visibility,
                    surface_albedo(u_material.diffuse, v_vertex_color.rgb, texel.rgb));
#endif
}
