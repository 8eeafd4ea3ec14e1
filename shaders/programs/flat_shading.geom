/*
Flat shading, geometry stage: the lighting equation once per face, at the face's
centroid, with the true face normal m = cross(p1 - p0, p2 - p0) (counter-clockwise
front), flipped when the model matrix mirrors (u_winding_sign = sign(det)). Vertex colours: the
face takes the mean of its three corners' RGBA (colour and alpha constant over the face).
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
#include "raster/surely_culled.glsl"

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

in vec3 v_position[];

uniform float u_winding_sign;
// Faces GL will cull after this stage are dropped before they are lit (pyshade.plan.culling:
// 0 when the renderer does not cull the object, else the winding it culls).
uniform float u_cull_winding;
uniform vec2 u_viewport_half;

flat out vec3 g_color;
#ifdef PYSHADE_WITH_UV
in vec2 v_uv[];
out vec2 g_uv;
flat out vec3 g_specular;
#endif
#ifdef PYSHADE_WITH_VERTEX_COLOR
in vec4 v_vertex_color[];
flat out vec4 g_vertex_color;
#endif
#if defined(PYSHADE_SURFACE_OUTPUTS) || defined(PYSHADE_NUM_SHADOWS)
// Only surface outputs and shadow lookups need these per fragment: every varying costs
// interpolation.
flat out vec3 g_normal;
out vec3 g_position;
#endif
#ifdef PYSHADE_NUM_SHADOWS
// The shadow-casting lights' diffuse and specular terms of the face, scaled per fragment.
flat out vec3 g_shadowed[PYSHADE_NUM_SHADOWS];
#ifdef PYSHADE_WITH_UV
flat out vec3 g_shadowed_specular[PYSHADE_NUM_SHADOWS];
#endif
#endif

void main() {
    if (surely_culled(gl_in[0].gl_Position, gl_in[1].gl_Position, gl_in[2].gl_Position,
                      u_cull_winding, u_viewport_half)) return;
    vec3 m = face_normal(v_position[0], v_position[1], v_position[2], u_winding_sign);
    vec3 face_centre = (v_position[0] + v_position[1] + v_position[2]) / 3.0;
    vec3 v = view_vector(face_centre, u_eye, u_view_direction);
    Material material = u_material;
#ifdef PYSHADE_WITH_VERTEX_COLOR
    vec4 face_vertex_color = (v_vertex_color[0] + v_vertex_color[1] + v_vertex_color[2]) / 3.0;
    material = vertex_colored(material, face_vertex_color.rgb);
#endif
#if defined(PYSHADE_WITH_UV) && defined(PYSHADE_NUM_SHADOWS)
    vec3 color;
    vec3 specular;
    vec3 shadowed[PYSHADE_NUM_SHADOWS];
    vec3 shadowed_specular[PYSHADE_NUM_SHADOWS];
    shadowed_split(face_centre, m, v, modulated_part(material), u_global_ambient, u_lights,
                   color, shadowed);
    shadowed_split(face_centre, m, v, unmodulated_part(material), u_global_ambient,
                   u_lights, specular, shadowed_specular);
#elif defined(PYSHADE_WITH_UV)
    vec3 color;
    vec3 specular;
    textured_illumination(face_centre, m, v, material, u_global_ambient, u_lights, color,
                          specular);
#elif defined(PYSHADE_NUM_SHADOWS)
    vec3 color;
    vec3 shadowed[PYSHADE_NUM_SHADOWS];
    shadowed_split(face_centre, m, v, material, u_global_ambient, u_lights, color, shadowed);
#else
    vec3 color = illumination(face_centre, m, v, material, u_global_ambient, u_lights);
#endif
    for (int i = 0; i < 3; ++i) {
        gl_Position = gl_in[i].gl_Position;
#ifdef PYSHADE_WITH_CLIP_PLANE
        gl_ClipDistance[0] = gl_in[i].gl_ClipDistance[0];
#endif
        gl_PrimitiveID = gl_PrimitiveIDIn;
        g_color = color;
#ifdef PYSHADE_WITH_UV
        g_uv = v_uv[i];
        g_specular = specular;
#endif
#ifdef PYSHADE_WITH_VERTEX_COLOR
        g_vertex_color = face_vertex_color;
#endif
#if defined(PYSHADE_SURFACE_OUTPUTS) || defined(PYSHADE_NUM_SHADOWS)
        g_normal = m;
        g_position = v_position[i];
#endif
#ifdef PYSHADE_NUM_SHADOWS
        g_shadowed = shadowed;
#ifdef PYSHADE_WITH_UV
        g_shadowed_specular = shadowed_specular;
#endif
#endif
        EmitVertex();
    }
    EndPrimitive();
}
