/*
Flat shading, fragment stage: writes the face's colour.
*/
flat in vec3 g_color;
#ifdef PYSHADE_SURFACE_OUTPUTS
flat in vec3 g_normal;
in vec3 g_position;
#endif

uniform float u_alpha;
uniform int u_object_id;

layout(location = 0) out vec4 out_color;
#ifdef PYSHADE_SURFACE_OUTPUTS
layout(location = 1) out vec4 out_position;
layout(location = 2) out vec4 out_normal;
#endif

void main() {
    out_color = vec4(g_color, u_alpha);
#ifdef PYSHADE_SURFACE_OUTPUTS
    out_position = vec4(g_position, float(u_object_id + 1));
    out_normal = vec4(g_normal, float(gl_PrimitiveID));
#endif
}
