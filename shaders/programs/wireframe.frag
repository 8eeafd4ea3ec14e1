/*
Wireframe, fragment stage: the edge colour.
*/
#include "interface/features.glsl"

in vec3 v_position;
in vec3 v_normal;

uniform vec3 u_edge_color;
uniform int u_object_id;

layout(location = 0) out vec4 out_color;
#ifdef PYSHADE_SURFACE_OUTPUTS
#include "outputs/surface_albedo.glsl"
#include "outputs/surface_outputs.glsl"
#endif

void main() {
    out_color = vec4(u_edge_color, 1.0);  // edges ignore alpha modes: drawn opaque
#ifdef PYSHADE_SURFACE_OUTPUTS
    // An edge's base colour is its colour: edges are drawn unlit.
    surface_outputs(v_position, v_normal, u_object_id, vec2(0.0), 1.0, u_edge_color);
#endif
}
