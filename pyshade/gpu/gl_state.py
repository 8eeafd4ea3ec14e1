"""GL state set for a block and restored after it, also when a draw in it raises.

Each helper is a context manager: ``with depth_test(state, "<="): vao.render()`` leaves
the depth test and its function as they were before the block. moderngl cannot read back
the enable flags, the depth function or the blend function, so :class:`GlState` records
them, with the face culled, as pyshade sets them (starting from GL's defaults, or from
:meth:`GlState.frame`'s baseline, which every pass sets first); the state moderngl can
read (polygon offset and mode, colour and depth masks, the bound framebuffer and its
viewport) is read back from moderngl itself.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from contextlib import contextmanager

import moderngl

GL_CLIP_DISTANCE0 = 0x3000  # moderngl names no constant for it
BlendFunc = tuple[int, int, int, int]
# C = a C_src + (1 - a) C_dst and A = a + (1 - a) A_dst.
OVER: BlendFunc = (moderngl.SRC_ALPHA, moderngl.ONE_MINUS_SRC_ALPHA,
                   moderngl.ONE, moderngl.ONE_MINUS_SRC_ALPHA)
_GL_DEFAULT_BLEND: BlendFunc = (moderngl.ONE, moderngl.ZERO, moderngl.ONE, moderngl.ZERO)
_FLAGS = (moderngl.DEPTH_TEST, moderngl.BLEND, moderngl.CULL_FACE)


class GlState:
    """What one context has enabled, as far as moderngl cannot tell: the enable flags
    (depth test, blending, face culling, clip distance 0), the depth and blend
    functions, the face culled."""

    def __init__(self, ctx: moderngl.Context) -> None:
        self.ctx = ctx
        self.enabled: set[int] = set()  # of _FLAGS and GL_CLIP_DISTANCE0: GL starts all off
        self.depth_func = "<"
        self.blend_func: BlendFunc = _GL_DEFAULT_BLEND
        # moderngl reports "front_and_back" before the first set, where GL culls "back".
        self.cull_face = "back"

    def switch(self, flag: int, on: bool) -> None:
        """Enable or disable one flag: DEPTH_TEST, BLEND, CULL_FACE or GL_CLIP_DISTANCE0
        (one at a time: a record of combined moderngl flags could not be undone)."""
        direct = flag == GL_CLIP_DISTANCE0
        if not direct and flag not in _FLAGS:
            raise ValueError(f"GlState records moderngl.DEPTH_TEST, BLEND and CULL_FACE, "
                             f"one at a time, and GL_CLIP_DISTANCE0; got flag {flag!r}")
        if on:
            self.ctx.enable_direct(flag) if direct else self.ctx.enable(flag)
            self.enabled.add(flag)
        else:
            self.ctx.disable_direct(flag) if direct else self.ctx.disable(flag)
            self.enabled.discard(flag)

    def set_depth_func(self, func: str) -> None:
        self.ctx.depth_func = func
        self.depth_func = func

    def set_blend_func(self, func: BlendFunc) -> None:
        self.ctx.blend_func = func  # type: ignore[assignment]
        self.blend_func = func

    def set_cull_face(self, face: str) -> None:
        self.ctx.cull_face = face
        self.cull_face = face

    def frame(self) -> None:
        """The baseline every pass draws from, whatever a host sharing the context set:
        depth test "<" on, no blending (GL's default function), no culling, no clipping,
        filled polygons without offset, and the last vertex's colour for GL_FLAT (GL's
        default, which compatibility mode's flat shading takes)."""
        self.switch(moderngl.DEPTH_TEST, True)
        self.switch(moderngl.BLEND, False)
        self.switch(moderngl.CULL_FACE, False)
        self.set_cull_face("back")
        self.set_depth_func("<")
        self.set_blend_func(_GL_DEFAULT_BLEND)
        self.switch(GL_CLIP_DISTANCE0, False)
        self.ctx.wireframe = False
        self.ctx.polygon_offset = (0.0, 0.0)
        self.ctx.provoking_vertex = moderngl.LAST_VERTEX_CONVENTION

    @contextmanager
    def flag(self, flag: int, on: bool = True) -> Iterator[None]:
        """``flag`` on (or off) for the block, then as it was."""
        was = flag in self.enabled
        self.switch(flag, on)
        try:
            yield
        finally:
            self.switch(flag, was)


@contextmanager
def depth_test(state: GlState, func: str = "<") -> Iterator[None]:
    """The depth test on with ``func`` for the block."""
    was = state.depth_func
    with state.flag(moderngl.DEPTH_TEST):
        state.set_depth_func(func)
        try:
            yield
        finally:
            state.set_depth_func(was)


@contextmanager
def blending(state: GlState, func: BlendFunc = OVER) -> Iterator[None]:
    """Blending on with ``func`` (default: "over", see :data:`OVER`) for the block."""
    was = state.blend_func
    with state.flag(moderngl.BLEND):
        state.set_blend_func(func)
        try:
            yield
        finally:
            state.set_blend_func(was)


@contextmanager
def face_culling(state: GlState, face: str = "back") -> Iterator[None]:
    """Culling of ``face`` ("back", "front", "front_and_back") for the block."""
    was = state.cull_face
    with state.flag(moderngl.CULL_FACE):
        state.set_cull_face(face)
        try:
            yield
        finally:
            state.set_cull_face(was)


@contextmanager
def clip_distance(state: GlState) -> Iterator[None]:
    """gl_ClipDistance[0] clips for the block (a pass drawn against a plane)."""
    with state.flag(GL_CLIP_DISTANCE0):
        yield


@contextmanager
def polygon_offset(ctx: moderngl.Context, factor: float, units: float) -> Iterator[None]:
    """Depths pushed back by ``factor`` x slope + ``units`` x the smallest step."""
    was = ctx.polygon_offset
    ctx.polygon_offset = (factor, units)
    try:
        yield
    finally:
        ctx.polygon_offset = was


@contextmanager
def wireframe(ctx: moderngl.Context) -> Iterator[None]:
    """Triangles drawn as their edges (polygon mode GL_LINE) for the block."""
    was = ctx.wireframe
    ctx.wireframe = True
    try:
        yield
    finally:
        ctx.wireframe = was


def set_color_mask(fbo: moderngl.Framebuffer, writes: Sequence[bool]) -> None:
    """Enable or disable writes per colour attachment."""
    masks = [(write,) * 4 for write in writes]
    # moderngl wants one tuple for one attachment and a list of tuples for several (its
    # stub only knows the first form).
    fbo.color_mask = masks[0] if len(masks) == 1 else masks  # type: ignore[assignment]
    fbo.use()  # moderngl applies the mask to draw calls when the framebuffer is bound


@contextmanager
def color_writes(fbo: moderngl.Framebuffer, writes: Sequence[bool]) -> Iterator[None]:
    """Writes to each colour attachment of ``fbo`` on or off for the block."""
    was = fbo.color_mask
    set_color_mask(fbo, writes)
    try:
        yield
    finally:
        fbo.color_mask = was
        fbo.use()


@contextmanager
def depth_writes(fbo: moderngl.Framebuffer, on: bool) -> Iterator[None]:
    """Depth writes into ``fbo`` on or off for the block (the test stays as it is)."""
    was = fbo.depth_mask
    fbo.depth_mask = on
    fbo.use()
    try:
        yield
    finally:
        fbo.depth_mask = was
        fbo.use()


def released(fbo: moderngl.Framebuffer) -> bool:
    # The framebuffer bound before may since have been released (a cache evicted it).
    return isinstance(fbo.mglo, moderngl.InvalidObject)


@contextmanager
def drawing_into(ctx: moderngl.Context, fbo: moderngl.Framebuffer,
                 viewport: tuple[int, int, int, int] | None = None) -> Iterator[None]:
    """``fbo`` bound (with ``viewport``, default its whole size) for the block; then the
    framebuffer bound before, with its viewport."""
    previous = ctx.fbo if ctx.fbo is not None and not released(ctx.fbo) else None
    previous_viewport = previous.viewport if previous is not None else None
    was = fbo.viewport
    fbo.use()
    if viewport is not None:
        fbo.viewport = viewport
    try:
        yield
    finally:
        if viewport is not None:
            fbo.viewport = was
        if previous is not None and previous is not fbo and not released(previous):
            previous.use()
            if previous_viewport is not None:
                previous.viewport = previous_viewport
