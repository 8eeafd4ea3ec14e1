/*
Gouraud shading, fragment stage: writes the interpolated vertex colour.
*/
in vec3 v_color;
#ifdef PYSHADE_SURFACE_OUTPUTS
in vec3 v_position;
in vec3 v_normal;
#endif

uniform float u_alpha;
uniform int u_object_id;

layout(location = 0) out vec4 out_color;
#ifdef PYSHADE_SURFACE_OUTPUTS
layout(location = 1) out vec4 out_position;
layout(location = 2) out vec4 out_normal;
#endif

void main() {
    out_color = vec4(v_color, u_alpha);
#ifdef PYSHADE_SURFACE_OUTPUTS
    out_position = vec4(v_position, float(u_object_id + 1));
    out_normal = vec4(v_normal, float(gl_PrimitiveID));
#endif
}
