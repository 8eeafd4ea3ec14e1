/*
reflected_illumination: the colour of a surface lit per fragment (Phong shading): the
lighting equation at P (illumination), then, where the surface has one, its environment
reflection mixed in (environment_reflection: the cube map u_environment, turned by
u_environment_orientation) and then a planar mirror's (planar_reflection: reflected is
the mirror pass's pixel under this fragment, texelFetch of u_mirror_image at
gl_FragCoord), both weighed by u_reflectivity. A specialised variant declares a
reflection's inputs only with PYSHADE_WITH_ENVIRONMENT or PYSHADE_WITH_MIRROR; the uber
program declares all and asks u_with_environment and u_with_mirror (features.glsl maps
both to PYSHADE_ENVIRONMENT_MAP and PYSHADE_MIRROR_IMAGE). Fragment stage only.
Twin: pyshade.reference.environment (environment_reflection, planar_reflection) on
pyshade.reference.lighting.illumination.
*/
#ifndef PYSHADE_REFLECTED_ILLUMINATION
#define PYSHADE_REFLECTED_ILLUMINATION

#include "interface/features.glsl"
#include "interface/light.glsl"
#include "interface/material.glsl"
#include "lighting/illumination.glsl"
#include "reflection/environment_reflection.glsl"
#include "reflection/planar_reflection.glsl"

#ifdef PYSHADE_ENVIRONMENT_MAP
uniform samplerCube u_environment;
uniform mat3 u_environment_orientation;  // world to map directions
#endif
#ifdef PYSHADE_MIRROR_IMAGE
uniform sampler2D u_mirror_image;  // a mirror's reflection pass, one texel per pixel
#endif
#if defined(PYSHADE_ENVIRONMENT_MAP) || defined(PYSHADE_MIRROR_IMAGE)
uniform float u_reflectivity;
#endif

vec3 reflected_illumination(vec3 P, vec3 m, vec3 v, Material material, vec3 global_ambient,
                            Light lights[PYSHADE_NUM_LIGHTS]) {
    vec3 color = illumination(P, m, v, material, global_ambient, lights);
#ifdef PYSHADE_ENVIRONMENT_MAP
    if (PYSHADE_ENVIRONMENT_MAP) {
        color = environment_reflection(color, u_environment, v, m, u_reflectivity,
                                       u_environment_orientation);
    }
#endif
#ifdef PYSHADE_MIRROR_IMAGE
    if (PYSHADE_MIRROR_IMAGE) {
        vec3 reflected = texelFetch(u_mirror_image, ivec2(gl_FragCoord.xy), 0).rgb;
        color = planar_reflection(color, reflected, v, m, u_reflectivity);
    }
#endif
    return color;
}

#endif
