"""Running an evaluation shader: compile (cached on the renderer), upload the rows' words,
draw / capture / dispatch, read the raw words back. Every GL object made for a call is
released before it returns."""

from __future__ import annotations

import math

import moderngl
import numpy as np
import numpy.typing as npt

from ...errors import ShaderCompileError
from ...gpu import gl_state
from ...gpu.registry import Cache
from ...render.renderer import Renderer
from ...variant.source import AssembledSource, map_compile_log
from .source import COMPUTE_GROUP, FULL_SCREEN_VERTEX, Argument
from .textures import upload

# Compiled evaluation programs by stage and source, in a cache of the renderer's registry:
# released with the renderer and counted in its live_objects (oldest evicted past 64).
_MAX_PROGRAMS = 64
_MAX_GROUPS = 65535  # GL's guaranteed work group count along one axis
Program = moderngl.Program | moderngl.ComputeShader


def _release(program: Program) -> None:
    program.release()


def _programs(renderer: Renderer) -> Cache[str, Program]:
    return renderer.caches.ensure(
        "glsl_eval_programs", lambda: Cache("glsl_eval_programs", _release, policy="fifo",
                                            limit=_MAX_PROGRAMS))


def program(renderer: Renderer, stage: str, source: AssembledSource, chunks: int) -> Program:
    """The compiled program of ``source`` for ``stage``; compile errors name the files."""
    def build() -> Program:
        ctx = renderer.ctx
        try:
            if stage == "compute":
                return ctx.compute_shader(source.text)
            if stage == "vertex":
                return ctx.program(vertex_shader=source.text,
                                   varyings=tuple(f"out_{k}" for k in range(chunks)))
            return ctx.program(vertex_shader=FULL_SCREEN_VERTEX, fragment_shader=source.text)
        except moderngl.Error as exc:
            raise ShaderCompileError(f"GLSL compile/link failed ({stage} stage):\n"
                                     f"{map_compile_log(str(exc), source)}") from None

    return _programs(renderer).use_or_add(f"{stage}\n{source.text}", build)


def row_width(count: int, texels: int, max_size: int) -> int:
    """Rows per texture line: at most 1024, and ``texels`` per row must fit a line."""
    return max(1, min(count, 1024, max_size // max(texels, 1)))


def run(renderer: Renderer, stage: str, compiled: Program, arguments: list[Argument],
        words: dict[str, npt.NDArray[np.uint32]], count: int, chunks: int
        ) -> npt.NDArray[np.uint32]:
    """Evaluate ``count`` rows; (count, chunks * 4) uint32, each row's output words."""
    ctx = renderer.ctx
    texels = max([a.texels() for a in arguments if a.fetched] or [1])
    width = row_width(count, texels, int(ctx.info["GL_MAX_TEXTURE_SIZE"]))
    height = math.ceil(count / width)
    resources: list[object] = []
    try:
        unit = 0
        texture: moderngl.Texture | moderngl.TextureCube
        for arg in arguments:
            if arg.fetched:
                padded = np.zeros((height * width, arg.texels() * 4), np.uint32)
                padded[:count, :words[arg.name].shape[1]] = words[arg.name]
                texture = ctx.texture((width * arg.texels(), height), 4, padded.tobytes(),
                                      dtype="u4")
                texture.filter = (moderngl.NEAREST, moderngl.NEAREST)
                name = f"u_arg_{arg.name}"
            elif arg.sampler is not None and arg.texture is not None:
                texture = upload(ctx, arg.sampler, arg.texture, f"argument {arg.name!r}")
                name = arg.name if _has(compiled, arg.name) else f"a_{arg.name}"
            else:
                continue
            resources.append(texture)
            texture.use(unit)
            _set(compiled, name, unit)
            unit += 1
        _set(compiled, "u_row_width", width)
        if stage == "fragment":
            return _fragment(renderer, compiled, width, height, count, chunks, resources)
        if stage == "vertex":
            return _vertex(renderer, compiled, count, chunks, resources)
        return _compute(ctx, compiled, count, chunks, resources)
    finally:
        for resource in reversed(resources):
            resource.release()  # type: ignore[attr-defined]


def _has(compiled: Program, name: str) -> bool:
    return isinstance(compiled.get(name, None), moderngl.Uniform)


def _set(compiled: Program, name: str, value: int) -> None:
    member = compiled.get(name, None)
    if isinstance(member, moderngl.Uniform):  # an unused argument is optimised away
        member.value = value


def _fragment(renderer: Renderer, compiled: Program, width: int, height: int, count: int,
              chunks: int, resources: list[object]) -> npt.NDArray[np.uint32]:
    ctx = renderer.ctx
    targets = [ctx.texture((width, height), 4, dtype="u4") for _ in range(chunks)]
    resources += targets
    framebuffer = ctx.framebuffer(color_attachments=targets)
    vao = ctx.vertex_array(compiled, [])  # type: ignore[arg-type]
    resources += [framebuffer, vao]
    state = renderer.gl_state
    with gl_state.drawing_into(ctx, framebuffer, (0, 0, width, height)), \
            state.flag(moderngl.DEPTH_TEST, False), state.flag(moderngl.BLEND, False):
        vao.render(moderngl.TRIANGLES, vertices=3)
    parts = [np.frombuffer(framebuffer.read(components=4, dtype="u4", attachment=k),
                           np.uint32).reshape(-1, 4)[:count] for k in range(chunks)]
    return np.concatenate(parts, axis=1)


def _vertex(renderer: Renderer, compiled: Program, count: int, chunks: int,
            resources: list[object]) -> npt.NDArray[np.uint32]:
    ctx = renderer.ctx
    captured = ctx.buffer(reserve=count * chunks * 16)
    vao = ctx.vertex_array(compiled, [])  # type: ignore[arg-type]
    # Mesa refuses a draw without a complete framebuffer even with rasterising off (EGL's
    # surfaceless context has none), so a 1 x 1 target is bound though nothing reaches it.
    pixel = ctx.texture((1, 1), 4, dtype="u4")
    framebuffer = ctx.framebuffer(color_attachments=[pixel])
    resources += [captured, vao, pixel, framebuffer]
    with gl_state.drawing_into(ctx, framebuffer, (0, 0, 1, 1)):
        vao.transform(captured, mode=moderngl.POINTS, vertices=count)
    return np.frombuffer(captured.read(), np.uint32).reshape(count, chunks * 4).copy()


def _compute(ctx: moderngl.Context, compiled: Program, count: int, chunks: int,
             resources: list[object]) -> npt.NDArray[np.uint32]:
    assert isinstance(compiled, moderngl.ComputeShader)
    results = ctx.buffer(reserve=count * chunks * 16)
    resources.append(results)
    results.bind_to_storage_buffer(0)
    groups = math.ceil(count / COMPUTE_GROUP)
    along_x = min(groups, _MAX_GROUPS)
    _set(compiled, "u_rows", count)
    _set(compiled, "u_row_stride", along_x * COMPUTE_GROUP)
    compiled.run(along_x, math.ceil(groups / along_x))
    ctx.memory_barrier()
    return np.frombuffer(results.read(), np.uint32).reshape(count, chunks * 4).copy()
