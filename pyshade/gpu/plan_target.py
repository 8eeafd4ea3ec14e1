"""A render target holding exactly an output plan's attachments, and its readback.

A :class:`PlanTarget` holds the attachments of a :class:`~pyshade.plan.outputs.OutputPlan`
and preallocated staging arrays; :meth:`PlanTarget.read` reads exactly the planned planes,
one ``glReadPixels`` each, and hands back top-row-first copies (:func:`finish_planes`);
:meth:`PlanTarget.read_inverted` reads them top row first (GL_MESA_pack_invert) straight
into the arrays handed out, where the driver can.
Every conversion is a whole-plane NumPy operation; nothing loops over pixels in Python.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import moderngl
import numpy as np
import numpy.typing as npt

from ..errors import RenderError
from ..plan.outputs import OutputPlan, PlanKey
from ..variant.output_layout import ATTACHMENTS, RAW_SURFACE_PLANES
from .output_arrays import OutputArrays

_GL_DTYPES = {"uint8": "f1", "float16": "f2", "float32": "f4"}
_NUMPY_DTYPES = {"uint8": np.uint8, "float16": np.float16, "float32": np.float32}



def plan_target_bytes(key: PlanKey) -> int:
    """GPU bytes of a plan's target: colour and data attachments and depth per sample,
    plus the single-sample resolve buffer with MSAA."""
    colour = 4 * np.dtype(_NUMPY_DTYPES[key.dtype]).itemsize
    data = sum(4 * ATTACHMENTS[name][1] for name in key.data)
    resolve = colour if key.samples else 0
    return key.width * key.height * ((colour + data + 4) * max(key.samples, 1) + resolve)


@dataclass
class PlanTarget:
    """A render target holding exactly a plan's attachments, with staging arrays."""

    key: PlanKey
    framebuffer: moderngl.Framebuffer
    attachments: list[moderngl.Renderbuffer]
    resolve: moderngl.Framebuffer | None
    staging: dict[str, npt.NDArray[np.generic]] = field(default_factory=dict)
    # The colour attachment alone, for copies that take single-attachment framebuffers
    # (the sRGB pass): made on first use, kept and released with the target.
    colour_view: moderngl.Framebuffer | None = None
    # planes() by output plan: a dataset reads the same planes every view.
    read_lists: dict[OutputPlan, list[tuple[str, moderngl.Framebuffer, int, int, str]]] = \
        field(default_factory=dict)
    # The frames' planes, copied into arrays of earlier frames nothing refers to any more.
    outputs: OutputArrays = field(default_factory=OutputArrays)

    @classmethod
    def create(cls, ctx: moderngl.Context, key: PlanKey) -> PlanTarget:
        size = (key.width, key.height)
        gl_dtype = _GL_DTYPES[key.dtype]
        created: list[moderngl.Renderbuffer] = []
        framebuffers: list[moderngl.Framebuffer] = []  # released first when a later one fails
        try:
            colour = [ctx.renderbuffer(size, 4, samples=key.samples, dtype=gl_dtype)]
            colour += [ctx.renderbuffer(size, ATTACHMENTS[name][1], samples=key.samples,
                                        dtype="f4") for name in key.data]
            created += colour
            depth = ctx.depth_renderbuffer(size, samples=key.samples)
            created.append(depth)
            framebuffer = ctx.framebuffer(color_attachments=colour, depth_attachment=depth)
            framebuffers.append(framebuffer)
            resolve = None
            if key.samples:
                single = ctx.renderbuffer(size, 4, dtype=gl_dtype)
                created.append(single)
                resolve = ctx.framebuffer(color_attachments=[single])
        except moderngl.Error as exc:
            for framebuffer_made in framebuffers:
                framebuffer_made.release()
            for renderbuffer in created:
                renderbuffer.release()
            raise RenderError(f"could not allocate a {key.width}x{key.height} render target "
                              f"({key.dtype}, {key.samples} samples, outputs "
                              f"{', '.join(key.data) or 'colour'}): {exc}; choose a smaller "
                              "size") from None
        staging: dict[str, npt.NDArray[np.generic]] = {
            "color": np.empty((key.height, key.width, 4), _NUMPY_DTYPES[key.dtype])}
        for name in key.data:
            staging[name] = np.empty((key.height, key.width, ATTACHMENTS[name][0]),
                                     np.float32)
        staging["window_depth"] = np.empty((key.height, key.width), np.float32)
        return cls(key, framebuffer, created, resolve, staging)

    @property
    def read_framebuffer(self) -> moderngl.Framebuffer:
        """What colour is read from: the resolved copy with MSAA."""
        return self.resolve if self.resolve is not None else self.framebuffer

    def colour_framebuffer(self, ctx: moderngl.Context) -> moderngl.Framebuffer:
        """The read colour as a framebuffer of that one attachment."""
        source = self.read_framebuffer
        if len(source.color_attachments) == 1:
            return source
        if self.colour_view is None:
            self.colour_view = ctx.framebuffer(color_attachments=[source.color_attachments[0]])
        return self.colour_view

    @property
    def objects(self) -> int:
        """GL objects held: framebuffers and renderbuffers."""
        return (1 + len(self.attachments) + (self.resolve is not None)
                + (self.colour_view is not None))

    def resolve_samples(self, ctx: moderngl.Context) -> None:
        if self.resolve is not None:
            ctx.copy_framebuffer(self.resolve, self.framebuffer)

    def planes(self, plan: OutputPlan) -> list[tuple[str, moderngl.Framebuffer, int, int, str]]:
        """(name, framebuffer, attachment, components, GL dtype) of each plane to read."""
        held = self.read_lists.get(plan)
        if held is not None:
            return held
        planes = []
        if plan.color:
            planes.append(("color", self.read_framebuffer, 0, 4, _GL_DTYPES[self.key.dtype]))
        for name in plan.attachments:
            planes.append((name, self.framebuffer, plan.location(name),
                           ATTACHMENTS[name][0], "f4"))
        if plan.window_depth:
            planes.append(("window_depth", self.framebuffer, -1, 1, "f4"))
        self.read_lists[plan] = planes
        return planes

    def read_staged(self, plan: OutputPlan) -> dict[str, npt.NDArray[np.generic]]:
        """Read the plan's planes into the staging arrays (bottom row first, as GL
        reads) and return them, not copied."""
        for name, framebuffer, attachment, components, dtype in self.planes(plan):
            framebuffer.read_into(self.staging[name], components=components,
                                  attachment=attachment, dtype=dtype)
        return self.staging

    def read_inverted(self, plan: OutputPlan, pack_invert: Callable[[bool], None]
                      ) -> dict[str, npt.NDArray[np.generic]]:
        """The plan's planes as :func:`finish_planes` hands them out, read top row first
        (``pack_invert``: GL_MESA_pack_invert, pyshade.gpu.context.pack_invert) straight
        into arrays of the target's ``outputs``: no staging copy. Float16 colour is read as
        float32 (GL widens it exactly); the mask, an R32F attachment handed out as int32,
        is read into its staging array and cast. Not for the raw surface planes (finish_planes hands
        those out as views of the staging arrays)."""
        height, width, arrays = self.key.height, self.key.width, self.outputs
        planes: dict[str, npt.NDArray[np.generic]] = {}
        pack_invert(True)
        try:
            for name, framebuffer, attachment, components, dtype in self.planes(plan):
                if name == "mask":
                    staged = self.staging[name]
                    framebuffer.read_into(staged, components=1, attachment=attachment,
                                          dtype="f4")
                    planes[name] = arrays.copy(staged[..., 0], _INT32)
                    continue
                if name == "color":
                    dtype = "f1" if dtype == "f1" else "f4"
                    shape: tuple[int, ...] = (height, width, 4)
                else:
                    shape = (height, width) if components == 1 else (height, width, components)
                owned = arrays.take(shape, np.uint8 if dtype == "f1" else np.float32)
                framebuffer.read_into(owned, components=components, attachment=attachment,
                                      dtype=dtype)
                planes[name] = owned
        finally:
            pack_invert(False)  # a host sharing the context reads bottom row first again
        return planes

    def read(self, plan: OutputPlan) -> dict[str, npt.NDArray[np.generic]]:
        """Read the plan's planes; return top-row-first copies (:func:`finish_planes`)."""
        return finish_planes(self.read_staged(plan), plan, self.outputs)

    def release(self) -> None:
        self.outputs.release()
        if self.colour_view is not None:
            self.colour_view.release()
        self.framebuffer.release()
        if self.resolve is not None:
            self.resolve.release()
        for attachment in self.attachments:
            attachment.release()


