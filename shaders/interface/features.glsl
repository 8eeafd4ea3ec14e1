/*
features: the switches a program is built with. Each switch is a boolean (or integer)
expression: a constant in a specialised variant, so the compiler folds it and drops the
dead code, or a uniform in the uber program (PYSHADE_UBER), chosen at run time. The
library tests them with plain `if`, so one source serves both.

Switches (the rows of pyshade.variant.switch_table write them; tests/variant/test_switch_table.py holds
this file to that table):
  PYSHADE_NUM_LIGHTS          size of the light array (the uber program: its maximum)
  PYSHADE_LIGHT_COUNT         lights actually summed (the uber program: u_light_count)
  PYSHADE_LIGHT_TYPE(j, l)    light j's type (specialised: a constant per index)
  PYSHADE_WITH_ATTENUATION         some light is attenuated (else the factor is 1, unevaluated)
  PYSHADE_WITH_SPECULAR_PHONG      mirror-vector specular instead of Blinn's halfway vector
  PYSHADE_WITH_UNGATED_SPECULAR    highlights even where lambert = 0 (the classic ungated form)
  PYSHADE_WITH_FRESNEL             Schlick's Fresnel in place of rho_s
  PYSHADE_WITH_TWO_SIDED           back faces lit with the normal flipped toward the eye
  PYSHADE_WITH_INFINITE_VIEWER     v is the constant view direction
  PYSHADE_WITH_REFLECT_FRESNEL     a reflection weighed by Schlick's Fresnel (reflection_weight.glsl)
  PYSHADE_WITH_MIRRORED_REPEAT      the texture's mirrored repeat (sample_texture.glsl)
  PYSHADE_WITH_TEXTURED_SPECULAR   the texel modulates rho_s too (textured.glsl)
  PYSHADE_WITH_UNLIT               colour only: rho_d (x texel x vertex colour) + emission
  PYSHADE_ALPHA_MODE               ALPHA_OPAQUE, ALPHA_MASK or ALPHA_BLEND (alpha_test.glsl)
The uber program also declares here u_shading, which its stages ask directly, and the
uniforms the library reads the shadow maps (u_shadow_count, u_shadow_light, u_shadow_pcf,
u_shadow_cube) and the reflections (u_with_environment, u_with_mirror) through. Presence
switches of the specialised variants (the uber program has the inputs always and asks
u_with_vertex_color, u_with_emission_texture, ...):
  PYSHADE_WITH_VERTEX_COLOR        the mesh has an RGBA colour per vertex (in_color)
  PYSHADE_WITH_UV                  some map needs texture coordinates (in_uv)
  PYSHADE_WITH_EMISSION_TEXTURE, PYSHADE_WITH_SPECULAR_TEXTURE, PYSHADE_WITH_OPACITY_TEXTURE
    (each map's presence, the one name material_maps.glsl reads: a uniform in the uber
    program, true where the specialised variant has the map, undefined where it has none)
  PYSHADE_WITH_VERTEX_COLORED_SPECULAR   the vertex colour multiplies part of rho_s
    (a glTF metal's base x metallic); vertex_colored.glsl reads it through the one name
    defined below: u_with_vertex_colored_specular in the uber program, true where the
    specialised variant has it, undefined where it has none
Every default of a switch (what a variant that does not write it reads) is here, and each
file that reads a switch includes this one.
*/
#ifndef PYSHADE_FEATURES
#define PYSHADE_FEATURES

#ifdef PYSHADE_UBER
uniform int u_shading;  // SHADING_* of shading_models.glsl
uniform int u_light_count;
uniform bool u_attenuation;
uniform bool u_specular_phong;
uniform bool u_ungated_specular;
uniform bool u_fresnel;
uniform bool u_two_sided;
uniform bool u_infinite_viewer;
uniform bool u_with_texture;
uniform bool u_texture_mirrored_repeat;
uniform bool u_textured_specular;
uniform bool u_reflect_fresnel;
uniform bool u_with_vertex_color;
uniform bool u_with_uv;  // some map is sampled: Gouraud and flat carry two sums
uniform bool u_with_emission_texture;
uniform bool u_with_specular_texture;
uniform bool u_with_opacity_texture;
uniform bool u_with_vertex_colored_specular;
uniform bool u_unlit;
uniform int u_alpha_mode;
uniform int u_shadow_count;     // shadow maps in use, 0 to 4 (pyshade.scene.MAX_SHADOW_LIGHTS)
uniform int u_shadow_light[4];  // the light of shadow map k
uniform bool u_shadow_cube[4];  // whether map k holds a point light's six faces
uniform int u_shadow_pcf[4];    // its kernel
uniform bool u_with_environment;
uniform bool u_with_mirror;
#define PYSHADE_WITH_UNLIT u_unlit
#define PYSHADE_ALPHA_MODE u_alpha_mode
#define PYSHADE_WITH_REFLECT_FRESNEL u_reflect_fresnel
#define PYSHADE_WITH_MIRRORED_REPEAT u_texture_mirrored_repeat
#define PYSHADE_WITH_TEXTURED_SPECULAR u_textured_specular
#define PYSHADE_LIGHT_COUNT u_light_count
#define PYSHADE_LIGHT_TYPE(j, light) (light).type
#define PYSHADE_WITH_ATTENUATION u_attenuation
#define PYSHADE_WITH_SPECULAR_PHONG u_specular_phong
#define PYSHADE_WITH_UNGATED_SPECULAR u_ungated_specular
#define PYSHADE_WITH_FRESNEL u_fresnel
#define PYSHADE_WITH_TWO_SIDED u_two_sided
#define PYSHADE_WITH_INFINITE_VIEWER u_infinite_viewer
#endif

