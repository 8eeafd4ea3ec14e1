/*
Presenting an sRGB scene's image in a window, fragment stage: the float image's texel
under the pixel (no filtering: the image has the window's size), clamped to [0, 1] as an
8-bit target clamps, then sRGB-encoded; the window's 8-bit framebuffer rounds it.
*/
#include "outputs/encode_srgb.glsl"

uniform sampler2D u_image;

out vec4 frag_color;

void main() {
    vec4 texel = clamp(texelFetch(u_image, ivec2(gl_FragCoord.xy), 0), 0.0, 1.0);
    frag_color = vec4(encode_srgb(texel.rgb), texel.a);
}
