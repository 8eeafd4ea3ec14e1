/*
Wireframe, vertex stage: edges in one colour, no lighting. Drawn in polygon-line mode
after a depth-only fill of the same mesh, so hidden edges fail the depth test.
*/
#include "interface/features.glsl"

in vec3 in_position;
in vec3 in_normal;

uniform mat4 u_model;
uniform mat3 u_normal_matrix;
uniform mat4 u_view_projection;
#ifdef PYSHADE_WITH_CLIP_PLANE
// In a mirror's reflection pass: what the reflection put in front of the mirror is cut
// away (GL_CLIP_DISTANCE0 enabled), kept where dot(u_clip_plane, world) >= 0.
uniform vec4 u_clip_plane;
#endif

out vec3 v_position;
out vec3 v_normal;

void main() {
    vec4 world = u_model * vec4(in_position, 1.0);
    v_position = world.xyz;
    v_normal = u_normal_matrix * in_normal;
#ifdef PYSHADE_WITH_CLIP_PLANE
    gl_ClipDistance[0] = dot(u_clip_plane, world);
#endif
    gl_Position = u_view_projection * world;
}
