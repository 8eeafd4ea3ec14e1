/*
light_vector: s, from the surface point P toward the light: light.position - P for point
and spot lights, the constant light.direction for a directional light.
Twin: pyshade.reference.lighting.light_vector.
*/
#ifndef PYSHADE_LIGHT_VECTOR
#define PYSHADE_LIGHT_VECTOR

#include "interface/light.glsl"

vec3 light_vector(Light light, vec3 P) {
    if (light.type == LIGHT_DIRECTIONAL) return light.direction;
    return light.position - P;
}

#endif
