/*
Wireframe for GLSL ES 3.00 (WebGL2), vertex stage: ES has no polygon-line mode, so the
triangles are filled and the fragment stage keeps only the pixels near an edge. The mesh
is drawn with per-face vertices, corner k of each face carrying in_barycentric = e_k
(1,0,0), (0,1,0), (0,0,1); interpolated, its smallest component is zero on an edge.
*/
#include "interface/features.glsl"

in vec3 in_position;
in vec3 in_normal;
in vec3 in_barycentric;

uniform mat4 u_model;
uniform mat4 u_view_projection;
#ifdef PYSHADE_WITH_CLIP_PLANE
// In a mirror's reflection pass: what the reflection put in front of the mirror is cut
// away (WebGL2's WEBGL_clip_cull_distance, CLIP_DISTANCE0_WEBGL enabled), kept where
// dot(u_clip_plane, world) >= 0.
uniform vec4 u_clip_plane;
#endif

out vec3 v_barycentric;

void main() {
    v_barycentric = in_barycentric;
    vec4 world = u_model * vec4(in_position, 1.0);
#ifdef PYSHADE_WITH_CLIP_PLANE
    gl_ClipDistance[0] = dot(u_clip_plane, world);
#endif
    gl_Position = u_view_projection * world;
}
