/*
gl21_light_sum: OpenGL 2.1's fixed-function lighting equation (specification section
2.14.1) at a vertex, split into the primary colour (emission, ambient and diffuse terms)
and the secondary colour (specular terms):

    primary   = e_cm + a_cm a_cs + sum_i att_i spot_i (a_cm a_cli + (n . VP_i) d_cm d_cli)
    secondary = sum_i att_i spot_i f_i (n . h_i)^s_rm s_cm s_cli

with VP_i the unit vector from the vertex toward light i (the light's own direction for
w = 0), h_i = VP_i + VP_e (VP_e the unit vector toward the eye, or the constant view
direction for an infinite viewer), f_i = 1 if n . VP_i > 0 else 0, every dot product
clamped at 0 (the spec's "⊙"), att_i = 1 / (k0 + k1 d + k2 d^2) for a positional light,
spot_i = max(PV_i . s_i, 0)^s_rli inside the cut-off (1 for a cut-off of 180).
Unlike pyshade's own equation there is no viewer-facing rule: GL picks the front or back
colour by the polygon's winding. Twin: pyshade.reference.gl21.gl21_light_sum.
*/
#ifndef PYSHADE_GL21_LIGHT_SUM
#define PYSHADE_GL21_LIGHT_SUM

#include "interface/features.glsl"
#include "interface/light.glsl"
#include "interface/material.glsl"
#include "lighting/light_vector.glsl"
#include "lighting/attenuation.glsl"
#include "lighting/spot_factor.glsl"
#include "math/safe_normalize.glsl"
#include "math/safe_pow.glsl"

void gl21_light_sum(vec3 P, vec3 n, vec3 eye_vector, Material material, vec3 global_ambient,
                    Light lights[PYSHADE_NUM_LIGHTS], out vec3 primary, out vec3 secondary) {
    vec3 unit_n = safe_normalize(n);
    vec3 VP_e = safe_normalize(eye_vector);
    primary = material.emission + material.ambient * global_ambient;
    secondary = vec3(0.0);
    for (int i = 0; i < PYSHADE_NUM_LIGHTS; ++i) {
        if (i >= PYSHADE_LIGHT_COUNT) break;
        Light light = lights[i];
        light.type = PYSHADE_LIGHT_TYPE(i, light);
        vec3 s = light_vector(light, P);
        vec3 VP = safe_normalize(s);
        float factor = spot_factor(light, s);
        if (PYSHADE_WITH_ATTENUATION) factor *= attenuation(light, length(s));
        float n_dot_VP = max(dot(unit_n, VP), 0.0);
        vec3 h = safe_normalize(VP + VP_e);
        float f = n_dot_VP > 0.0 ? 1.0 : 0.0;
        float n_dot_h = max(dot(unit_n, h), 0.0);
        primary += factor * (material.ambient * light.ambient
                             + n_dot_VP * material.diffuse * light.diffuse);
        secondary += factor * f * safe_pow(n_dot_h, material.shininess)
                     * material.specular * light.specular;
    }
}

#endif
