/*
light_visibilities: pyshade_visibility[j], the share of light j that reaches the point being
lit (1 without a shadow map), read by illumination() through PYSHADE_LIGHT_VISIBILITY.
Include before illumination.glsl (which otherwise takes every light as fully visible).
*/
#ifndef PYSHADE_LIGHT_VISIBILITIES
#define PYSHADE_LIGHT_VISIBILITIES

#include "interface/features.glsl"

float pyshade_visibility[PYSHADE_NUM_LIGHTS];
#define PYSHADE_LIGHT_VISIBILITY(j) pyshade_visibility[j]

#endif
