/*
reflection_weight: how much of a mirror-like reflection a surface shows: reflectivity, or
with PYSHADE_WITH_REFLECT_FRESNEL Schlick's reflectivity + (1 - reflectivity)(1 - cos(m, v))^5
(the normal m standing for the halfway vector: the mirror direction is the one seen).
Twin: pyshade.reference.environment.reflection_weight.
*/
#ifndef PYSHADE_REFLECTION_WEIGHT
#define PYSHADE_REFLECTION_WEIGHT

#include "lighting/schlick_fresnel.glsl"

#ifndef PYSHADE_WITH_REFLECT_FRESNEL
#define PYSHADE_WITH_REFLECT_FRESNEL false
#endif

float reflection_weight(vec3 v, vec3 m, float reflectivity) {
    if (PYSHADE_WITH_REFLECT_FRESNEL) return schlick_fresnel(vec3(reflectivity), m, v).x;
    return reflectivity;
}

#endif
