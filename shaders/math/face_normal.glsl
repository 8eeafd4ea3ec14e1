/*
face_normal: the true normal of triangle (p0, p1, p2), cross(p1 - p0, p2 - p0), whose
direction follows the counter-clockwise front; winding_sign = -1 flips it for a mirroring
transform (negative determinant), which reverses the winding. Not normalised.
Twin: pyshade.reference.lighting.face_normal.
*/
#ifndef PYSHADE_FACE_NORMAL
#define PYSHADE_FACE_NORMAL

vec3 face_normal(vec3 p0, vec3 p1, vec3 p2, float winding_sign) {
    return winding_sign * cross(p1 - p0, p2 - p0);
}

#endif
