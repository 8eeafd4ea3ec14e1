/*
Light: one light source, each with its own RGB ambient, diffuse and specular intensity.
Ambient-only lights are folded into the global ambient term on the Python side.
The members are ordered for std140 (pyshade.gpu.std140 packs them; stride 128 bytes):
position 0, type 12, direction 16, spot_cos_cutoff 28, ambient 32, spot_exponent 44,
diffuse 48, specular 64, attenuation 80, unit_direction 96, halfway 112.
The last two are derived on the host once per frame (pyshade.gpu.std140.pack_lights), so that
a directional light's constant vectors are not normalised again for every fragment.
*/
#ifndef PYSHADE_LIGHT
#define PYSHADE_LIGHT

#define LIGHT_DIRECTIONAL 0
#define LIGHT_POINT 1
#define LIGHT_SPOT 2

struct Light {
    vec3 position;         // point and spot lights, world space
    int type;              // LIGHT_DIRECTIONAL, LIGHT_POINT or LIGHT_SPOT
    vec3 direction;        // directional: toward the light; spot: the cone's axis, from the light
    float spot_cos_cutoff; // cos(cut-off angle)
    vec3 ambient;          // La
    float spot_exponent;
    vec3 diffuse;          // Ld
    vec3 specular;         // Ls
    vec3 attenuation;      // kc, kl, kq
    vec3 unit_direction;   // safe_normalize(direction)
    vec3 halfway;          // directional: unit_halfway(unit_direction, the unit view direction)
};

#endif
