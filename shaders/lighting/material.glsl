/*
Material: the reflection coefficients rho_a, rho_d, rho_s (RGB), emission and the
specular exponent f. Mirrored by pyshade.scene.Material.
*/
#ifndef PYSHADE_MATERIAL
#define PYSHADE_MATERIAL

struct Material {
    vec3 ambient;   // rho_a
    vec3 diffuse;   // rho_d
    vec3 specular;  // rho_s
    vec3 emission;
    float shininess; // f
};

#endif
