/*
Gouraud shading, vertex stage: the lighting equation once per vertex with the vertex
normal; the fragment stage interpolates the colour (perspective-correct). With shadow
maps the shadow-casting lights' diffuse and specular terms travel apart (shadowed_split),
for the fragment stage to scale by their visibility there. Where metric depth is the only
use of the world position per fragment (vertex_view_depth.glsl), the depth itself is the
varying: one float interpolated instead of three.
*/
#include "interface/features.glsl"
#include "interface/light.glsl"
#include "interface/material.glsl"
#include "lighting/view_vector.glsl"
#ifdef PYSHADE_NUM_SHADOWS
#include "shadow/shadowed_split.glsl"
#endif
#include "lighting/illumination.glsl"
#include "interface/uniform_blocks.glsl"
#include "texture/textured.glsl"
#include "texture/textured_illumination.glsl"
#include "lighting/vertex_colored.glsl"
#include "outputs/view_depth.glsl"
#include "outputs/vertex_view_depth.glsl"

in vec3 in_position;
in vec3 in_normal;

uniform mat4 u_model;
uniform mat3 u_normal_matrix;
uniform mat4 u_view_projection;
#ifdef PYSHADE_WITH_CLIP_PLANE
// In a mirror's reflection pass: what the reflection put in front of the mirror is cut
// away (GL_CLIP_DISTANCE0 enabled), kept where dot(u_clip_plane, world) >= 0.
uniform vec4 u_clip_plane;
#endif

out vec3 v_color;
#ifdef PYSHADE_WITH_VERTEX_COLOR
in vec4 in_color;
out vec4 v_vertex_color;  // for the fragment's alpha (and unlit colour)
#endif
#ifdef PYSHADE_WITH_UV
in vec2 in_uv;
out vec2 v_uv;
out vec3 v_specular;
#endif
// Only surface outputs (and shadow lookups, the position) need these per fragment: every
// varying costs llvmpipe a plane equation per triangle and an interpolation per fragment.
#ifdef PYSHADE_VERTEX_VIEW_DEPTH
out float v_view_depth;
#elif defined(PYSHADE_SURFACE_OUTPUTS) || defined(PYSHADE_NUM_SHADOWS)
out vec3 v_position;
#endif
#ifdef PYSHADE_SURFACE_OUTPUTS
out vec3 v_normal;
#endif
#ifdef PYSHADE_NUM_SHADOWS
out vec3 v_shadowed[PYSHADE_NUM_SHADOWS];
#ifdef PYSHADE_WITH_UV
out vec3 v_shadowed_specular[PYSHADE_NUM_SHADOWS];
#endif
#endif

void main() {
    vec4 world = u_model * vec4(in_position, 1.0);
    vec3 normal = u_normal_matrix * in_normal;
    vec3 v = view_vector(world.xyz, u_eye, u_view_direction);
    Material material = u_material;
#ifdef PYSHADE_WITH_VERTEX_COLOR
    material = vertex_colored(material, in_color.rgb);  // per vertex, before the equation
    v_vertex_color = in_color;
#endif
#if defined(PYSHADE_WITH_UV) && defined(PYSHADE_NUM_SHADOWS)
    // Two sums for the texel, each split for the shadows.
    shadowed_split(world.xyz, normal, v, modulated_part(material), u_global_ambient,
                   u_lights, v_color, v_shadowed);
    shadowed_split(world.xyz, normal, v, unmodulated_part(material), u_global_ambient,
                   u_lights, v_specular, v_shadowed_specular);
    v_uv = in_uv;
#elif defined(PYSHADE_WITH_UV)
    // Two sums, so the texel can modulate ambient and diffuse per fragment (and a
    // specular map the specular sum).
    textured_illumination(world.xyz, normal, v, material, u_global_ambient, u_lights, v_color,
                          v_specular);
    v_uv = in_uv;
#elif defined(PYSHADE_NUM_SHADOWS)
    shadowed_split(world.xyz, normal, v, material, u_global_ambient, u_lights, v_color,
                   v_shadowed);
#else
    v_color = illumination(world.xyz, normal, v, material, u_global_ambient, u_lights);
#endif
#ifdef PYSHADE_VERTEX_VIEW_DEPTH
    v_view_depth = view_depth(world.xyz, u_eye, -u_view_direction);
#elif defined(PYSHADE_SURFACE_OUTPUTS) || defined(PYSHADE_NUM_SHADOWS)
    v_position = world.xyz;
#endif
#ifdef PYSHADE_SURFACE_OUTPUTS
    v_normal = normal;
#endif
#ifdef PYSHADE_WITH_CLIP_PLANE
    gl_ClipDistance[0] = dot(u_clip_plane, world);
#endif
    gl_Position = u_view_projection * world;
}
