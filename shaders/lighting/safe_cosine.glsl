/*
safe_cosine: cos(angle between a and b) = dot(a, b) / (|a| |b|), clamped to [-1, 1].
Neither vector needs to be unit length. A zero vector has no direction: the cosine is 0.
The clamp keeps float32 rounding (|cos| = 1.0000001) out of pow().
Twin: pyshade.reference.lighting.safe_cosine.
*/
#ifndef PYSHADE_SAFE_COSINE
#define PYSHADE_SAFE_COSINE

float safe_cosine(vec3 a, vec3 b) {
    float length_a = length(a);
    float length_b = length(b);
    if (length_a == 0.0 || length_b == 0.0) return 0.0;
    return clamp(dot(a, b) / (length_a * length_b), -1.0, 1.0);
}

#endif
