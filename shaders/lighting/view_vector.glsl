/*
view_vector: v, from the surface point P toward the eye: eye - P for a local viewer (the
default), the constant view_direction for an infinite viewer (PYSHADE_WITH_INFINITE_VIEWER).
Twin: pyshade.reference.lighting.view_vector.
*/
#ifndef PYSHADE_VIEW_VECTOR
#define PYSHADE_VIEW_VECTOR

#include "interface/features.glsl"

vec3 view_vector(vec3 P, vec3 eye, vec3 view_direction) {
    if (PYSHADE_WITH_INFINITE_VIEWER) return view_direction;
    return eye - P;
}

#endif
