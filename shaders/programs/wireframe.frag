/*
Wireframe, fragment stage: the edge colour.
*/
in vec3 v_position;
in vec3 v_normal;

uniform vec3 u_edge_color;
uniform int u_object_id;

layout(location = 0) out vec4 out_color;
#ifdef PYSHADE_SURFACE_OUTPUTS
layout(location = 1) out vec4 out_position;
layout(location = 2) out vec4 out_normal;
layout(location = 3) out vec4 out_uv;
#endif

void main() {
    out_color = vec4(u_edge_color, 1.0);  // edges ignore alpha modes: drawn opaque
#ifdef PYSHADE_SURFACE_OUTPUTS
    out_position = vec4(v_position, float(u_object_id + 1));
    out_normal = vec4(v_normal, float(gl_PrimitiveID));
    out_uv = vec4(0.0, 0.0, 1.0, 0.0);  // z: visibility (no shadows here)
#endif
}
