/*
vertex_lit_fragment: the colour of a fragment of a surface lit per vertex or per face
(Gouraud, flat shading), (rgb, alpha): color is the interpolated or the face's lit colour
and, where some map samples texture coordinates (PYSHADE_WITH_UV), specular the second of
textured.glsl's two sums, both already scaled by the shadow maps (shadowed_sum); with
texture coordinates the two are put back together with the fragment's texels
(textured_sums). alpha as surface_alpha, from the material's opacity, the texel, the
opacity map and the vertex colour; a fragment the alpha test rejects is discarded; an
unlit material shows unlit_color of surface_material, per fragment. The alpha written is
1 unless the alpha mode blends. Fragment stage only.
Twin: pyshade.reference.surface (Surface._summed, the maps, the alpha).
*/
#ifndef PYSHADE_VERTEX_LIT_FRAGMENT
#define PYSHADE_VERTEX_LIT_FRAGMENT

#include "interface/features.glsl"
#include "interface/material.glsl"
#include "lighting/surface_material.glsl"
#include "texture/textured_sums.glsl"
#include "texture/material_maps.glsl"
#include "texture/surface_alpha.glsl"
#include "texture/alpha_test.glsl"
#include "lighting/unlit_color.glsl"

vec4 vertex_lit_fragment(Material material, vec3 color, vec3 specular, vec4 texel,
                         vec4 vertex_color, vec2 uv, float opacity, float alpha_cutoff) {
#ifdef PYSHADE_WITH_UV
    color = textured_sums(material.emission, emission_map(uv), texel.rgb, color,
                          specular_map(uv), specular);
#endif
    float alpha = surface_alpha(opacity, texel.a, opacity_map(uv), vertex_color.a);
    if (!alpha_test(alpha, PYSHADE_ALPHA_MODE, alpha_cutoff)) discard;
    if (PYSHADE_WITH_UNLIT) {
        // Colour only, per fragment: the vertex colour (interpolated or the face's) and the
        // texel.
        color = unlit_color(surface_material(material, vertex_color.rgb, texel.rgb,
                                             emission_map(uv), specular_map(uv)));
    }
    return vec4(color, PYSHADE_ALPHA_MODE == ALPHA_BLEND ? alpha : 1.0);
}

#endif
