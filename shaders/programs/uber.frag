/*
The uber program, fragment stage: Phong lights here, with its shadow maps, environment
reflection or planar mirror as the uniforms say; flat and Gouraud write their colours;
unlit wireframe edges their edge colour.
*/
#include "interface/features.glsl"
#include "interface/light.glsl"
#include "interface/material.glsl"
#include "lighting/view_vector.glsl"
#include "shadow/light_visibilities_at.glsl"
#include "reflection/reflected_illumination.glsl"
#include "interface/shading_models.glsl"
#include "texture/textured.glsl"
#include "lighting/surface_material.glsl"
#include "texture/textured_sums.glsl"
#include "texture/material_maps.glsl"
#include "texture/surface_alpha.glsl"
#include "texture/alpha_test.glsl"
#include "lighting/unlit_color.glsl"
#include "interface/uniform_blocks.glsl"

in vec3 g_position;
in vec3 g_normal;
in vec3 g_color;
in vec3 g_specular;
in vec2 g_uv;
in vec4 g_vertex_color;
flat in vec4 g_face_vertex_color;
flat in vec3 g_face_color;
flat in vec3 g_face_specular;

uniform sampler2D u_texture;
uniform vec2 u_texture_scale;

uniform vec3 u_edge_color;
uniform float u_alpha;         // the material's opacity
uniform float u_alpha_cutoff;  // alpha mode "mask": fragments below it are discarded
uniform int u_object_id;

layout(location = 0) out vec4 out_color;
#ifdef PYSHADE_SURFACE_OUTPUTS
#include "outputs/surface_albedo.glsl"
#include "outputs/surface_outputs.glsl"
#endif

void main() {
    float shown_visibility = 1.0;
    vec3 color = u_edge_color;
    // Exactly 1 without vertex colours (an interpolated constant 1 may come out 1 - ulp,
    // which moves an alpha of 0.5 across an 8-bit blend unit's rounding).
    vec4 vertex_color = vec4(1.0);
    if (u_with_vertex_color) {
        vertex_color = u_shading == SHADING_FLAT ? g_face_vertex_color : g_vertex_color;
    }
    vec2 uv = u_with_uv ? g_uv : vec2(0.0);
    vec4 texel = vec4(1.0);
    if (u_with_texture) {
        texel = sample_texture(u_texture, g_uv, u_texture_scale, PYSHADE_WITH_MIRRORED_REPEAT);
    }
    float alpha = surface_alpha(u_alpha, texel.a, opacity_map(uv), vertex_color.a);
    if (!alpha_test(alpha, PYSHADE_ALPHA_MODE, u_alpha_cutoff)) discard;
    if (u_unlit && u_shading != SHADING_WIREFRAME) {
        color = unlit_color(surface_material(u_material, vertex_color.rgb, texel.rgb,
                                             emission_map(uv), specular_map(uv)));
    } else if (u_shading == SHADING_PHONG) {
        vec3 v = view_vector(g_position, u_eye, u_view_direction);
        // The vertex colour first, then the texel (GL_MODULATE), then the further maps.
        Material material = surface_material(u_material, vertex_color.rgb, texel.rgb,
                                             emission_map(uv), specular_map(uv));
        shown_visibility = light_visibilities_at(g_position);
        color = reflected_illumination(g_position, g_normal, v, material, u_global_ambient,
                                       u_lights);
    } else if (u_shading == SHADING_GOURAUD) {
        color = u_with_uv ? textured_sums(u_material.emission, emission_map(uv), texel.rgb,
                                          g_color, specular_map(uv), g_specular)
                          : g_color;
    } else if (u_shading == SHADING_FLAT) {
        color = u_with_uv ? textured_sums(u_material.emission, emission_map(uv), texel.rgb,
                                          g_face_color, specular_map(uv), g_face_specular)
                          : g_face_color;
    }
    out_color = vec4(color, PYSHADE_ALPHA_MODE == ALPHA_BLEND ? alpha : 1.0);
#ifdef PYSHADE_SURFACE_OUTPUTS
    // Unlit wireframe edges' base colour is their colour; surfaces', surface_albedo.
    vec3 albedo = u_shading == SHADING_WIREFRAME
        ? u_edge_color : surface_albedo(u_material.diffuse, vertex_color.rgb, texel.rgb);
    surface_outputs(g_position, g_normal, u_object_id, uv, shown_visibility, albedo);
#endif
}
