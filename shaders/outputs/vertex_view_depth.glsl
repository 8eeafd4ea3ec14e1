/*
vertex_view_depth: whether a vertex-lit stage (Gouraud) carries the metric depth to the
fragment stage as one float, view_depth at each vertex, instead of the world position.
view_depth is affine in the position, and perspective-correct interpolation of an affine
function of the position is that function of the interpolated position, so the values
are the same but for float rounding; one interpolated float costs llvmpipe less than
three (a plane equation per triangle and varying, an interpolation per fragment). Only
where nothing else reads the position per fragment: an output plan asking for depth and
not for the position, no shadow lookups.
Twin: pyshade.reference.image (the depth plane, from the interpolated position).
*/
#ifndef PYSHADE_VERTEX_VIEW_DEPTH_GLSL
#define PYSHADE_VERTEX_VIEW_DEPTH_GLSL

#include "interface/features.glsl"

#if defined(PYSHADE_OUTPUT_PLAN) && defined(PYSHADE_OUT_DEPTH)
#if !defined(PYSHADE_OUT_POSITION) && !defined(PYSHADE_NUM_SHADOWS)
#define PYSHADE_VERTEX_VIEW_DEPTH
#endif
#endif

#endif
