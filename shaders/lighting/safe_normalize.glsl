/*
safe_normalize: a / |a|, and the zero vector for a zero vector.
A zero vector has no direction; returning 0 (instead of GLSL's undefined NaN) lets every
caller treat "no direction" as "no light". Twin: pyshade.reference.lighting.safe_normalize.
*/
#ifndef PYSHADE_SAFE_NORMALIZE
#define PYSHADE_SAFE_NORMALIZE

vec3 safe_normalize(vec3 a) {
    float length_a = length(a);
    if (length_a == 0.0) return vec3(0.0);
    return a / length_a;
}

#endif