#ifndef PYSHADE_NUM_LIGHTS
#define PYSHADE_NUM_LIGHTS 1
#endif
#ifndef PYSHADE_LIGHT_COUNT
#define PYSHADE_LIGHT_COUNT PYSHADE_NUM_LIGHTS
#endif
#ifndef PYSHADE_LIGHT_TYPE
#define PYSHADE_LIGHT_TYPE(j, light) (light).type
#endif
#ifndef PYSHADE_WITH_ATTENUATION
#define PYSHADE_WITH_ATTENUATION true
#endif
#ifndef PYSHADE_WITH_SPECULAR_PHONG
#define PYSHADE_WITH_SPECULAR_PHONG false
#endif
#ifndef PYSHADE_WITH_UNGATED_SPECULAR
#define PYSHADE_WITH_UNGATED_SPECULAR false
#endif
#ifndef PYSHADE_WITH_FRESNEL
#define PYSHADE_WITH_FRESNEL false
#endif
#ifndef PYSHADE_WITH_TWO_SIDED
#define PYSHADE_WITH_TWO_SIDED false
#endif
#ifndef PYSHADE_WITH_INFINITE_VIEWER
#define PYSHADE_WITH_INFINITE_VIEWER false
#endif

#ifndef PYSHADE_WITH_REFLECT_FRESNEL
#define PYSHADE_WITH_REFLECT_FRESNEL false
#endif
#ifndef PYSHADE_WITH_MIRRORED_REPEAT
#define PYSHADE_WITH_MIRRORED_REPEAT false
#endif
#ifndef PYSHADE_WITH_TEXTURED_SPECULAR
#define PYSHADE_WITH_TEXTURED_SPECULAR false
#endif
#ifndef PYSHADE_WITH_UNLIT
#define PYSHADE_WITH_UNLIT false
#endif
#ifndef PYSHADE_ALPHA_MODE
#define PYSHADE_ALPHA_MODE 0
#endif

// The material maps sampled (material_maps.glsl declares a map's sampler where its name
// is defined), the vertex colour's part of rho_s (vertex_colored.glsl declares its uniform
// where the name is defined) and the reflections mixed in (reflected_illumination.glsl
// declares a reflection's inputs where its name is defined).
#ifdef PYSHADE_UBER
#define PYSHADE_EMISSION_MAP u_with_emission_texture
#define PYSHADE_SPECULAR_MAP u_with_specular_texture
#define PYSHADE_OPACITY_MAP u_with_opacity_texture
#define PYSHADE_VERTEX_COLORED_SPECULAR u_with_vertex_colored_specular
#define PYSHADE_ENVIRONMENT_MAP u_with_environment
#define PYSHADE_MIRROR_IMAGE u_with_mirror
#else
#ifdef PYSHADE_WITH_EMISSION_TEXTURE
#define PYSHADE_EMISSION_MAP true
#endif
#ifdef PYSHADE_WITH_SPECULAR_TEXTURE
#define PYSHADE_SPECULAR_MAP true
#endif
#ifdef PYSHADE_WITH_OPACITY_TEXTURE
#define PYSHADE_OPACITY_MAP true
#endif
#ifdef PYSHADE_WITH_VERTEX_COLORED_SPECULAR
#define PYSHADE_VERTEX_COLORED_SPECULAR true
#endif
#ifdef PYSHADE_WITH_ENVIRONMENT
#define PYSHADE_ENVIRONMENT_MAP true
#endif
#ifdef PYSHADE_WITH_MIRROR
#define PYSHADE_MIRROR_IMAGE true
#endif
#endif

// The shadow maps read (map_visibilities.glsl, light_visibilities_at.glsl): room for
// PYSHADE_SHADOW_SLOTS maps, the first PYSHADE_SHADOW_COUNT in use, map k's light
// PYSHADE_SHADOW_LIGHT(k), its kernel PYSHADE_SHADOW_PCF_k and whether it holds six faces
// PYSHADE_SHADOW_CUBE_k: the uniforms in the uber program, the variant's constants where a
// specialised one has shadow maps, undefined where it has none.
#ifdef PYSHADE_UBER
#define PYSHADE_SHADOW_SLOTS 4
#define PYSHADE_SHADOW_COUNT u_shadow_count
#define PYSHADE_SHADOW_LIGHT(k) u_shadow_light[k]
#define PYSHADE_SHADOW_PCF_0 u_shadow_pcf[0]
#define PYSHADE_SHADOW_PCF_1 u_shadow_pcf[1]
#define PYSHADE_SHADOW_PCF_2 u_shadow_pcf[2]
#define PYSHADE_SHADOW_PCF_3 u_shadow_pcf[3]
#define PYSHADE_SHADOW_CUBE_0 u_shadow_cube[0]
#define PYSHADE_SHADOW_CUBE_1 u_shadow_cube[1]
#define PYSHADE_SHADOW_CUBE_2 u_shadow_cube[2]
#define PYSHADE_SHADOW_CUBE_3 u_shadow_cube[3]
#elif defined(PYSHADE_NUM_SHADOWS)
#define PYSHADE_SHADOW_SLOTS PYSHADE_NUM_SHADOWS
#define PYSHADE_SHADOW_COUNT PYSHADE_NUM_SHADOWS
#define PYSHADE_SHADOW_LIGHT(k) PYSHADE_SHADOW_LIGHTS[k]
#endif

#endif
