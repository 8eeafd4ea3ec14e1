/*
halfway: Blinn's halfway vector h = s / |s| + v / |v| (not normalised; only its direction
is used). It is the zero vector where s and v point in opposite directions.
Twin: pyshade.reference.lighting.halfway.
*/
#ifndef PYSHADE_HALFWAY
#define PYSHADE_HALFWAY

#include "lighting/safe_normalize.glsl"

vec3 halfway(vec3 s, vec3 v) {
    return safe_normalize(s) + safe_normalize(v);
}

#endif
