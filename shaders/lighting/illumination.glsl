/*
illumination: the whole lighting equation at a surface point P with normal m and view
vector v (toward the eye),
    I = emission + global_ambient rho_a + sum_j light_contribution(light_j, ...)
per channel. Where dot(v, m) < 0 the face turns away from the eye: diffuse and specular
are 0, unless PYSHADE_TWO_SIDED flips m toward the eye.
Needs PYSHADE_NUM_LIGHTS (> 0) defined. Twin: pyshade.reference.lighting.illumination.
*/
#ifndef PYSHADE_ILLUMINATION
#define PYSHADE_ILLUMINATION

#include "lighting/light.glsl"
#include "lighting/material.glsl"
#include "lighting/light_contribution.glsl"

vec3 illumination(vec3 P, vec3 m, vec3 v, Material material, vec3 global_ambient,
                  Light lights[PYSHADE_NUM_LIGHTS]) {
    bool facing = dot(v, m) >= 0.0;
#ifdef PYSHADE_TWO_SIDED
    if (!facing) {
        m = -m;
        facing = true;
    }
#endif
    vec3 color = material.emission + global_ambient * material.ambient;
    for (int j = 0; j < PYSHADE_NUM_LIGHTS; ++j) {
        color += light_contribution(lights[j], P, m, v, facing, material);
    }
    return color;
}

#endif
