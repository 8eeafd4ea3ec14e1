/*
features: the switches a program is built with. Each switch is a boolean (or integer)
expression: a constant in a specialised variant, so the compiler folds it and drops the
dead code, or a uniform in the uber program (PYSHADE_UBER), chosen at run time. The
library tests them with plain `if`, so one source serves both.

Switches (pyshade.shaders.ShaderFeatures.defines() writes them):
  PYSHADE_NUM_LIGHTS          size of the light array (the uber program: its maximum)
  PYSHADE_LIGHT_COUNT         lights actually summed (the uber program: u_light_count)
  PYSHADE_LIGHT_TYPE(j, l)    light j's type (specialised: a constant per index)
  PYSHADE_WITH_ATTENUATION         some light is attenuated (else the factor is 1, unevaluated)
  PYSHADE_WITH_SPECULAR_PHONG      mirror-vector specular instead of Blinn's halfway vector
  PYSHADE_WITH_UNGATED_SPECULAR    highlights even where lambert = 0 (the classic ungated form)
  PYSHADE_WITH_FRESNEL             Schlick's Fresnel in place of rho_s
  PYSHADE_WITH_TWO_SIDED           back faces lit with the normal flipped toward the eye
  PYSHADE_WITH_INFINITE_VIEWER     v is the constant view direction
*/
#ifndef PYSHADE_FEATURES
#define PYSHADE_FEATURES

#ifdef PYSHADE_UBER
uniform int u_light_count;
uniform bool u_attenuation;
uniform bool u_specular_phong;
uniform bool u_ungated_specular;
uniform bool u_fresnel;
uniform bool u_two_sided;
uniform bool u_infinite_viewer;
uniform bool u_with_texture;
uniform bool u_texture_mirror;
uniform bool u_textured_specular;
uniform bool u_reflect_fresnel;
#define PYSHADE_WITH_REFLECT_FRESNEL u_reflect_fresnel
#define PYSHADE_WITH_TEXTURE_MIRROR u_texture_mirror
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

#endif
