/*
Material: the reflection coefficients rho_a, rho_d, rho_s (RGB), emission and the
specular exponent f. Ordered for std140 (pyshade.gpu.std140; 64 bytes): ambient 0,
shininess 12, diffuse 16, specular 32, emission 48. Mirrored by pyshade.scene.Material.
*/
#ifndef PYSHADE_MATERIAL
#define PYSHADE_MATERIAL

struct Material {
    vec3 ambient;    // rho_a
    float shininess; // f
    vec3 diffuse;    // rho_d
    vec3 specular;   // rho_s
    vec3 emission;
};

#endif
