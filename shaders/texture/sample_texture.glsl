/*
sample_texture: the texture colour at texture coordinates uv, tiled by scale. Mirrored
repeat folds the coordinate into [0, 1] here (1 - |mod(st, 2) - 1|) and the sampler clamps
to the edge, which is what GL's MIRRORED_REPEAT does texel for texel; repeat and clamp
are the sampler's own wrap modes. Twin: pyshade.reference.texture.sample_texture.
*/
#ifndef PYSHADE_SAMPLE_TEXTURE
#define PYSHADE_SAMPLE_TEXTURE

vec4 sample_texture(sampler2D tex, vec2 uv, vec2 scale, bool mirror) {
    vec2 st = uv * scale;
    if (mirror) st = 1.0 - abs(mod(st, 2.0) - 1.0);
    return texture(tex, st);
}

#endif
