/*
light_contribution: what one light adds at a surface point,
    atten * spot * (La rho_a + visibility * (Ld rho_d lambert + Ls rho_s spec))
(visibility: 1, or the share of the light a shadow map says reaches the point)
with spec = phong or blinn (PYSHADE_WITH_SPECULAR_PHONG selects the mirror form), spec = 0
where lambert = 0 unless PYSHADE_WITH_UNGATED_SPECULAR, and diffuse and specular 0 where the
surface faces away from the eye (facing == false). With PYSHADE_WITH_FRESNEL, rho_s is
replaced by Schlick's F(rho_s, h, v).
Twin: pyshade.reference.lighting.light_contribution.
*/
#ifndef PYSHADE_LIGHT_CONTRIBUTION
#define PYSHADE_LIGHT_CONTRIBUTION

#include "lighting/features.glsl"
#include "lighting/light.glsl"
#include "lighting/material.glsl"
#include "lighting/light_vector.glsl"
#include "lighting/attenuation.glsl"
#include "lighting/spot_factor.glsl"
#include "lighting/lambert.glsl"
#include "lighting/phong.glsl"
#include "lighting/blinn.glsl"
#include "lighting/halfway.glsl"
#include "lighting/schlick_fresnel.glsl"

vec3 light_contribution(Light light, vec3 P, vec3 m, vec3 v, bool facing, Material material,
                        float visibility) {
    vec3 s = light_vector(light, P);
    float factor = spot_factor(light, s);
    if (PYSHADE_WITH_ATTENUATION) factor *= attenuation(light, length(s));
    float diffuse = 0.0;
    float specular = 0.0;
    if (facing) {
        diffuse = lambert(s, m);
        if (PYSHADE_WITH_SPECULAR_PHONG) {
            specular = phong(s, m, v, material.shininess);
        } else {
            specular = blinn(s, m, v, material.shininess);
        }
        // No highlight from a light behind the surface.
        if (!PYSHADE_WITH_UNGATED_SPECULAR && diffuse == 0.0) specular = 0.0;
    }
    vec3 rho_s = material.specular;
    if (PYSHADE_WITH_FRESNEL) rho_s = schlick_fresnel(material.specular, halfway(s, v), v);
    return factor * (light.ambient * material.ambient
                     + visibility * (light.diffuse * material.diffuse * diffuse
                                     + light.specular * rho_s * specular));
}

#endif
