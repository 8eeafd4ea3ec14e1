/*
textured: the texture inputs of the lit programs, compiled in with PYSHADE_WITH_TEXTURE.
The texel modulates rho_a and rho_d (and rho_s with PYSHADE_WITH_TEXTURED_SPECULAR).
Per-vertex and per-face lighting (Gouraud, flat) therefore carry two sums to the
fragment, the modulated one (ambient and diffuse terms) and the specular one, so the
texel is applied per fragment as in Phong shading. Twin: pyshade.reference.texture.
*/
#ifndef PYSHADE_TEXTURED
#define PYSHADE_TEXTURED

#include "interface/features.glsl"
#include "interface/material.glsl"
#include "texture/sample_texture.glsl"

// The material's terms that the texture modulates, and those it leaves alone.
Material modulated_part(Material material) {
    material.specular = PYSHADE_WITH_TEXTURED_SPECULAR ? material.specular : vec3(0.0);
    material.emission = vec3(0.0);
    return material;
}

Material unmodulated_part(Material material) {
    material.ambient = vec3(0.0);
    material.diffuse = vec3(0.0);
    material.specular = PYSHADE_WITH_TEXTURED_SPECULAR ? vec3(0.0) : material.specular;
    material.emission = vec3(0.0);
    return material;
}

#endif
