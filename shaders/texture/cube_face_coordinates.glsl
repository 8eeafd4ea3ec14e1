/*
cube_face_coordinates: where direction d meets a cube map, by GL's rule (OpenGL 3.3,
table 3.23): the face of d's largest component, 0..5 for +x, -x, +y, -y, +z, -z (ties go
to x, then y), and the other two components over it mapped to [0, 1]:
    +x: (-z, -y)  -x: (+z, -y)  +y: (+x, +z)  -y: (+x, -z)  +z: (+x, -y)  -z: (-x, -y)
Returns (s, t, face). Twin: pyshade.reference.environment.cube_face_coordinates.
*/
#ifndef PYSHADE_CUBE_FACE_COORDINATES
#define PYSHADE_CUBE_FACE_COORDINATES

vec3 cube_face_coordinates(vec3 d) {
    vec3 a = abs(d);
    float major;
    float face;
    vec2 st;
    if (a.x >= a.y && a.x >= a.z) {
        major = a.x;
        face = d.x > 0.0 ? 0.0 : 1.0;
        st = d.x > 0.0 ? vec2(-d.z, -d.y) : vec2(d.z, -d.y);
    } else if (a.y >= a.z) {
        major = a.y;
        face = d.y > 0.0 ? 2.0 : 3.0;
        st = d.y > 0.0 ? vec2(d.x, d.z) : vec2(d.x, -d.z);
    } else {
        major = a.z;
        face = d.z > 0.0 ? 4.0 : 5.0;
        st = d.z > 0.0 ? vec2(d.x, -d.y) : vec2(-d.x, -d.y);
    }
    return vec3((st / major + 1.0) * 0.5, face);
}

#endif
