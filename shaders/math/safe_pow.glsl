/*
safe_pow: c^f for c >= 0 and f >= 0, defined everywhere.
GLSL's pow(x, y) is undefined for x <= 0, so 0^f is written out: 0 for f > 0, and 1 for
f == 0 (the convention x^0 = 1: an exponent of 0 means "no falloff").
Twin: pyshade.reference.lighting.safe_pow.
*/
#ifndef PYSHADE_SAFE_POW
#define PYSHADE_SAFE_POW

float safe_pow(float c, float f) {
    if (f == 0.0) return 1.0;
    if (c <= 0.0) return 0.0;
    return pow(c, f);
}

#endif
