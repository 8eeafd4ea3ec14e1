/*
planar_reflection: mix(color, reflected, w), the colour of a planar mirror's fragment:
reflected is the mirror pass's pixel under this fragment (the scene reflected in the
mirror's plane, seen from the camera) and w = reflection_weight(v, m, reflectivity).
Twin: pyshade.reference.environment.planar_reflection.
*/
#ifndef PYSHADE_PLANAR_REFLECTION
#define PYSHADE_PLANAR_REFLECTION

#include "reflection/reflection_weight.glsl"

vec3 planar_reflection(vec3 color, vec3 reflected, vec3 v, vec3 m, float reflectivity) {
    return mix(color, reflected, reflection_weight(v, m, reflectivity));
}

#endif
