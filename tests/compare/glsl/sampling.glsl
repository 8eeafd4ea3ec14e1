/*
sampling.glsl: one texture lookup per sampler kind, for tests/compare/test_glsl_textures.py.
*/

vec4 at_lod(sampler2D tex, vec2 uv, float lod) { return textureLod(tex, uv, lod); }
vec4 cube_at(samplerCube cube, vec3 direction) { return texture(cube, direction); }
float lit_fraction(sampler2DShadow depths, vec3 position) { return texture(depths, position); }
