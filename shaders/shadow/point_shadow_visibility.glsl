/*
point_shadow_visibility: the share of a point light that reaches a point, from the light's
six-face shadow map. The six faces of the cube around the light are kept in one 2D depth
texture, a 3 x 2 grid of tiles (face f at column f % 3, row f / 3), as three.js keeps its
point-light shadows, so every shadow map is a sampler2DShadow. from_light is the point
less the light's position, depth_range the faces' near and far planes. The face and (s, t)
are the cube map's (cube_face_coordinates); the reference depth is what that face's
90-degree perspective gives the point, less the constant bias; the PCF kernel's samples
are kept inside the face. Nearer than the near plane or past the far one: lit.
Like shadow_visibility it is measured against exact ray-cast shadows, not a line twin;
its geometry (face, projection) is pyshade.reference.shadows.point_shadow_coordinates.
*/
#ifndef PYSHADE_POINT_SHADOW_VISIBILITY
#define PYSHADE_POINT_SHADOW_VISIBILITY

#include "texture/cube_face_coordinates.glsl"

float point_shadow_visibility(sampler2DShadow atlas, vec3 from_light, vec2 depth_range,
                              float bias, int kernel, float texel) {
    vec3 face = cube_face_coordinates(from_light);
    vec3 a = abs(from_light);
    float major = max(max(a.x, a.y), a.z);
    float near = depth_range.x;
    float far = depth_range.y;
    if (major < near || major > far) return 1.0;
    float depth = ((far + near) / (far - near) - 2.0 * far * near / ((far - near) * major))
                  * 0.5 + 0.5;
    vec2 tile = vec2(mod(face.z, 3.0), floor(face.z / 3.0));
    int reach = kernel / 2;
    float lit = 0.0;
    for (int dy = -reach; dy <= reach; ++dy) {
        for (int dx = -reach; dx <= reach; ++dx) {
            vec2 st = clamp(face.xy + vec2(float(dx), float(dy)) * texel, 0.5 * texel,
                            1.0 - 0.5 * texel);
            lit += texture(atlas, vec3((tile + st) / vec2(3.0, 2.0), depth - bias));
        }
    }
    return lit / float(kernel * kernel);
}

#endif
