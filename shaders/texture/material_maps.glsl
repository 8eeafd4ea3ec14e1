/*
material_maps: the further maps a material may have besides its texture, sampled at the
fragment's texture coordinates: emission x texel (emission_map), rho_s x texel
(specular_map) and opacity x the texel's first channel (opacity_map). Each returns 1 where
the material has no such map. A specialised variant declares a map's sampler only with
PYSHADE_WITH_EMISSION_TEXTURE, PYSHADE_WITH_SPECULAR_TEXTURE, PYSHADE_WITH_OPACITY_TEXTURE;
the uber program declares all and asks u_with_*_texture (features.glsl maps both to
PYSHADE_EMISSION_MAP, PYSHADE_SPECULAR_MAP, PYSHADE_OPACITY_MAP). Fragment stage only.
Twin: pyshade.reference.texture.emission_map, specular_map, opacity_map.
*/
#ifndef PYSHADE_MATERIAL_MAPS
#define PYSHADE_MATERIAL_MAPS

#include "interface/features.glsl"
#include "texture/sample_texture.glsl"

// Each map has its own sampler, tiling and wrap (mirrored repeat folded in GLSL).
#ifdef PYSHADE_EMISSION_MAP
uniform sampler2D u_emission_texture;
uniform vec2 u_emission_texture_scale;
uniform bool u_emission_texture_mirrored_repeat;
#endif
#ifdef PYSHADE_SPECULAR_MAP
uniform sampler2D u_specular_texture;
uniform vec2 u_specular_texture_scale;
uniform bool u_specular_texture_mirrored_repeat;
#endif
#ifdef PYSHADE_OPACITY_MAP
uniform sampler2D u_opacity_texture;
uniform vec2 u_opacity_texture_scale;
uniform bool u_opacity_texture_mirrored_repeat;
#endif

vec3 emission_map(vec2 uv) {
#ifdef PYSHADE_EMISSION_MAP
    if (PYSHADE_EMISSION_MAP) {
        return sample_texture(u_emission_texture, uv, u_emission_texture_scale,
                              u_emission_texture_mirrored_repeat).rgb;
    }
#endif
    return vec3(1.0);
}

vec3 specular_map(vec2 uv) {
#ifdef PYSHADE_SPECULAR_MAP
    if (PYSHADE_SPECULAR_MAP) {
        return sample_texture(u_specular_texture, uv, u_specular_texture_scale,
                              u_specular_texture_mirrored_repeat).rgb;
    }
#endif
    return vec3(1.0);
}

float opacity_map(vec2 uv) {
#ifdef PYSHADE_OPACITY_MAP
    if (PYSHADE_OPACITY_MAP) {
        return sample_texture(u_opacity_texture, uv, u_opacity_texture_scale,
                              u_opacity_texture_mirrored_repeat).r;
    }
#endif
    return 1.0;
}

#endif
