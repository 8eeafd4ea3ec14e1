/*
Flat shading, vertex stage: world position only; the geometry stage lights each face.
*/
#include "interface/features.glsl"

in vec3 in_position;
in vec3 in_normal;  // unused: flat shading takes the true face normal, not a vertex's

uniform mat4 u_model;
uniform mat4 u_view_projection;
#ifdef PYSHADE_WITH_CLIP_PLANE
// In a mirror's reflection pass: what the reflection put in front of the mirror is cut
// away (GL_CLIP_DISTANCE0 enabled), kept where dot(u_clip_plane, world) >= 0.
uniform vec4 u_clip_plane;
#endif

out vec3 v_position;
#ifdef PYSHADE_WITH_UV
in vec2 in_uv;
out vec2 v_uv;
#endif
#ifdef PYSHADE_WITH_VERTEX_COLOR
in vec4 in_color;
out vec4 v_vertex_color;  // the geometry stage takes the face's mean
#endif

void main() {
    vec4 world = u_model * vec4(in_position, 1.0);
    v_position = world.xyz;
#ifdef PYSHADE_WITH_UV
    v_uv = in_uv;
#endif
#ifdef PYSHADE_WITH_VERTEX_COLOR
    v_vertex_color = in_color;
#endif
#ifdef PYSHADE_WITH_CLIP_PLANE
    gl_ClipDistance[0] = dot(u_clip_plane, world);
#endif
    gl_Position = u_view_projection * world;
}
