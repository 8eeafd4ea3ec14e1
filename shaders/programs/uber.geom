/*
The uber program, geometry stage: runs for every shading model; lights the face for
flat shading, passes the vertices through otherwise.
*/
#include "interface/features.glsl"
#include "interface/light.glsl"
#include "interface/material.glsl"
#include "lighting/view_vector.glsl"
#include "lighting/illumination.glsl"
#include "math/face_normal.glsl"
#include "interface/shading_models.glsl"
#include "texture/textured.glsl"
#include "texture/textured_illumination.glsl"
#include "lighting/vertex_colored.glsl"
#include "interface/uniform_blocks.glsl"
#include "raster/surely_culled.glsl"

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

in vec3 v_position[];
in vec3 v_normal[];
in vec3 v_color[];
in vec3 v_specular[];
in vec2 v_uv[];
in vec4 v_vertex_color[];

uniform float u_winding_sign;
// Faces GL will cull after this stage are dropped here, unlit and unemitted (0: the
// renderer does not cull the object; else the winding it culls).
uniform float u_cull_winding;
uniform vec2 u_viewport_half;

out vec3 g_position;
out vec3 g_normal;
out vec3 g_color;
out vec3 g_specular;
out vec2 g_uv;
out vec4 g_vertex_color;
flat out vec4 g_face_vertex_color;  // flat shading: the mean of the face's corners
flat out vec3 g_face_color;
flat out vec3 g_face_specular;

void main() {
    if (surely_culled(gl_in[0].gl_Position, gl_in[1].gl_Position, gl_in[2].gl_Position,
                      u_cull_winding, u_viewport_half)) return;
    vec3 face_color = vec3(0.0);
    vec3 face_specular = vec3(0.0);
    vec4 face_vertex_color = (v_vertex_color[0] + v_vertex_color[1] + v_vertex_color[2]) / 3.0;
    if (u_shading == SHADING_FLAT) {
        vec3 m = face_normal(v_position[0], v_position[1], v_position[2], u_winding_sign);
        vec3 face_centre = (v_position[0] + v_position[1] + v_position[2]) / 3.0;
        vec3 v = view_vector(face_centre, u_eye, u_view_direction);
        Material material = vertex_colored(u_material, face_vertex_color.rgb);
        if (u_with_uv) {
            textured_illumination(face_centre, m, v, material, u_global_ambient, u_lights,
                                  face_color, face_specular);
        } else {
            face_color = illumination(face_centre, m, v, material, u_global_ambient,
                                      u_lights);
        }
    }
    for (int i = 0; i < 3; ++i) {
        gl_Position = gl_in[i].gl_Position;
        gl_ClipDistance[0] = gl_in[i].gl_ClipDistance[0];
        gl_PrimitiveID = gl_PrimitiveIDIn;
        g_position = v_position[i];
        g_normal = v_normal[i];
        g_color = v_color[i];
        g_specular = v_specular[i];
        g_uv = v_uv[i];
        g_vertex_color = v_vertex_color[i];
        g_face_vertex_color = face_vertex_color;
        g_face_color = face_color;
        g_face_specular = face_specular;
        EmitVertex();
    }
    EndPrimitive();
}
