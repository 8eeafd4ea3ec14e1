/*
surface_material: the material at a surface point, from the object's material and what
the point samples: vertex_colored(material, vertex_color) first (rho_a, rho_d times the
vertex colour), then the texel modulating rho_a and rho_d (and rho_s with
PYSHADE_WITH_TEXTURED_SPECULAR; GL_MODULATE), the emission texel scaling the emission and
the specular texel rho_s. Each input is 1 where the surface has none (a product with 1
changes no bit). Phong shading lights with it per fragment; an unlit material shows
unlit_color of it in every shading model. Twin: the same steps in
pyshade.reference.surface (vertex_colored, texture.textured_material, the maps).
*/
#ifndef PYSHADE_SURFACE_MATERIAL
#define PYSHADE_SURFACE_MATERIAL

#include "interface/features.glsl"
#include "interface/material.glsl"
#include "lighting/vertex_colored.glsl"

Material surface_material(Material material, vec3 vertex_color, vec3 texel,
                          vec3 emission_texel, vec3 specular_texel) {
    material = vertex_colored(material, vertex_color);
    material.ambient *= texel;
    material.diffuse *= texel;
    if (PYSHADE_WITH_TEXTURED_SPECULAR) material.specular *= texel;
    material.emission *= emission_texel;
    material.specular *= specular_texel;
    return material;
}

#endif
