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
#include "lighting/uniform_blocks.glsl"

in vec3 g_position;
in vec3 g_normal;
in vec3 g_color;
flat in vec3 g_face_color;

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
    if (u_shading == SHADING_PHONG) {
        vec3 v = view_vector(g_position, u_eye, u_view_direction);
        color = illumination(g_position, g_normal, v, u_material, u_global_ambient, u_lights);
    } else if (u_shading == SHADING_GOURAUD) {
        color = g_color;
    } else if (u_shading == SHADING_FLAT) {
        color = g_face_color;
    }
    out_color = vec4(color, u_alpha);
#ifdef PYSHADE_SURFACE_OUTPUTS
    out_position = vec4(g_position, float(u_object_id + 1));
    out_normal = vec4(g_normal, float(gl_PrimitiveID));
    out_uv = vec4(0.0);
#endif
}
