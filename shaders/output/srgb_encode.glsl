/*
srgb_encode: a linear intensity c in [0, 1] to its sRGB encoding (IEC 61966-2-1's exact
piecewise transfer function, not a 2.2 gamma):
    12.92 c                     for c <= 0.0031308
    1.055 c^(1 / 2.4) - 0.055   otherwise
Twin: pyshade.reference.encoding.srgb_encode.
*/
#ifndef PYSHADE_SRGB_ENCODE
#define PYSHADE_SRGB_ENCODE

vec3 srgb_encode(vec3 c) {
    vec3 low = 12.92 * c;
    vec3 high = 1.055 * pow(max(c, vec3(0.0)), vec3(1.0 / 2.4)) - 0.055;
    return mix(high, low, vec3(lessThanEqual(c, vec3(0.0031308))));
}

#endif
