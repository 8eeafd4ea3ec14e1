/*
surface_alpha: the coverage of a surface point,
    alpha = opacity x texel alpha x opacity texel (its first channel) x vertex alpha,
each factor 1 where the material or mesh has none. Twin:
pyshade.reference.lighting.surface_alpha.
*/
#ifndef PYSHADE_SURFACE_ALPHA
#define PYSHADE_SURFACE_ALPHA

float surface_alpha(float opacity, float texel_alpha, float opacity_texel,
                    float vertex_alpha) {
    return opacity * texel_alpha * opacity_texel * vertex_alpha;
}

#endif
