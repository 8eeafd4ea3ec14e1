/*
halve.glsl: x / 2, included by ../tone.glsl from beside it.
*/
#ifndef TEST_HALVE
#define TEST_HALVE

float halve(float x) { return 0.5 * x; }

#endif
