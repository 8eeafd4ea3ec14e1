/*
lambert: Lambert's diffuse factor, max(dot(s, m) / (|s| |m|), 0).
s points from the surface point toward the light, m is the surface normal; neither needs
to be unit length. 0 where |s| = 0 or |m| = 0. (light_contribution works on vectors it has
normalised once, with unit_cosine; this is the general form.)
Twin: pyshade.reference.lighting.lambert.
*/
#ifndef PYSHADE_LAMBERT
#define PYSHADE_LAMBERT

#include "math/safe_cosine.glsl"

float lambert(vec3 s, vec3 m) {
    return max(safe_cosine(s, m), 0.0);
}

#endif
