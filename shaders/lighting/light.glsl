/*
Light: one light source, each with its own RGB ambient, diffuse and specular intensity.
Ambient-only lights are folded into the global ambient term on the Python side.
Mirrored by pyshade.scene.Light and pyshade.render's uniform packing.
*/
#ifndef PYSHADE_LIGHT
#define PYSHADE_LIGHT

#define LIGHT_DIRECTIONAL 0
#define LIGHT_POINT 1
#define LIGHT_SPOT 2

struct Light {
    int type;
    vec3 position;         // point and spot lights, world space
    vec3 direction;        // directional: toward the light; spot: the cone's axis, from the light
    vec3 ambient;          // La
    vec3 diffuse;          // Ld
    vec3 specular;         // Ls
    vec3 attenuation;      // kc, kl, kq
    float spot_cos_cutoff; // cos(cut-off angle); -1 for no cone
    float spot_exponent;
};

#endif
