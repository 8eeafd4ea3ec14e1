/*
spot_factor: max(dot(-s/|s|, spot_dir), 0)^spot_exponent inside the cut-off cone, 0
outside; 1 for lights that are not spots. s is the light vector (surface toward light).
Twin: pyshade.reference.lighting.spot_factor.
*/
#ifndef PYSHADE_SPOT_FACTOR
#define PYSHADE_SPOT_FACTOR

#include "interface/light.glsl"
#include "math/safe_cosine.glsl"
#include "math/safe_pow.glsl"

float spot_factor(Light light, vec3 s) {
    if (light.type != LIGHT_SPOT) return 1.0;
    float c = safe_cosine(-s, light.direction);
    if (c < light.spot_cos_cutoff) return 0.0;
    return safe_pow(max(c, 0.0), light.spot_exponent);
}

#endif