def finish_planes(staging: dict[str, npt.NDArray[np.generic]], plan: OutputPlan,
                  arrays: OutputArrays) -> dict[str, npt.NDArray[np.generic]]:
    """Top-row-first copies of the read planes (GL reads the bottom row first): colour as
    read (float16 widened to float32), depth, mask (as int32), window depth as (H, W).
    Raw surface planes come back as flipped views of the staging arrays, not copies:
    their consumer (render.surface_frame) copies the parts it keeps, once. ``arrays``: the
    target's, which makes the copies (pyshade.gpu.output_arrays: into arrays of earlier
    frames that nothing refers to any more, where a plane is large enough)."""
    copied = arrays.copy
    planes: dict[str, npt.NDArray[np.generic]] = {}
    if plan.color:
        color = staging["color"][::-1]
        planes["color"] = copied(color, _FLOAT32 if color.dtype == np.float16 else None)
    for name in plan.attachments:
        plane = staging[name][::-1]
        if name in RAW_SURFACE_PLANES:
            planes[name] = plane
        elif name == "mask":
            planes[name] = copied(plane[..., 0], _INT32)  # exact: ids are whole floats
        elif ATTACHMENTS[name][0] == 1:
            planes[name] = copied(plane[..., 0])
        else:
            planes[name] = copied(plane)
    if plan.window_depth:
        planes["window_depth"] = copied(staging["window_depth"][::-1])
    return planes


_FLOAT32, _INT32 = np.dtype(np.float32), np.dtype(np.int32)
