/*
The uber program, vertex stage: every pyshade shading model and lighting option in one
program, chosen per draw with uniforms (u_shading, and features.glsl's switches), for
comparison with the specialised variants. Gouraud lights here; the others pass through.
*/
#include "interface/features.glsl"
#include "interface/light.glsl"
#include "interface/material.glsl"
#include "lighting/view_vector.glsl"
#include "lighting/illumination.glsl"
#include "interface/shading_models.glsl"
#include "texture/textured.glsl"
#include "texture/textured_illumination.glsl"
#include "lighting/vertex_colored.glsl"
#include "interface/uniform_blocks.glsl"

in vec3 in_position;
in vec3 in_normal;
in vec2 in_uv;  // (0, 0) for untextured meshes, which bind no texture coordinates
in vec4 in_color;  // read only with u_with_vertex_color (unbound: GL's (0, 0, 0, 1))

uniform mat4 u_model;
uniform mat3 u_normal_matrix;
uniform mat4 u_view_projection;
uniform vec4 u_clip_plane;  // a mirror's reflection pass (GL_CLIP_DISTANCE0 on only there)

out vec3 v_position;
out vec3 v_normal;
out vec3 v_color;
out vec3 v_specular;
out vec2 v_uv;
out vec4 v_vertex_color;

void main() {
    vec4 world = u_model * vec4(in_position, 1.0);
    v_position = world.xyz;
    v_normal = u_normal_matrix * in_normal;
    v_color = vec3(0.0);
    v_specular = vec3(0.0);
    v_uv = in_uv;
    v_vertex_color = u_with_vertex_color ? in_color : vec4(1.0);
    if (u_shading == SHADING_GOURAUD) {
        vec3 v = view_vector(v_position, u_eye, u_view_direction);
        Material material = vertex_colored(u_material, v_vertex_color.rgb);
        if (u_with_uv) {
            textured_illumination(v_position, v_normal, v, material, u_global_ambient, u_lights,
                                  v_color, v_specular);
        } else {
            v_color = illumination(v_position, v_normal, v, material, u_global_ambient,
                                   u_lights);
        }
    }
    gl_ClipDistance[0] = dot(u_clip_plane, world);
    gl_Position = u_view_projection * world;
}
