/*
gl21_color_interpolation: how compatibility mode's lit colours cross a triangle, as
glShadeModel sets it. GL_SMOOTH (default): interpolated from the three vertices. GL_FLAT
(PYSHADE_GL21_FLAT): the provoking vertex's colours for the whole triangle, `flat`
varyings; the renderer sets GL's last-vertex convention explicitly (glProvokingVertex),
so the provoking vertex of a GL_TRIANGLES triangle is its third, as in OpenGL 2.1.
Used as the qualifier of the colour varyings in both stages of programs/gl21_gouraud.
Twin: pyshade.reference.gl21.gl21_flat_color.
*/
#ifndef PYSHADE_GL21_COLOR_INTERPOLATION
#define PYSHADE_GL21_COLOR_INTERPOLATION

#include "interface/features.glsl"

#ifdef PYSHADE_GL21_FLAT
#define PYSHADE_GL21_COLOR flat
#else
#define PYSHADE_GL21_COLOR smooth
#endif

#endif
