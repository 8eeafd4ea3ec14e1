/*
OpenGL 2.1 fixed-function lighting, fragment stage: the front or back colour by
winding, then GL's colour sum (primary + secondary), clamped as a fixed-point
framebuffer would.
*/
in vec3 v_front_primary;
in vec3 v_front_secondary;
in vec3 v_back_primary;
in vec3 v_back_secondary;
in vec3 v_position;
in vec3 v_normal;

uniform float u_alpha;
uniform int u_object_id;

layout(location = 0) out vec4 out_color;
#ifdef PYSHADE_SURFACE_OUTPUTS
layout(location = 1) out vec4 out_position;
layout(location = 2) out vec4 out_normal;
layout(location = 3) out vec4 out_uv;
#endif

void main() {
    vec3 color = gl_FrontFacing ? v_front_primary + v_front_secondary
                                : v_back_primary + v_back_secondary;
    out_color = vec4(clamp(color, 0.0, 1.0), u_alpha);
#ifdef PYSHADE_SURFACE_OUTPUTS
    out_position = vec4(v_position, float(u_object_id + 1));
    out_normal = vec4(v_normal, float(gl_PrimitiveID));
    out_uv = vec4(0.0, 0.0, 1.0, 0.0);  // z: visibility (no shadows here)
#endif
}
