/*
textured_illumination: textured.glsl's two sums at a point lit per vertex or per face
(Gouraud, flat) where some map samples texture coordinates: modulated, the lighting
equation with the terms the texel modulates (modulated_part), and specular, with the
others (unmodulated_part), for the fragment to put back together with its texels
(textured_sums). Twin: pyshade.reference.surface (Surface._summed's two lit_sum calls).
*/
#ifndef PYSHADE_TEXTURED_ILLUMINATION
#define PYSHADE_TEXTURED_ILLUMINATION

#include "interface/features.glsl"
#include "interface/light.glsl"
#include "interface/material.glsl"
#include "lighting/illumination.glsl"
#include "texture/textured.glsl"

void textured_illumination(vec3 P, vec3 m, vec3 v, Material material, vec3 global_ambient,
                           Light lights[PYSHADE_NUM_LIGHTS], out vec3 modulated,
                           out vec3 specular) {
    modulated = illumination(P, m, v, modulated_part(material), global_ambient, lights);
    specular = illumination(P, m, v, unmodulated_part(material), global_ambient, lights);
}

#endif
