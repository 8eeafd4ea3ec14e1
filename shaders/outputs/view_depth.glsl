/*
view_depth: metric depth of a world point P, its distance along the camera's viewing axis,
dot(P - eye, forward) with forward the unit direction from the eye toward the target (the
same for perspective and orthographic cameras, and for off-centre intrinsics).
Twin: pyshade.reference.outputs.view_depth.
*/
#ifndef PYSHADE_VIEW_DEPTH
#define PYSHADE_VIEW_DEPTH

float view_depth(vec3 P, vec3 eye, vec3 forward) {
    return dot(P - eye, forward);
}

#endif
