/*
vertex_colored: the material at a vertex colour c (RGB): rho_a' = c rho_a, rho_d' = c rho_d,
before the lighting equation; emission is left alone, and so is rho_s except for the part
k of it that the vertex colour multiplies (a glTF metal's base x metallic, from
u_vertex_color_specular where PYSHADE_VERTEX_COLORED_SPECULAR is named):
rho_s' = rho_s + k (c - 1). A texel modulates the result the same way afterwards
(GL_MODULATE). Twin: pyshade.reference.lighting.vertex_colored (k is its material's
vertex_color_specular).
*/
#ifndef PYSHADE_VERTEX_COLORED
#define PYSHADE_VERTEX_COLORED

#include "interface/features.glsl"
#include "interface/material.glsl"

#ifdef PYSHADE_VERTEX_COLORED_SPECULAR
uniform vec3 u_vertex_color_specular;  // k: Material.vertex_color_specular
#endif

Material vertex_colored(Material material, vec3 color) {
    material.ambient *= color;
    material.diffuse *= color;
#ifdef PYSHADE_VERTEX_COLORED_SPECULAR
    if (PYSHADE_VERTEX_COLORED_SPECULAR) {
        material.specular += u_vertex_color_specular * (color - 1.0);
    }
#endif
    return material;
}

#endif
