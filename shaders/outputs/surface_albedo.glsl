/*
surface_albedo: the unlit base colour at a surface point, rho_d after the vertex colour c
and the texel t (GL_MODULATE), albedo = rho_d c t: the diffuse reflectance intrinsic-image
data sets give beside depth and normals. rho_d already holds the material's factors (a
glTF base colour times 1 - metallic, an MTL Kd); no light, shadow or emission reaches
it. Twin: pyshade.reference.outputs.surface_albedo.
*/
#ifndef PYSHADE_SURFACE_ALBEDO
#define PYSHADE_SURFACE_ALBEDO

vec3 surface_albedo(vec3 diffuse, vec3 vertex_color, vec3 texel) {
    return diffuse * vertex_color * texel;
}

#endif
