/*
environment_reflection: mix(color, environment(r), w) with r = mirror(v, m), the view ray
bounced off the surface (GLSL's reflect(-v, m)), and w = reflection_weight(v, m,
reflectivity): the reflectivity, or Schlick's Fresnel with it as F0.
Twin: pyshade.reference.environment.environment_reflection.
*/
#ifndef PYSHADE_ENVIRONMENT_REFLECTION
#define PYSHADE_ENVIRONMENT_REFLECTION

#include "lighting/mirror.glsl"
#include "lighting/reflection_weight.glsl"

vec3 environment_reflection(vec3 color, samplerCube environment, vec3 v, vec3 m,
                            float reflectivity) {
    vec3 r = mirror(v, m);
    return mix(color, texture(environment, r).rgb, reflection_weight(v, m, reflectivity));
}

#endif
