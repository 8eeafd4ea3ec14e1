/*
stages.glsl: a result of 48 words, more than the fragment stage's eight RGBA32UI targets
hold (for tests/compare/test_glsl_stages.py).
*/

mat4[3] three_identities(mat4 m[3]) { return m; }
