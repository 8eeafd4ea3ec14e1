/*
attenuation: 1 / (kc + kl d + kq d^2) at distance d from a point or spot light; 1 for a
directional light. The denominator is held at or above 1e-6 so a point at the light
(d = 0 with kc = 0) gets a large finite factor, never Inf.
Twin: pyshade.reference.lighting.attenuation.
*/
#ifndef PYSHADE_ATTENUATION
#define PYSHADE_ATTENUATION

#include "interface/light.glsl"

float attenuation(Light light, float d) {
    if (light.type == LIGHT_DIRECTIONAL) return 1.0;
    vec3 k = light.attenuation;
    return 1.0 / max(k.x + k.y * d + k.z * d * d, 1e-6);
}

#endif
