/*
encode_srgb: IEC 61966-2-1's transfer function, linear light to sRGB-encoded values, for
values already clamped to [0, 1] (not a 2.2 power: a linear segment near black):
    12.92 x                     for x <  0.0031308
    1.055 x^(1 / 2.4) - 0.055   otherwise
pow(x, y) is defined for x = 0 and y > 0, so the upper branch is safe everywhere in [0, 1].
Twin: pyshade.outputs.encoding.encode_srgb.
*/
#ifndef PYSHADE_ENCODE_SRGB
#define PYSHADE_ENCODE_SRGB

vec3 encode_srgb(vec3 linear) {
    vec3 low = 12.92 * linear;
    vec3 high = 1.055 * pow(linear, vec3(1.0 / 2.4)) - 0.055;
    return mix(high, low, lessThan(linear, vec3(0.0031308)));
}

#endif
