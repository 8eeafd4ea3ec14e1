/*
halfway: Blinn's halfway vector h = s / |s| + v / |v| (not normalised; only its direction
is used). Where s and v point in opposite directions h vanishes, and within float32
rounding of that its direction is noise: |h| below HALFWAY_EPSILON (s and v within
1e-4 radians of opposite) gives the zero vector, so Blinn's factor is 0 there.
Twin: pyshade.reference.lighting.halfway.
*/
#ifndef PYSHADE_HALFWAY
#define PYSHADE_HALFWAY

#include "math/safe_normalize.glsl"

#define HALFWAY_EPSILON 1e-4

vec3 halfway(vec3 s, vec3 v) {
    vec3 h = safe_normalize(s) + safe_normalize(v);
    if (length(h) < HALFWAY_EPSILON) return vec3(0.0);
    return h;
}

#endif
