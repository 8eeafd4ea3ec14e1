/*
tone.glsl: a user's file that includes pyshade's library (lighting/lambert.glsl) and a
file of its own beside it (helpers/halve.glsl), for tests/compare/test_glsl_files.py.
*/
#include "lighting/lambert.glsl"
#include "helpers/halve.glsl"

float half_lambert(vec3 s, vec3 m) { return halve(lambert(s, m)); }
