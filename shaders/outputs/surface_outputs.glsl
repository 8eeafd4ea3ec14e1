/*
surface_outputs: the data attachments a fragment stage writes besides its colour.
With PYSHADE_OUTPUT_PLAN only the outputs asked for, each at the attachment its define
names (pyshade.plan.outputs.OutputPlan assigns them): PYSHADE_OUT_DEPTH (metric depth,
view_depth; with PYSHADE_VERTEX_VIEW_DEPTH the stage's v_view_depth, view_depth at the
vertices interpolated, which is the same affine function of the position),
PYSHADE_OUT_NORMAL (the unit normal, safe_normalize of the interpolated one),
PYSHADE_OUT_POSITION (world position), PYSHADE_OUT_MASK (object id + 1, a float that holds
integers exactly to 2^24), PYSHADE_OUT_UV (texture coordinates), PYSHADE_OUT_ALBEDO (the
unlit base colour the caller passes, surface_albedo). Without it,
the three raw planes tests evaluate the NumPy twin on: position and object id + 1, the
interpolated normal and primitive id, uv and the first shadowed light's visibility.
Background values are the attachments' clear value, 0.
*/
#ifndef PYSHADE_SURFACE_OUTPUTS_GLSL
#define PYSHADE_SURFACE_OUTPUTS_GLSL

#include "interface/features.glsl"
#include "interface/uniform_blocks.glsl"
#include "math/safe_normalize.glsl"
#include "outputs/view_depth.glsl"

#ifdef PYSHADE_OUTPUT_PLAN
#ifdef PYSHADE_OUT_DEPTH
layout(location = PYSHADE_OUT_DEPTH) out float out_depth;
#endif
#ifdef PYSHADE_OUT_NORMAL
layout(location = PYSHADE_OUT_NORMAL) out vec4 out_normal;
#endif
#ifdef PYSHADE_OUT_POSITION
layout(location = PYSHADE_OUT_POSITION) out vec4 out_position;
#endif
#ifdef PYSHADE_OUT_MASK
layout(location = PYSHADE_OUT_MASK) out float out_mask;
#endif
#ifdef PYSHADE_OUT_UV
layout(location = PYSHADE_OUT_UV) out vec2 out_uv;
#endif
#ifdef PYSHADE_OUT_ALBEDO
layout(location = PYSHADE_OUT_ALBEDO) out vec4 out_albedo;
#endif
#else
layout(location = 1) out vec4 out_position;
layout(location = 2) out vec4 out_normal;
layout(location = 3) out vec4 out_uv;
#endif

void surface_outputs(vec3 position, vec3 normal, int object_id, vec2 uv, float visibility,
                     vec3 albedo) {
#ifdef PYSHADE_OUTPUT_PLAN
#ifdef PYSHADE_OUT_DEPTH
#ifdef PYSHADE_VERTEX_VIEW_DEPTH
    out_depth = v_view_depth;
#else
    out_depth = view_depth(position, u_eye, -u_view_direction);
#endif
#endif
#ifdef PYSHADE_OUT_NORMAL
    out_normal = vec4(safe_normalize(normal), 0.0);
#endif
#ifdef PYSHADE_OUT_POSITION
    out_position = vec4(position, 1.0);
#endif
#ifdef PYSHADE_OUT_MASK
    out_mask = float(object_id + 1);
#endif
#ifdef PYSHADE_OUT_UV
    out_uv = uv;
#endif
#ifdef PYSHADE_OUT_ALBEDO
    out_albedo = vec4(albedo, 1.0);
#endif
#else
    out_position = vec4(position, float(object_id + 1));
    out_normal = vec4(normal, float(gl_PrimitiveID));
    out_uv = vec4(uv, visibility, 0.0);
#endif
}

#endif
