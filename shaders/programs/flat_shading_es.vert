/*
Flat shading for GLSL ES 3.00 (WebGL2), vertex stage: ES has no geometry stage, so the
mesh is drawn with per-face vertices (no vertex is shared between faces) and each
carries its face's three object-space corners. Every corner of a face evaluates the
same expression as flat_shading.geom: the lighting equation at the face's centroid
with the true face normal m = cross(p1 - p0, p2 - p0) (counter-clockwise front),
flipped when the model matrix mirrors (u_winding_sign = sign(det)). The results are
`flat` varyings, so whichever corner is the provoking vertex, the face has that colour;
flat_shading.frag reads them under the geometry stage's names. Vertex colours: each
corner's in_color is the face's mean RGBA (the host averages when it splits the mesh).
*/
#include "interface/features.glsl"
#include "interface/light.glsl"
#include "interface/material.glsl"
#include "lighting/view_vector.glsl"
#ifdef PYSHADE_NUM_SHADOWS
#include "shadow/shadowed_split.glsl"
#endif
#include "lighting/illumination.glsl"
#include "math/face_normal.glsl"
#include "interface/uniform_blocks.glsl"
#include "texture/textured.glsl"
#include "texture/textured_illumination.glsl"
#include "lighting/vertex_colored.glsl"

in vec3 in_position;
in vec3 in_normal;  // unused: flat shading takes the true face normal, not a vertex's
in vec3 in_corner0;  // the face's corners in object space, the same on its three vertices
in vec3 in_corner1;
in vec3 in_corner2;

uniform mat4 u_model;
uniform mat4 u_view_projection;
uniform float u_winding_sign;
#ifdef PYSHADE_WITH_CLIP_PLANE
// In a mirror's reflection pass: what the reflection put in front of the mirror is cut
// away (WebGL2's WEBGL_clip_cull_distance, CLIP_DISTANCE0_WEBGL enabled), kept where
// dot(u_clip_plane, world) >= 0.
uniform vec4 u_clip_plane;
#endif

flat out vec3 g_color;
#ifdef PYSHADE_WITH_UV
in vec2 in_uv;
out vec2 g_uv;
flat out vec3 g_specular;
#endif
#ifdef PYSHADE_WITH_VERTEX_COLOR
in vec4 in_color;
flat out vec4 g_vertex_color;
#endif
#if defined(PYSHADE_SURFACE_OUTPUTS) || defined(PYSHADE_NUM_SHADOWS)
flat out vec3 g_normal;
out vec3 g_position;
#endif
#ifdef PYSHADE_NUM_SHADOWS
flat out vec3 g_shadowed[PYSHADE_NUM_SHADOWS];
#ifdef PYSHADE_WITH_UV
flat out vec3 g_shadowed_specular[PYSHADE_NUM_SHADOWS];
#endif
#endif

void main() {
    vec3 p0 = (u_model * vec4(in_corner0, 1.0)).xyz;
    vec3 p1 = (u_model * vec4(in_corner1, 1.0)).xyz;
    vec3 p2 = (u_model * vec4(in_corner2, 1.0)).xyz;
    vec3 m = face_normal(p0, p1, p2, u_winding_sign);
    vec3 face_centre = (p0 + p1 + p2) / 3.0;
    vec3 v = view_vector(face_centre, u_eye, u_view_direction);
    Material material = u_material;
#ifdef PYSHADE_WITH_VERTEX_COLOR
    material = vertex_colored(material, in_color.rgb);
    g_vertex_color = in_color;
#endif
#if defined(PYSHADE_WITH_UV) && defined(PYSHADE_NUM_SHADOWS)
    shadowed_split(face_centre, m, v, modulated_part(material), u_global_ambient, u_lights,
                   g_color, g_shadowed);
    shadowed_split(face_centre, m, v, unmodulated_part(material), u_global_ambient,
                   u_lights, g_specular, g_shadowed_specular);
#elif defined(PYSHADE_WITH_UV)
    textured_illumination(face_centre, m, v, material, u_global_ambient, u_lights, g_color,
                          g_specular);
#elif defined(PYSHADE_NUM_SHADOWS)
    shadowed_split(face_centre, m, v, material, u_global_ambient, u_lights, g_color,
                   g_shadowed);
#else
    g_color = illumination(face_centre, m, v, material, u_global_ambient, u_lights);
#endif
    vec4 world = u_model * vec4(in_position, 1.0);
#ifdef PYSHADE_WITH_UV
    g_uv = in_uv;
#endif
#if defined(PYSHADE_SURFACE_OUTPUTS) || defined(PYSHADE_NUM_SHADOWS)
    g_normal = m;
    g_position = world.xyz;
#endif
#ifdef PYSHADE_WITH_CLIP_PLANE
    gl_ClipDistance[0] = dot(u_clip_plane, world);
#endif
    gl_Position = u_view_projection * world;
}
