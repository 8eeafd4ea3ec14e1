/*
surely_culled: whether GL's face culling, after the geometry stage, is sure to discard
the triangle with clip-space corners p0, p1, p2: its twice signed area on screen (pixels,
counter-clockwise positive; viewport_half = the viewport's size / 2) has the culled sign
(cull_winding = 1: GL culls clockwise faces, GL_BACK; -1: counter-clockwise, GL_FRONT; 0:
no culling) by more than the rasteriser's sub-pixel snapping of the corners (at most
1/512 pixel each, moving the area by under 0.006 per pixel of edge; the margin is 0.1 per
pixel) and float32 rounding could change. A face left in doubt is left to GL.
Skipping a face here saves lighting it (flat shading lights once per face).
Twin: pyshade.plan.culling.surely_culled.
*/
#ifndef PYSHADE_SURELY_CULLED
#define PYSHADE_SURELY_CULLED

bool surely_culled(vec4 p0, vec4 p1, vec4 p2, float cull_winding, vec2 viewport_half) {
    if (cull_winding == 0.0 || min(p0.w, min(p1.w, p2.w)) <= 0.0) return false;
    vec2 a = p0.xy / p0.w * viewport_half;
    vec2 b = p1.xy / p1.w * viewport_half;
    vec2 c = p2.xy / p2.w * viewport_half;
    vec2 e1 = b - a;
    vec2 e2 = c - a;
    float twice_area = e1.x * e2.y - e1.y * e2.x;
    float margin = 0.1 * (length(e1) + length(e2) + length(c - b))
                   + 1e-5 * length(e1) * length(e2);
    return cull_winding * twice_area < -margin;
}

#endif
