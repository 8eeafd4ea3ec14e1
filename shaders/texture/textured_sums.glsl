/*
textured_sums: the colour of a surface lit per vertex or per face (Gouraud, flat) where
some map samples texture coordinates: textured.glsl's two sums, carried to the fragment,
put back together with the fragment's texels,
    I = emission x emission texel + texel x modulated + specular texel x specular
with modulated the sum of the terms the texel modulates (modulated_part) and specular
the others (unmodulated_part); a texel is 1 where the material has no such map. Phong
shading needs no sums: its texels enter the material (surface_material).
Twin: pyshade.reference.surface (Surface._summed, the same sum).
*/
#ifndef PYSHADE_TEXTURED_SUMS
#define PYSHADE_TEXTURED_SUMS

vec3 textured_sums(vec3 emission, vec3 emission_texel, vec3 texel, vec3 modulated,
                   vec3 specular_texel, vec3 specular) {
    return emission * emission_texel + texel * modulated + specular_texel * specular;
}

#endif
