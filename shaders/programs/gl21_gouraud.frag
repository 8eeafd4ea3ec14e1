/*
OpenGL 2.1 fixed-function lighting, fragment stage: the front or back colour by
winding (interpolated, or the provoking vertex's with GL_FLAT); with
PYSHADE_WITH_TEXTURE the texture environment GL_MODULATE, primary times the texel
(OpenGL 2.1, table 3.22; GL_SEPARATE_SPECULAR_COLOR keeps the specular sum out of it);
then GL's colour sum (primary + secondary), clamped as a fixed-point framebuffer would.
*/
#include "interface/features.glsl"
#include "texture/sample_texture.glsl"
#include "lighting/gl21_color_interpolation.glsl"
PYSHADE_GL21_COLOR in vec3 v_front_primary;
PYSHADE_GL21_COLOR in vec3 v_front_secondary;
PYSHADE_GL21_COLOR in vec3 v_back_primary;
PYSHADE_GL21_COLOR in vec3 v_back_secondary;
in vec3 v_position;
in vec3 v_normal;

uniform float u_alpha;
uniform int u_object_id;
#ifdef PYSHADE_WITH_TEXTURE
in vec2 v_uv;
uniform sampler2D u_texture;
uniform vec2 u_texture_scale;
#endif

layout(location = 0) out vec4 out_color;
#ifdef PYSHADE_SURFACE_OUTPUTS
#include "outputs/surface_albedo.glsl"
#include "outputs/surface_outputs.glsl"
#endif

void main() {
    vec3 primary = gl_FrontFacing ? v_front_primary : v_back_primary;
    vec3 secondary = gl_FrontFacing ? v_front_secondary : v_back_secondary;
    vec2 uv = vec2(0.0);
#ifdef PYSHADE_WITH_TEXTURE
    uv = v_uv;
    primary *= sample_texture(u_texture, v_uv, u_texture_scale,
                              PYSHADE_WITH_MIRRORED_REPEAT).rgb;
#endif
    out_color = vec4(clamp(primary + secondary, 0.0, 1.0), u_alpha);
#ifdef PYSHADE_SURFACE_OUTPUTS
    vec3 texel = vec3(1.0);
#ifdef PYSHADE_WITH_TEXTURE
    texel = sample_texture(u_texture, v_uv, u_texture_scale, PYSHADE_WITH_MIRRORED_REPEAT).rgb;
#endif
    // Compatibility mode's material has no vertex colours: rho_d times the texel.
    surface_outputs(v_position, v_normal, u_object_id, uv, 1.0,
                    surface_albedo(u_material.diffuse, vec3(1.0), texel));
#endif
}
