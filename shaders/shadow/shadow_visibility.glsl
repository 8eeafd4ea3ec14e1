/*
shadow_visibility: the share of a light that reaches a point, from its shadow map: the
point in the light's clip space (light_clip), its depth less the constant bias compared
with the map (a depth texture compared with <=) at the kernel x kernel texels around it,
averaged (kernel 1: no filtering; more: percentage-closer filtering). Outside the map
the point is lit. This lookup has no NumPy twin of its own: its result is measured against
the exact shadows of pyshade.reference.shadows.exact_visibility (a ray per point).
*/
#ifndef PYSHADE_SHADOW_VISIBILITY
#define PYSHADE_SHADOW_VISIBILITY

float shadow_visibility(sampler2DShadow map, vec4 light_clip, float bias, int kernel,
                        float texel) {
    vec3 coord = light_clip.xyz / light_clip.w * 0.5 + 0.5;
    if (light_clip.w <= 0.0 || any(lessThan(coord, vec3(0.0))) ||
        any(greaterThan(coord, vec3(1.0)))) return 1.0;
    int reach = kernel / 2;
    float lit = 0.0;
    for (int dy = -reach; dy <= reach; ++dy) {
        for (int dx = -reach; dx <= reach; ++dx) {
            vec2 at = coord.xy + vec2(float(dx), float(dy)) * texel;
            lit += texture(map, vec3(at, coord.z - bias));
        }
    }
    return lit / float(kernel * kernel);
}

#endif
