/*
Phong shading, fragment stage: the lighting equation once per fragment with the
interpolated normal, re-normalised (illumination() divides by |m| itself), with the
material as the fragment's vertex colour and maps make it; alpha as surface_alpha.
With PYSHADE_SURFACE_OUTPUTS it also writes the exact inputs it lit with, so tests can
evaluate the NumPy twin on them: world position (w = object id + 1) and the interpolated
normal before re-normalisation.
*/
#include "interface/features.glsl"
#include "interface/light.glsl"
#include "interface/material.glsl"
#include "lighting/view_vector.glsl"
#ifdef PYSHADE_NUM_SHADOWS
#include "shadow/light_visibilities_at.glsl"
#endif
#include "reflection/reflected_illumination.glsl"
#include "interface/uniform_blocks.glsl"
#include "texture/textured.glsl"
#include "lighting/surface_material.glsl"
#include "texture/material_maps.glsl"
#include "texture/surface_alpha.glsl"
#include "texture/alpha_test.glsl"
#include "lighting/unlit_color.glsl"

in vec3 v_position;
in vec3 v_normal;
#ifdef PYSHADE_WITH_UV
in vec2 v_uv;
#endif
#ifdef PYSHADE_WITH_TEXTURE
uniform sampler2D u_texture;
uniform vec2 u_texture_scale;
#endif
#ifdef PYSHADE_WITH_VERTEX_COLOR
in vec4 v_vertex_color;
#endif

uniform float u_alpha;         // the material's opacity
uniform float u_alpha_cutoff;  // alpha mode "mask": fragments below it are discarded
uniform int u_object_id;

layout(location = 0) out vec4 out_color;
#ifdef PYSHADE_SURFACE_OUTPUTS
#include "outputs/surface_albedo.glsl"
#include "outputs/surface_outputs.glsl"
#endif

void main() {
    vec3 v = view_vector(v_position, u_eye, u_view_direction);
    float shown_visibility = 1.0;
#ifdef PYSHADE_NUM_SHADOWS
    shown_visibility = light_visibilities_at(v_position);
#endif
    vec4 vertex_color = vec4(1.0);
#ifdef PYSHADE_WITH_VERTEX_COLOR
    vertex_color = v_vertex_color;
#endif
    vec2 uv = vec2(0.0);
#ifdef PYSHADE_WITH_UV
    uv = v_uv;
#endif
    vec4 texel = vec4(1.0);
#ifdef PYSHADE_WITH_TEXTURE
    texel = sample_texture(u_texture, v_uv, u_texture_scale, PYSHADE_WITH_MIRRORED_REPEAT);
#endif
    // The vertex colour first, then the texel (GL_MODULATE), then the further maps.
    Material material = surface_material(u_material, vertex_color.rgb, texel.rgb,
                                         emission_map(uv), specular_map(uv));
    float alpha = surface_alpha(u_alpha, texel.a, opacity_map(uv), vertex_color.a);
    if (!alpha_test(alpha, PYSHADE_ALPHA_MODE, u_alpha_cutoff)) discard;
    vec3 color = unlit_color(material);
    if (!PYSHADE_WITH_UNLIT) {
        color = reflected_illumination(v_position, v_normal, v, material, u_global_ambient,
                                       u_lights);
    }
    out_color = vec4(color, PYSHADE_ALPHA_MODE == ALPHA_BLEND ? alpha : 1.0);
#ifdef PYSHADE_SURFACE_OUTPUTS
    surface_outputs(v_position, v_normal, u_object_id, uv, shown_visibility,
                    surface_albedo(u_material.diffuse, vertex_color.rgb, texel.rgb));
#endif
}
