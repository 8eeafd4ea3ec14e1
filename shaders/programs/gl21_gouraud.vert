/*
OpenGL 2.1 fixed-function lighting (compatibility mode), vertex stage: the spec's
equation per vertex in world space (equal to GL's eye space up to the rigid view
transform), colours clamped to [0, 1] per vertex as GL does before interpolation.
With PYSHADE_SEPARATE_SPECULAR the specular sum travels as GL's secondary colour;
with PYSHADE_WITH_TWO_SIDED a back colour is lit with -n too, chosen by winding.
With PYSHADE_WITH_TEXTURE the texture coordinates pass through (GL_MODULATE, fragment).
With PYSHADE_GL21_FLAT (glShadeModel(GL_FLAT)) the colours are flat varyings: the
triangle's provoking (last) vertex's lit colours, lit with that vertex's own normal.
*/
#include "interface/features.glsl"
#include "interface/light.glsl"
#include "interface/material.glsl"
#include "lighting/view_vector.glsl"
#include "lighting/gl21_light_sum.glsl"
#include "interface/uniform_blocks.glsl"
#include "lighting/gl21_color_interpolation.glsl"

in vec3 in_position;
in vec3 in_normal;

uniform mat4 u_model;
uniform mat3 u_normal_matrix;
uniform mat4 u_view_projection;

PYSHADE_GL21_COLOR out vec3 v_front_primary;
PYSHADE_GL21_COLOR out vec3 v_front_secondary;
PYSHADE_GL21_COLOR out vec3 v_back_primary;
PYSHADE_GL21_COLOR out vec3 v_back_secondary;
out vec3 v_position;
out vec3 v_normal;
#ifdef PYSHADE_WITH_TEXTURE
in vec2 in_uv;
out vec2 v_uv;
#endif

void lit(vec3 n, out vec3 primary, out vec3 secondary) {
    vec3 e = view_vector(v_position, u_eye, u_view_direction);
    gl21_light_sum(v_position, n, e, u_material, u_global_ambient, u_lights, primary, secondary);
#ifdef PYSHADE_SEPARATE_SPECULAR
    primary = clamp(primary, 0.0, 1.0);
    secondary = clamp(secondary, 0.0, 1.0);
#else
    primary = clamp(primary + secondary, 0.0, 1.0);
    secondary = vec3(0.0);
#endif
}

void main() {
    vec4 world = u_model * vec4(in_position, 1.0);
    v_position = world.xyz;
    v_normal = u_normal_matrix * in_normal;
    lit(v_normal, v_front_primary, v_front_secondary);
    if (PYSHADE_WITH_TWO_SIDED) {
        lit(-v_normal, v_back_primary, v_back_secondary);
    } else {
        v_back_primary = v_front_primary;
        v_back_secondary = v_front_secondary;
    }
#ifdef PYSHADE_WITH_TEXTURE
    v_uv = in_uv;
#endif
    gl_Position = u_view_projection * world;
}
