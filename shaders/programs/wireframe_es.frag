/*
Wireframe for GLSL ES 3.00 (WebGL2), fragment stage: a pixel is on an edge when some
barycentric coordinate b_k is within half a pixel of 0, measured in pixels as
b_k / fwidth(b_k) < 0.5 (a one-pixel-wide line like GL's polygon-line mode); the rest of
the face is discarded, after it wrote depth in the host's depth-only fill before.
*/
#include "interface/features.glsl"

in vec3 v_barycentric;

uniform vec3 u_edge_color;

layout(location = 0) out vec4 out_color;

void main() {
    vec3 pixels = v_barycentric / max(fwidth(v_barycentric), vec3(1e-6));
    if (min(pixels.x, min(pixels.y, pixels.z)) >= 0.5) discard;
    out_color = vec4(u_edge_color, 1.0);  // edges ignore alpha modes: drawn opaque
}
