/*
unit_halfway: Blinn's halfway vector made unit length, h / |h| for h = s_unit + v_unit
(s_unit toward the light, v_unit toward the eye, both unit length), and the zero vector
where |h| < HALFWAY_EPSILON, as halfway() rules. For a directional light seen by an
infinite viewer h is the same at every point: the host computes it once per frame into
light.halfway (pyshade.gpu.std140.pack_lights, with the twin of this function).
Twin: pyshade.reference.lighting.unit_halfway.
*/
#ifndef PYSHADE_UNIT_HALFWAY
#define PYSHADE_UNIT_HALFWAY

#include "interface/features.glsl"
#include "interface/light.glsl"
#include "lighting/halfway.glsl"

vec3 unit_halfway(Light light, vec3 s_unit, vec3 v_unit) {
    if (PYSHADE_WITH_INFINITE_VIEWER && light.type == LIGHT_DIRECTIONAL) return light.halfway;
    vec3 h = s_unit + v_unit;
    float length_h = length(h);
    if (length_h < HALFWAY_EPSILON) return vec3(0.0);
    return h / length_h;
}

#endif
