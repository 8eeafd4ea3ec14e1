/*
light_direction: s / |s|, the unit vector toward the light, for s = light_vector(light, P):
the host's light.unit_direction for a directional light (a constant, so normalised once
per frame instead of once per fragment), safe_normalize(s) otherwise (0 where s = 0).
Twin: pyshade.reference.lighting.light_direction.
*/
#ifndef PYSHADE_LIGHT_DIRECTION
#define PYSHADE_LIGHT_DIRECTION

#include "interface/light.glsl"
#include "math/safe_normalize.glsl"

vec3 light_direction(Light light, vec3 s) {
    if (light.type == LIGHT_DIRECTIONAL) return light.unit_direction;
    return safe_normalize(s);
}

#endif
