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

out vec3 v_barycentric;

void main() {
    v_barycentric = in_barycentric;
    gl_Position = u_view_projection * (u_model * vec4(in_position, 1.0));
}
