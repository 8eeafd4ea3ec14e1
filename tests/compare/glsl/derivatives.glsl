/*
derivatives.glsl: a screen-space derivative, which only the fragment stage has (for
tests/compare/test_glsl_stages.py).
*/

float screen_slope(float x) { return dFdx(x) + dFdy(x); }
