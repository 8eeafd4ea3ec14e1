/*
Flat shading, fragment stage: writes the face's colour.
*/
#include "lighting/uniform_blocks.glsl"
#include "lighting/textured.glsl"

flat in vec3 g_color;
#ifdef PYSHADE_WITH_TEXTURE
in vec2 g_uv;
flat in vec3 g_specular;
uniform sampler2D u_texture;
uniform vec2 u_texture_scale;
#endif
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
layout(location = 3) out vec4 out_uv;
#endif

void main() {
    vec2 uv = vec2(0.0);
#ifdef PYSHADE_WITH_TEXTURE
    uv = g_uv;
    vec3 texel = sample_texture(u_texture, g_uv, u_texture_scale,
                                PYSHADE_WITH_TEXTURE_MIRROR).rgb;
    out_color = vec4(u_material.emission + texel * g_color + g_specular, u_alpha);
#else
    out_color = vec4(g_color, u_alpha);
#endif
#ifdef PYSHADE_SURFACE_OUTPUTS
    out_position = vec4(g_position, float(u_object_id + 1));
    out_normal = vec4(g_normal, float(gl_PrimitiveID));
    out_uv = vec4(uv, 1.0, 0.0);  // z: visibility (no shadows here)
#endif
}
