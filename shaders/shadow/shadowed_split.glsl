/*
shadowed_split: the lighting equation in parts, for the shading models that light per
vertex or per face while shadows fall per fragment (as three.js's Lambert material keeps
vertex lighting and a per-fragment shadow mask): base, all of illumination() but the
shadow-casting lights' diffuse and specular terms, and direct[k], those terms of shadow
map k's light (PYSHADE_SHADOW_LIGHTS[k]), so that with visibilities s_k
    illumination = base + sum_k s_k direct[k].
Each part is illumination() with the visibilities set to 0 or 1; the twin makes the same
calls (pyshade.reference.lighting.shadowed_split).
*/
#ifndef PYSHADE_SHADOWED_SPLIT
#define PYSHADE_SHADOWED_SPLIT

#include "interface/features.glsl"
#include "shadow/light_visibilities.glsl"
#include "lighting/illumination.glsl"

void shadowed_split(vec3 P, vec3 m, vec3 v, Material material, vec3 global_ambient,
                    Light lights[PYSHADE_NUM_LIGHTS], out vec3 base,
                    out vec3 direct[PYSHADE_NUM_SHADOWS]) {
    for (int j = 0; j < PYSHADE_NUM_LIGHTS; ++j) pyshade_visibility[j] = 1.0;
    for (int k = 0; k < PYSHADE_NUM_SHADOWS; ++k) {
        pyshade_visibility[PYSHADE_SHADOW_LIGHTS[k]] = 0.0;
    }
    base = illumination(P, m, v, material, global_ambient, lights);
    for (int k = 0; k < PYSHADE_NUM_SHADOWS; ++k) {
        pyshade_visibility[PYSHADE_SHADOW_LIGHTS[k]] = 1.0;
        direct[k] = illumination(P, m, v, material, global_ambient, lights) - base;
        pyshade_visibility[PYSHADE_SHADOW_LIGHTS[k]] = 0.0;
    }
}

#endif
