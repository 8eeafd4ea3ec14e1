/*
phong: Phong's specular factor with the reflection vector, max(dot(r, v) / (|r| |v|), 0)^f,
r = reflection_vector(s, m). s toward the light, m the normal, v toward the eye, f the
exponent.
Twin: pyshade.reference.lighting.phong.
*/
#ifndef PYSHADE_PHONG
#define PYSHADE_PHONG

#include "math/reflection_vector.glsl"
#include "math/safe_cosine.glsl"
#include "math/safe_pow.glsl"

float phong(vec3 s, vec3 m, vec3 v, float f) {
    return safe_pow(max(safe_cosine(reflection_vector(s, m), v), 0.0), f);
}

#endif
