/*
shadowed_sum: base + sum_k s_k direct[k], shadowed_split's parts put back together at
world point p with each shadow map's visibility s_k there (light_visibility); first is
s_0, the first shadow-casting light's, for the surface outputs. Specialised variants only
(PYSHADE_SHADOW_CUBE_k and PYSHADE_SHADOW_PCF_k are constants). Twin: the sum in
pyshade.reference.lighting.shadowed_split's docstring, evaluated by the reference image.
*/
#ifndef PYSHADE_SHADOWED_SUM
#define PYSHADE_SHADOWED_SUM

#include "lighting/shadow_lookup.glsl"

vec3 shadowed_sum(vec3 base, vec3 direct[PYSHADE_NUM_SHADOWS], vec3 p, out float first) {
    first = light_visibility(u_shadow_map_0, 0, PYSHADE_SHADOW_CUBE_0, PYSHADE_SHADOW_PCF_0, p);
    vec3 color = base + first * direct[0];
#if PYSHADE_NUM_SHADOWS > 1
    color += light_visibility(u_shadow_map_1, 1, PYSHADE_SHADOW_CUBE_1, PYSHADE_SHADOW_PCF_1,
                              p) * direct[1];
#endif
#if PYSHADE_NUM_SHADOWS > 2
    color += light_visibility(u_shadow_map_2, 2, PYSHADE_SHADOW_CUBE_2, PYSHADE_SHADOW_PCF_2,
                              p) * direct[2];
#endif
#if PYSHADE_NUM_SHADOWS > 3
    color += light_visibility(u_shadow_map_3, 3, PYSHADE_SHADOW_CUBE_3, PYSHADE_SHADOW_PCF_3,
                              p) * direct[3];
#endif
    return color;
}

#endif
