/*
shadow_lookup: a fragment stage's shadow maps, and light_visibility(map, k, cube, kernel, p),
the share of shadow map k's light that reaches world point p: shadow_visibility for a
directional or spot light's map, point_shadow_visibility for a point light's six faces.
Up to four shadow-casting lights; pyshade_visibility[j] holds light j's share for
illumination() (PYSHADE_LIGHT_VISIBILITY), 1 for lights without a map. Program glue for
the fragment stages (through map_visibilities.glsl), not a formula: it has no twin of its
own.
*/
#ifndef PYSHADE_SHADOW_LOOKUP
#define PYSHADE_SHADOW_LOOKUP

#include "shadow/shadow_visibility.glsl"
#include "shadow/point_shadow_visibility.glsl"
#include "shadow/light_visibilities.glsl"

uniform mat4 u_shadow_matrix[4];    // world to light clip space (a point light: to p - light)
uniform float u_shadow_bias[4];
uniform float u_shadow_texel[4];    // one texel of a face, in the face's texture coordinates
uniform vec2 u_shadow_depth_range[4];  // a point light's faces' near and far planes
uniform sampler2DShadow u_shadow_map_0;
uniform sampler2DShadow u_shadow_map_1;
uniform sampler2DShadow u_shadow_map_2;
uniform sampler2DShadow u_shadow_map_3;

float light_visibility(sampler2DShadow map, int k, bool cube, int kernel, vec3 p) {
    vec4 light_space = u_shadow_matrix[k] * vec4(p, 1.0);
    if (cube) {
        return point_shadow_visibility(map, light_space.xyz, u_shadow_depth_range[k],
                                       u_shadow_bias[k], kernel, u_shadow_texel[k]);
    }
    return shadow_visibility(map, light_space, u_shadow_bias[k], kernel, u_shadow_texel[k]);
}

#endif
