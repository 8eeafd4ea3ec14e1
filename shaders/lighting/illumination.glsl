/*
illumination: the whole lighting equation at a surface point P with normal m and view
vector v (toward the eye), neither needing unit length,
    I = emission + global_ambient rho_a + sum_j light_contribution(light_j, ...)
per channel. m and v are normalised here, once for all lights (an infinite viewer's v,
PyshadeFrame's u_view_direction, comes unit length from the host). Where dot(v, m) < 0
the face turns away from the eye: diffuse and specular are 0, unless
PYSHADE_WITH_TWO_SIDED flips m toward the eye. The loop runs over the scene's real light
count (features.glsl), each light's type a constant when the
variant is specialised. Twin: pyshade.reference.lighting.illumination.
*/
#ifndef PYSHADE_ILLUMINATION
#define PYSHADE_ILLUMINATION

// Light j's visibility (shadows): a program with shadow maps defines it before this file.
#ifndef PYSHADE_LIGHT_VISIBILITY
#define PYSHADE_LIGHT_VISIBILITY(j) 1.0
#endif

#include "interface/features.glsl"
#include "interface/light.glsl"
#include "interface/material.glsl"
#include "lighting/light_contribution.glsl"
#include "math/safe_normalize.glsl"

vec3 illumination(vec3 P, vec3 m, vec3 v, Material material, vec3 global_ambient,
                  Light lights[PYSHADE_NUM_LIGHTS]) {
    m = safe_normalize(m);
    if (!PYSHADE_WITH_INFINITE_VIEWER) v = safe_normalize(v);
    bool facing = dot(v, m) >= 0.0;
    if (PYSHADE_WITH_TWO_SIDED && !facing) {
        m = -m;
        facing = true;
    }
    vec3 color = material.emission + global_ambient * material.ambient;
    for (int j = 0; j < PYSHADE_NUM_LIGHTS; ++j) {
        if (j >= PYSHADE_LIGHT_COUNT) break;
        Light light = lights[j];
        light.type = PYSHADE_LIGHT_TYPE(j, light);
        color += light_contribution(light, P, m, v, facing, material,
                                    PYSHADE_LIGHT_VISIBILITY(j));
    }
    return color;
}

#endif
