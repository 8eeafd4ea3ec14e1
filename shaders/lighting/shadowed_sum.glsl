/*
shadowed_sum: base + sum_k s[k] direct[k], shadowed_split's parts put back together with
the visibility s[k] of each shadow map k at the fragment (map_visibilities).
Twin: pyshade.reference.lighting.shadowed_sum.
*/
#ifndef PYSHADE_SHADOWED_SUM
#define PYSHADE_SHADOWED_SUM

#include "lighting/shadow_lookup.glsl"

vec3 shadowed_sum(vec3 base, vec3 direct[PYSHADE_NUM_SHADOWS], vec4 s) {
    vec3 color = base;
    for (int k = 0; k < PYSHADE_NUM_SHADOWS; ++k) color += s[k] * direct[k];
    return color;
}

// The visibility of each shadow map at world point p (1 past the maps in use). Specialised
// variants only: PYSHADE_SHADOW_CUBE_k and PYSHADE_SHADOW_PCF_k are constants.
vec4 map_visibilities(vec3 p) {
    vec4 s = vec4(1.0);
    s[0] = light_visibility(u_shadow_map_0, 0, PYSHADE_SHADOW_CUBE_0, PYSHADE_SHADOW_PCF_0, p);
#if PYSHADE_NUM_SHADOWS > 1
    s[1] = light_visibility(u_shadow_map_1, 1, PYSHADE_SHADOW_CUBE_1, PYSHADE_SHADOW_PCF_1, p);
#endif
#if PYSHADE_NUM_SHADOWS > 2
    s[2] = light_visibility(u_shadow_map_2, 2, PYSHADE_SHADOW_CUBE_2, PYSHADE_SHADOW_PCF_2, p);
#endif
#if PYSHADE_NUM_SHADOWS > 3
    s[3] = light_visibility(u_shadow_map_3, 3, PYSHADE_SHADOW_CUBE_3, PYSHADE_SHADOW_PCF_3, p);
#endif
    return s;
}

#endif
