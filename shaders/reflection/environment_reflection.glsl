/*
environment_reflection: mix(color, environment(orientation r), w) with r = reflection_vector(v, m),
the view ray bounced off the surface (GLSL's reflect(-v, m)), turned into the map's frame
by orientation (identity unless the map is rotated, or reflected for a mirror's pass), and
w = reflection_weight(v, m, reflectivity): the reflectivity, or Schlick's Fresnel with it
as F0.
Twin: pyshade.reference.environment.environment_reflection.
*/
#ifndef PYSHADE_ENVIRONMENT_REFLECTION
#define PYSHADE_ENVIRONMENT_REFLECTION

#include "math/reflection_vector.glsl"
#include "reflection/reflection_weight.glsl"

vec3 environment_reflection(vec3 color, samplerCube environment, vec3 v, vec3 m,
                            float reflectivity, mat3 orientation) {
    vec3 r = reflection_vector(v, m);
    return mix(color, texture(environment, orientation * r).rgb,
               reflection_weight(v, m, reflectivity));
}

#endif
