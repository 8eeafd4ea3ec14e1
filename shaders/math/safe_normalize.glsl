/*
safe_normalize: a / |a|, and the zero vector for a zero vector.
The vector is first divided by its largest component: length() of a huge vector
(components past ~1e19) overflows float32 and of a tiny one (below ~1e-19) underflows
to 0, though both have a well-defined direction. A zero vector has no direction;
returning 0 (instead of GLSL's undefined NaN) lets every caller treat "no direction" as
"no light". Twin: pyshade.reference.lighting.safe_normalize.
*/
#ifndef PYSHADE_SAFE_NORMALIZE
#define PYSHADE_SAFE_NORMALIZE

vec3 safe_normalize(vec3 a) {
    float largest = max(max(abs(a.x), abs(a.y)), abs(a.z));
    if (largest == 0.0) return vec3(0.0);
    vec3 scaled = a / largest;
    return scaled / length(scaled);
}

#endif
