/*
light_contribution: what one light adds at a surface point,
    atten * spot * (La rho_a + visibility * (Ld rho_d lambert + Ls rho_s spec))
(visibility: 1, or the share of the light a shadow map says reaches the point)
with spec = phong or blinn (PYSHADE_WITH_SPECULAR_PHONG selects the mirror form), spec = 0
where lambert = 0 unless PYSHADE_WITH_UNGATED_SPECULAR, and diffuse and specular 0 where the
surface faces away from the eye (facing == false). With PYSHADE_WITH_FRESNEL, rho_s is
replaced by Schlick's F(rho_s, h, v).
m and v arrive unit length (or zero) from illumination(), and the light's direction is
made unit once (light_direction), so lambert and Blinn's factor are unit_cosine()s of
vectors each normalised once: the same values as lambert(s, m) and blinn(s, m, v, f).
Twin: pyshade.reference.lighting.light_contribution.
*/
#ifndef PYSHADE_LIGHT_CONTRIBUTION
#define PYSHADE_LIGHT_CONTRIBUTION

#include "interface/features.glsl"
#include "interface/light.glsl"
#include "interface/material.glsl"
#include "lighting/light_vector.glsl"
#include "lighting/light_direction.glsl"
#include "lighting/attenuation.glsl"
#include "lighting/spot_factor.glsl"
#include "math/unit_cosine.glsl"
#include "lighting/unit_halfway.glsl"
#include "math/safe_pow.glsl"
#include "lighting/phong.glsl"
#include "lighting/schlick_fresnel.glsl"

vec3 light_contribution(Light light, vec3 P, vec3 m, vec3 v, bool facing, Material material,
                        float visibility) {
    vec3 s = light_vector(light, P);
    vec3 s_unit = light_direction(light, s);
    float factor = spot_factor(light, s);
    if (PYSHADE_WITH_ATTENUATION) factor *= attenuation(light, length(s));
    vec3 h = vec3(0.0);
    if (!PYSHADE_WITH_SPECULAR_PHONG || PYSHADE_WITH_FRESNEL) h = unit_halfway(light, s_unit, v);
    float diffuse = 0.0;
    float specular = 0.0;
    if (facing) {
        diffuse = max(unit_cosine(s_unit, m), 0.0);  // lambert
        if (PYSHADE_WITH_SPECULAR_PHONG) {
            specular = phong(s_unit, m, v, material.shininess);
        } else {
            specular = safe_pow(max(unit_cosine(h, m), 0.0), material.shininess);  // blinn
        }
        // No highlight from a light behind the surface.
        if (!PYSHADE_WITH_UNGATED_SPECULAR && diffuse == 0.0) specular = 0.0;
    }
    vec3 rho_s = material.specular;
    if (PYSHADE_WITH_FRESNEL) rho_s = schlick_fresnel(material.specular, h, v);
    return factor * (light.ambient * material.ambient
                     + visibility * (light.diffuse * material.diffuse * diffuse
                                     + light.specular * rho_s * specular));
}

#endif
