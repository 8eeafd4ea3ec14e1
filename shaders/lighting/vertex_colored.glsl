/*
vertex_colored: the material at a vertex colour c (RGB): rho_a' = c rho_a, rho_d' = c rho_d,
before the lighting equation; rho_s and emission are left alone. A texel modulates the
result the same way afterwards (GL_MODULATE). Twin: pyshade.reference.lighting.vertex_colored.
*/
#ifndef PYSHADE_VERTEX_COLORED
#define PYSHADE_VERTEX_COLORED

#include "interface/material.glsl"

Material vertex_colored(Material material, vec3 color) {
    material.ambient *= color;
    material.diffuse *= color;
    return material;
}

#endif
