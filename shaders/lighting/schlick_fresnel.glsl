/*
schlick_fresnel: Schlick's approximation of the Fresnel reflectance,
    F = rho_s + (1 - rho_s) (1 - cos(h, v))^5,
so a metal's highlight turns from its own colour toward white at grazing angles.
h is the halfway vector, v points toward the eye; cos(h, v) is clamped at 0 and is 0
where h or v is zero. Twin: pyshade.reference.lighting.schlick_fresnel.
*/
#ifndef PYSHADE_SCHLICK_FRESNEL
#define PYSHADE_SCHLICK_FRESNEL

#include "math/safe_cosine.glsl"

vec3 schlick_fresnel(vec3 rho_s, vec3 h, vec3 v) {
    float c = max(safe_cosine(h, v), 0.0);
    float k = 1.0 - c;
    float k2 = k * k;
    return rho_s + (1.0 - rho_s) * (k2 * k2 * k);
}

#endif
