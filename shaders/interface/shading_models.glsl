/*
shading_models: the uber program's u_shading values (pyshade.variant.switch_table.SHADING_IDS).
Lit wireframe edges use SHADING_PHONG in line mode.
*/
#ifndef PYSHADE_SHADING_MODELS
#define PYSHADE_SHADING_MODELS

#define SHADING_WIREFRAME 0
#define SHADING_FLAT 1
#define SHADING_GOURAUD 2
#define SHADING_PHONG 3

#endif
