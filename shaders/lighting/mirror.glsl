/*
mirror: the direction of perfect reflection of s about m, r = -s + 2 m dot(s, m) / |m|^2.
m need not be unit length; a zero normal has no mirror direction and gives the zero
vector. Twin: pyshade.reference.lighting.mirror.
*/
#ifndef PYSHADE_MIRROR
#define PYSHADE_MIRROR

vec3 mirror(vec3 s, vec3 m) {
    float m_squared = dot(m, m);
    if (m_squared == 0.0) return vec3(0.0);
    return -s + 2.0 * m * (dot(s, m) / m_squared);
}

#endif
