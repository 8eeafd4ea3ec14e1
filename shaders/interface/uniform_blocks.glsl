/*
uniform_blocks: the std140 uniform blocks a program (or a host app) binds.
    PyshadeLights   binding 0: Light u_lights[PYSHADE_NUM_LIGHTS] (128 bytes each)
    PyshadeMaterial binding 1: Material u_material (64 bytes)
    PyshadeFrame    binding 2: vec3 u_eye (offset 0), vec3 u_view_direction (16),
                               vec3 u_global_ambient (32); 48 bytes
GLSL 3.30 cannot set a block's binding in the source: bind them by name
(glUniformBlockBinding; moderngl: program["PyshadeLights"].binding = 0).
pyshade.gpu.std140 packs the bytes.
*/
#ifndef PYSHADE_UNIFORM_BLOCKS
#define PYSHADE_UNIFORM_BLOCKS

#include "interface/features.glsl"
#include "interface/light.glsl"
#include "interface/material.glsl"

layout(std140) uniform PyshadeLights {
    Light u_lights[PYSHADE_NUM_LIGHTS];
};

layout(std140) uniform PyshadeMaterial {
    Material u_material;
};

layout(std140) uniform PyshadeFrame {
    vec3 u_eye;
    vec3 u_view_direction;
    vec3 u_global_ambient;
};

#endif
