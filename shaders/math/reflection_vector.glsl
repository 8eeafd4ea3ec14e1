/*
reflection_vector: the direction of perfect reflection of s about m, r = -s + 2 m dot(s, m) / |m|^2,
computed with the unit normal (r = -s + 2 m' dot(s, m'), m' = m / |m|) so a huge or tiny
m neither overflows nor underflows. A zero normal has no reflection direction and gives the
zero vector. Twin: pyshade.reference.lighting.reflection_vector.
*/
#ifndef PYSHADE_REFLECTION_VECTOR
#define PYSHADE_REFLECTION_VECTOR

#include "math/safe_normalize.glsl"

vec3 reflection_vector(vec3 s, vec3 m) {
    vec3 unit_m = safe_normalize(m);
    if (unit_m == vec3(0.0)) return vec3(0.0);
    return -s + 2.0 * unit_m * dot(s, unit_m);
}

#endif
