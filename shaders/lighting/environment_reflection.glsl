/*
environment_reflection: mix(color, environment(r), w) with r = mirror(v, m), the view ray
bounced off the surface (GLSL's reflect(-v, m)), and w = reflectivity, or with
PYSHADE_WITH_REFLECT_FRESNEL Schlick's reflectivity + (1 - reflectivity)(1 - cos(m, v))^5.
Twin: pyshade.reference.environment.environment_reflection.
*/
#ifndef PYSHADE_ENVIRONMENT_REFLECTION
#define PYSHADE_ENVIRONMENT_REFLECTION

#include "lighting/mirror.glsl"
#include "lighting/schlick_fresnel.glsl"

#ifndef PYSHADE_WITH_REFLECT_FRESNEL
#define PYSHADE_WITH_REFLECT_FRESNEL false
#endif

vec3 environment_reflection(vec3 color, samplerCube environment, vec3 v, vec3 m,
                            float reflectivity) {
    vec3 r = mirror(v, m);
    float weight = reflectivity;
    if (PYSHADE_WITH_REFLECT_FRESNEL) {
        weight = schlick_fresnel(vec3(reflectivity), m, v).x;  // the normal stands for h
    }
    return mix(color, texture(environment, r).rgb, weight);
}

#endif
