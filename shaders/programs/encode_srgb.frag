/*
The output-encoding pass, fragment stage: each pixel of the linear float image (already
resolved from MSAA, so samples were averaged in linear light) clamped to [0, 1], its
colour sRGB-encoded, alpha kept; written to an 8-bit target, whose conversion rounds
encode(clamp(I)) * 255 to the nearest integer.
*/
#include "outputs/encode_srgb.glsl"

uniform sampler2D u_linear;

layout(location = 0) out vec4 out_color;

void main() {
    vec4 linear = clamp(texelFetch(u_linear, ivec2(gl_FragCoord.xy), 0), 0.0, 1.0);
    out_color = vec4(encode_srgb(linear.rgb), linear.a);
}
