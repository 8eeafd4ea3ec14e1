/*
light_visibilities_at: light_visibilities.glsl's pyshade_visibility[j] at world point p,
for illumination() to light p with: map k's visibility (map_visibilities) for its light
PYSHADE_SHADOW_LIGHT(k), k below PYSHADE_SHADOW_COUNT, and 1 for every other light.
Returns map 0's visibility (1 without a map in use), the one surface outputs show.
Program glue for the per-fragment lighting of Phong shading (phong_shading.frag with
shadow maps, uber.frag), not a formula: no twin of its own.
*/
#ifndef PYSHADE_LIGHT_VISIBILITIES_AT
#define PYSHADE_LIGHT_VISIBILITIES_AT

#include "interface/features.glsl"
#include "shadow/light_visibilities.glsl"
#include "shadow/map_visibilities.glsl"

float light_visibilities_at(vec3 p) {
    for (int j = 0; j < PYSHADE_NUM_LIGHTS; ++j) pyshade_visibility[j] = 1.0;
    vec4 visibility = map_visibilities(p);
    for (int k = 0; k < PYSHADE_SHADOW_COUNT; ++k) {
        pyshade_visibility[PYSHADE_SHADOW_LIGHT(k)] = visibility[k];
    }
    return visibility[0];
}

#endif
