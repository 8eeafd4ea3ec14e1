/*
safe_cosine: cos(angle between a and b) = dot(a, b) / (|a| |b|), clamped to [-1, 1].
Neither vector needs to be unit length, and any magnitude works (safe_normalize scales
first). A zero vector has no direction: the cosine is 0. The clamp keeps float32
rounding (|cos| = 1.0000001) out of pow(). Twin: pyshade.reference.lighting.safe_cosine.
*/
#ifndef PYSHADE_SAFE_COSINE
#define PYSHADE_SAFE_COSINE

#include "math/safe_normalize.glsl"

float safe_cosine(vec3 a, vec3 b) {
    return clamp(dot(safe_normalize(a), safe_normalize(b)), -1.0, 1.0);
}

#endif
