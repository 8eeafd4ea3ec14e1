/*
unlit_color: a material drawn without lighting (MTL illum 0, glTF KHR_materials_unlit):
    I = rho_d + emission
with rho_d already multiplied by the vertex colour and the texel, and emission by the
emission texel; no ambient, no lights, no specular. Twin:
pyshade.reference.lighting.unlit_color.
*/
#ifndef PYSHADE_UNLIT_COLOR
#define PYSHADE_UNLIT_COLOR

#include "interface/material.glsl"

vec3 unlit_color(Material material) {
    return material.diffuse + material.emission;
}

#endif
