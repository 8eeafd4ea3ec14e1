/*
shadowed_sum: base + sum_k s[k] direct[k], shadowed_split's parts put back together with
the visibility s[k] of each shadow map k at the fragment (map_visibilities).
Twin: pyshade.reference.lighting.shadowed_sum.
*/
#ifndef PYSHADE_SHADOWED_SUM
#define PYSHADE_SHADOWED_SUM

#include "interface/features.glsl"

vec3 shadowed_sum(vec3 base, vec3 direct[PYSHADE_NUM_SHADOWS], vec4 s) {
    vec3 color = base;
    for (int k = 0; k < PYSHADE_NUM_SHADOWS; ++k) color += s[k] * direct[k];
    return color;
}

#endif
