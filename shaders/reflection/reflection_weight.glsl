/*
reflection_weight: how much of a mirror-like reflection a surface shows: reflectivity, or
with PYSHADE_WITH_REFLECT_FRESNEL Schlick's reflectivity + (1 - reflectivity)(1 - cos(m, v))^5
(the normal m standing for the halfway vector: the reflection direction is the one seen).
Seen from behind (dot(v, m) < 0) a surface reflects nothing, as it is lit by nothing but
ambient there, unless PYSHADE_WITH_TWO_SIDED turns its normal toward the eye.
Twin: pyshade.reference.environment.reflection_weight.
*/
#ifndef PYSHADE_REFLECTION_WEIGHT
#define PYSHADE_REFLECTION_WEIGHT

#include "interface/features.glsl"
#include "lighting/schlick_fresnel.glsl"

float reflection_weight(vec3 v, vec3 m, float reflectivity) {
    if (dot(v, m) < 0.0) {
        if (!PYSHADE_WITH_TWO_SIDED) return 0.0;
        m = -m;
    }
    if (PYSHADE_WITH_REFLECT_FRESNEL) return schlick_fresnel(vec3(reflectivity), m, v).x;
    return reflectivity;
}

#endif
