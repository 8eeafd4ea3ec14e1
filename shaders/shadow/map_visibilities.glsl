/*
map_visibilities: the visibility of each shadow map at world point p (light_visibility),
1 past the maps in use (PYSHADE_SHADOW_COUNT of them). Map k's faces and kernel are
PYSHADE_SHADOW_CUBE_k and PYSHADE_SHADOW_PCF_k: constants in a specialised variant, the
u_shadow_cube[k] and u_shadow_pcf[k] uniforms in the uber program (features.glsl), which
has room for PYSHADE_SHADOW_SLOTS = 4. Sampler arrays take only constant indices in GLSL
3.30, so the maps are four samplers, each named here once. Measured against exact
shadows, not a line twin.
*/
#ifndef PYSHADE_MAP_VISIBILITIES
#define PYSHADE_MAP_VISIBILITIES

#include "interface/features.glsl"
#include "shadow/shadow_lookup.glsl"

vec4 map_visibilities(vec3 p) {
    vec4 s = vec4(1.0);
    if (PYSHADE_SHADOW_COUNT > 0) {
        s[0] = light_visibility(u_shadow_map_0, 0, PYSHADE_SHADOW_CUBE_0, PYSHADE_SHADOW_PCF_0,
                                p);
    }
#if PYSHADE_SHADOW_SLOTS > 1
    if (PYSHADE_SHADOW_COUNT > 1) {
        s[1] = light_visibility(u_shadow_map_1, 1, PYSHADE_SHADOW_CUBE_1, PYSHADE_SHADOW_PCF_1,
                                p);
    }
#endif
#if PYSHADE_SHADOW_SLOTS > 2
    if (PYSHADE_SHADOW_COUNT > 2) {
        s[2] = light_visibility(u_shadow_map_2, 2, PYSHADE_SHADOW_CUBE_2, PYSHADE_SHADOW_PCF_2,
                                p);
    }
#endif
#if PYSHADE_SHADOW_SLOTS > 3
    if (PYSHADE_SHADOW_COUNT > 3) {
        s[3] = light_visibility(u_shadow_map_3, 3, PYSHADE_SHADOW_CUBE_3, PYSHADE_SHADOW_PCF_3,
                                p);
    }
#endif
    return s;
}

#endif
