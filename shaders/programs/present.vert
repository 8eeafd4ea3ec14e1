/*
Presenting a rendered image in a window, vertex stage: one triangle that covers the
viewport (corners (-1,-1), (3,-1), (-1,3) from gl_VertexID; no vertex buffer).
*/
void main() {
    vec2 corner = vec2(float((gl_VertexID & 1) << 2), float((gl_VertexID & 2) << 1)) - 1.0;
    gl_Position = vec4(corner, 0.0, 1.0);
}
