/*
unit_cosine: cos(angle between a and b) = dot(a, b) for unit (or zero) vectors, clamped to
[-1, 1]. safe_cosine without the normalisations: illumination() normalises the normal and
the view vector once, and light_contribution() the light's vectors once, rather than every
term again. The clamp keeps float32 rounding (|cos| = 1.0000001) out of pow().
Twin: pyshade.reference.lighting.unit_cosine.
*/
#ifndef PYSHADE_UNIT_COSINE
#define PYSHADE_UNIT_COSINE

float unit_cosine(vec3 a, vec3 b) {
    return clamp(dot(a, b), -1.0, 1.0);
}

#endif
