/*
The uber program, fragment stage: Phong lights here; flat and Gouraud write their
colours; unlit wireframe edges their edge colour.
*/
#include "lighting/features.glsl"
#include "lighting/light.glsl"
#include "lighting/material.glsl"
#include "lighting/view_vector.glsl"
#include "lighting/illumination.glsl"
#include "lighting/shading_models.glsl"
#include "lighting/textured.glsl"
#include "lighting/uniform_blocks.glsl"

in vec3 g_position;
in vec3 g_normal;
in vec3 g_color;
in vec3 g_specular;
in vec2 g_uv;
flat in vec3 g_face_color;
flat in vec3 g_face_specular;

uniform sampler2D u_texture;
uniform vec2 u_texture_scale;

uniform vec3 u_edge_color;
uniform float u_alpha;
uniform int u_object_id;
uniform int u_shading;

layout(location = 0) out vec4 out_color;
#ifdef PYSHADE_SURFACE_OUTPUTS
layout(location = 1) out vec4 out_position;
layout(location = 2) out vec4 out_normal;
layout(location = 3) out vec4 out_uv;
#endif

void main() {
    vec3 color = u_edge_color;
    vec3 texel = vec3(1.0);
    if (u_with_texture) {
        texel = sample_texture(u_texture, g_uv, u_texture_scale,
                               PYSHADE_WITH_TEXTURE_MIRROR).rgb;
    }
    if (u_shading == SHADING_PHONG) {
        vec3 v = view_vector(g_position, u_eye, u_view_direction);
        Material material = u_material;
        if (u_with_texture) {
            material.ambient *= texel;
            material.diffuse *= texel;
            if (PYSHADE_WITH_TEXTURED_SPECULAR) material.specular *= texel;
        }
        color = illumination(g_position, g_normal, v, material, u_global_ambient, u_lights);
    } else if (u_shading == SHADING_GOURAUD) {
        color = u_with_texture ? u_material.emission + texel * g_color + g_specular : g_color;
    } else if (u_shading == SHADING_FLAT) {
        color = u_with_texture ? u_material.emission + texel * g_face_color + g_face_specular
                               : g_face_color;
    }
    out_color = vec4(color, u_alpha);
#ifdef PYSHADE_SURFACE_OUTPUTS
    out_position = vec4(g_position, float(u_object_id + 1));
    out_normal = vec4(g_normal, float(gl_PrimitiveID));
    out_uv = vec4(u_with_texture ? g_uv : vec2(0.0), 1.0, 0.0);
#endif
}
