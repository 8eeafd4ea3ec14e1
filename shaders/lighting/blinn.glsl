/*
blinn: Blinn's specular factor with the halfway vector, max(dot(h, m) / (|h| |m|), 0)^f,
h = halfway(s, v). 0 where |h| = 0 (light exactly behind the eye's view of the point).
(light_contribution works on vectors it has normalised once, with unit_halfway and
unit_cosine; this is the general form.)
Twin: pyshade.reference.lighting.blinn.
*/
#ifndef PYSHADE_BLINN
#define PYSHADE_BLINN

#include "lighting/halfway.glsl"
#include "math/safe_cosine.glsl"
#include "math/safe_pow.glsl"

float blinn(vec3 s, vec3 m, vec3 v, float f) {
    return safe_pow(max(safe_cosine(halfway(s, v), m), 0.0), f);
}

#endif
