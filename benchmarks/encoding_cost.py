"""What sRGB output costs: a frame rendered linear (RGBA8), sRGB (float32 target + the GPU
encoding pass + RGBA8 readback), float32 (linear, 16 bytes a pixel read back), and sRGB
encoded in NumPy from the float32 frame (the alternative the pass replaces).

    .venv/bin/python benchmarks/encoding_cost.py [--frames 30] [--scene scenes/showcase.toml]

Median whole-frame times (draw + readback), interleaved in one run, and their ratios to
linear.
Then the exactness that decided the design: 65,536 evenly spaced linear values written
through an sRGB framebuffer (GL_SRGB8_ALPHA8 + GL_FRAMEBUFFER_SRGB, the driver's encoding)
and through pyshade's GLSL encode_srgb, each against round(encode_srgb(x) * 255) in
float64.
"""

from __future__ import annotations

import argparse
import statistics
import time
from collections.abc import Callable

import moderngl
import numpy as np

from pyshade.compare.glsl_eval import run_glsl_function
from pyshade.outputs.encoding import quantize
from pyshade.render import Renderer, get_renderer
from pyshade.scene import Scene, load_scene

GL_SRGB8_ALPHA8 = 0x8C43
GL_FRAMEBUFFER_SRGB = 0x8DB9
RAMP_VERTEX = """#version 330 core
void main() {
    vec2 corner = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
"""
# Pixel (x, y) of a 1024 x 64 image holds the linear value (1024 y + x) / 65535.
RAMP_FRAGMENT = """#version 330 core
out vec4 out_color;
void main() {
    float x = (floor(gl_FragCoord.y) * 1024.0 + floor(gl_FragCoord.x)) / 65535.0;
    out_color = vec4(x, x, x, 1.0);
}
"""


def ramp() -> np.ndarray:
    return np.arange(65536, dtype=np.float64) / 65535.0


def exact_levels(values: np.ndarray) -> np.ndarray:
    return quantize(np.stack([values] * 3, axis=-1), "srgb")[:, 0].astype(int)


def srgb_framebuffer_levels(renderer: Renderer) -> np.ndarray:
    """The ramp as the driver's sRGB framebuffer encodes it."""
    ctx = renderer.ctx
    with renderer.current():
        program = ctx.program(vertex_shader=RAMP_VERTEX, fragment_shader=RAMP_FRAGMENT)
        texture = ctx.texture((1024, 64), 4, internal_format=GL_SRGB8_ALPHA8)
        framebuffer = ctx.framebuffer(color_attachments=[texture])
        vertex_array = ctx.vertex_array(program, [])
        framebuffer.use()
        framebuffer.viewport = (0, 0, 1024, 64)
        ctx.disable(moderngl.DEPTH_TEST | moderngl.BLEND | moderngl.CULL_FACE)
        ctx.enable_direct(GL_FRAMEBUFFER_SRGB)
        vertex_array.render(moderngl.TRIANGLES, vertices=3)
        ctx.disable_direct(GL_FRAMEBUFFER_SRGB)
        data = framebuffer.read(components=4)
        for thing in (vertex_array, framebuffer, texture, program):
            thing.release()
    return np.frombuffer(data, np.uint8).reshape(-1, 4)[:, 0].astype(int)


def glsl_levels(renderer: Renderer) -> np.ndarray:
    """The ramp through shaders/outputs/encode_srgb.glsl, rounded as the 8-bit target does."""
    values = np.stack([ramp()] * 3, axis=-1).astype(np.float32)
    encoded = run_glsl_function("outputs/encode_srgb.glsl", "encode_srgb", "vec3",
                                {"linear": ("vec3", values)}, backend=renderer.backend)
    return np.round(encoded[:, 0].astype(np.float64) * 255).astype(int)


def medians_ms(works: dict[str, Callable[[], object]], frames: int) -> dict[str, float]:
    """Median times of several works, interleaved frame by frame (load drift hits all)."""
    for work in works.values():
        work()  # compile, allocate
    times: dict[str, list[float]] = {name: [] for name in works}
    for _ in range(frames):
        for name, work in works.items():
            started = time.perf_counter()
            work()
            times[name].append(time.perf_counter() - started)
    return {name: 1000 * statistics.median(values) for name, values in times.items()}


def frame_works(renderer: Renderer, scene: Scene) -> dict[str, Callable[[], object]]:
    return {
        "linear": lambda: renderer.render(scene),
        "srgb": lambda: renderer.render(scene, encoding="srgb"),
        "float32": lambda: renderer.render(scene, dtype="float32"),
        "numpy": lambda: quantize(renderer.render(scene, dtype="float32").color, "srgb"),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--frames", type=int, default=30)
    parser.add_argument("--scene", default="scenes/showcase.toml")
    parser.add_argument("--backend", default=None)
    args = parser.parse_args()
    renderer = get_renderer(args.backend)
    print(f"{args.scene}, {renderer.backend}, median of {args.frames} frames")
    print("| size | linear 8-bit | sRGB 8-bit (GPU pass) | float32 | sRGB from float32 in NumPy |")
    print("|---|---|---|---|---|")
    for size in ((256, 256), (1024, 1024)):
        scene = load_scene(args.scene).with_size(size)
        ms = medians_ms(frame_works(renderer, scene), args.frames)
        cells = [f"{ms['linear']:.2f} ms"] + [f"{ms[k]:.2f} ms ({ms[k] / ms['linear']:.2f}x)"
                                              for k in ("srgb", "float32", "numpy")]
        print(f"| {size[0]}x{size[1]} | " + " | ".join(cells) + " |")
    exact = exact_levels(ramp())
    for name, levels in (("sRGB framebuffer (driver)", srgb_framebuffer_levels(renderer)),
                         ("pyshade encode_srgb.glsl", glsl_levels(renderer))):
        wrong = levels != exact
        print(f"{name}: {int(wrong.sum())} of {exact.size} ramp values off the exact level "
              f"(at most {int(np.abs(levels - exact).max())})")


if __name__ == "__main__":
    main()
