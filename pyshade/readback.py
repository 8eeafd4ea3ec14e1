"""Which attachments a frame draws and reads back: only the outputs asked for.

An :class:`OutputPlan` turns a set of requested outputs (see ``pyshade.render.OUTPUTS``)
into render-target attachments: colour at attachment 0, then one float attachment per
data output in :data:`DATA_OUTPUTS` order (metric depth and the mask as one float plane
each, normal and position as RGBA32F, uv as RG32F), with the fragment stage's
``PYSHADE_OUT_*`` defines naming each one's location. A :class:`PlanTarget` holds those
attachments and preallocated staging arrays; :meth:`PlanTarget.read` reads exactly the
planned planes, one ``glReadPixels`` each, and hands back top-row-first copies.

A plan with ``surface`` draws the three raw surface planes instead of data outputs (the
twin tests' route, ``render(..., surface_outputs=True)``): world position and object id,
the interpolated normal and primitive id, texture coordinates and the first shadow's
visibility, RGBA32F each; :func:`surface_outputs` derives the requested outputs from them
on the CPU, an independent route to the values the data attachments hold.

Every conversion is a whole-plane NumPy operation; nothing loops over pixels in Python.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import moderngl
import numpy as np
import numpy.typing as npt

from .errors import RenderError

# Data outputs in attachment order: (components read back, components stored). Three-
# component float targets are not colour-renderable everywhere, so normal and position
# are stored RGBA and read as RGB.
DATA_OUTPUTS: dict[str, tuple[int, int]] = {
    "depth": (1, 1),
    "normal": (3, 4),
    "position": (3, 4),
    "mask": (1, 1),
    "uv": (2, 2),
}
RAW_SURFACE_PLANES: tuple[str, ...] = ("surface_position", "surface_normal", "surface_uv")
_ATTACHMENTS = {**DATA_OUTPUTS, **{name: (4, 4) for name in RAW_SURFACE_PLANES}}
_GL_DTYPES = {"uint8": "f1", "float16": "f2", "float32": "f4"}
_NUMPY_DTYPES = {"uint8": np.uint8, "float16": np.float16, "float32": np.float32}


@dataclass(frozen=True)
class OutputPlan:
    """The attachments and readbacks one set of requested outputs needs.

    ``color``: read the colour plane (asked for as ``color`` or ``alpha``, or nothing
    asked for at all: then ``Frame.color`` alone comes back); ``data``: the data
    attachments 1, 2, ... in this order; ``window_depth``: read the depth buffer;
    ``surface``: the raw surface planes are attachments 1, 2, 3 instead, colour is
    always read, and ``derived`` names the data outputs computed from those planes.
    """

    color: bool
    data: tuple[str, ...]
    window_depth: bool
    alpha: bool
    color_output: bool
    surface: bool = False
    derived: tuple[str, ...] = ()

    @classmethod
    def of(cls, wanted: set[str] | frozenset[str], surface: bool = False) -> OutputPlan:
        data = tuple(name for name in DATA_OUTPUTS if name in wanted)
        return cls(color=surface or not wanted or "color" in wanted or "alpha" in wanted,
                   data=() if surface else data,
                   window_depth="window_depth" in wanted, alpha="alpha" in wanted,
                   color_output="color" in wanted, surface=surface,
                   derived=data if surface else ())

    @property
    def attachments(self) -> tuple[str, ...]:
        """The planes drawn after colour, in attachment order."""
        return RAW_SURFACE_PLANES if self.surface else self.data

    def location(self, name: str) -> int:
        """The colour attachment (and fragment output location) of a data output or raw
        surface plane: the order ShaderFeatures.with_outputs(plan.data) numbers them in."""
        return 1 + self.attachments.index(name)


@dataclass(frozen=True)
class PlanKey:
    """A render target's size, colour format, MSAA samples and planes after colour
    (``OutputPlan.attachments``)."""

    width: int
    height: int
    dtype: str
    samples: int
    data: tuple[str, ...]


def plan_target_bytes(key: PlanKey) -> int:
    """GPU bytes of a plan's target: colour and data attachments and depth per sample,
    plus the single-sample resolve buffer with MSAA."""
    colour = 4 * np.dtype(_NUMPY_DTYPES[key.dtype]).itemsize
    data = sum(4 * _ATTACHMENTS[name][1] for name in key.data)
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

    @classmethod
    def create(cls, ctx: moderngl.Context, key: PlanKey) -> PlanTarget:
        size = (key.width, key.height)
        gl_dtype = _GL_DTYPES[key.dtype]
        created: list[moderngl.Renderbuffer] = []
        framebuffers: list[moderngl.Framebuffer] = []  # released first when a later one fails
        try:
            colour = [ctx.renderbuffer(size, 4, samples=key.samples, dtype=gl_dtype)]
            colour += [ctx.renderbuffer(size, _ATTACHMENTS[name][1], samples=key.samples,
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
            staging[name] = np.empty((key.height, key.width, _ATTACHMENTS[name][0]),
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
        planes = []
        if plan.color:
            planes.append(("color", self.read_framebuffer, 0, 4, _GL_DTYPES[self.key.dtype]))
        for name in plan.attachments:
            planes.append((name, self.framebuffer, plan.location(name),
                           _ATTACHMENTS[name][0], "f4"))
        if plan.window_depth:
            planes.append(("window_depth", self.framebuffer, -1, 1, "f4"))
        return planes

    def read(self, plan: OutputPlan) -> dict[str, npt.NDArray[np.generic]]:
        """Read the plan's planes into the staging arrays; return top-row-first copies."""
        for name, framebuffer, attachment, components, dtype in self.planes(plan):
            framebuffer.read_into(self.staging[name], components=components,
                                  attachment=attachment, dtype=dtype)
        return finish_planes(self.staging, plan)

    def release(self) -> None:
        if self.colour_view is not None:
            self.colour_view.release()
        self.framebuffer.release()
        if self.resolve is not None:
            self.resolve.release()
        for attachment in self.attachments:
            attachment.release()


def finish_planes(staging: dict[str, npt.NDArray[np.generic]], plan: OutputPlan
                  ) -> dict[str, npt.NDArray[np.generic]]:
    """Top-row-first copies of the read planes (GL reads the bottom row first): colour as
    read (float16 widened to float32), depth, mask (as int32), window depth as (H, W).
    Raw surface planes come back as flipped views of the staging arrays, not copies:
    their consumer (render.surface_frame) copies the parts it keeps, once."""
    planes: dict[str, npt.NDArray[np.generic]] = {}
    if plan.color:
        color = staging["color"][::-1]
        planes["color"] = color.astype(np.float32) if color.dtype == np.float16 \
            else color.copy()
    for name in plan.attachments:
        plane = staging[name][::-1]
        if name in RAW_SURFACE_PLANES:
            planes[name] = plane
        elif name == "mask":
            planes[name] = plane[..., 0].astype(np.int32)  # exact: ids are whole floats
        elif _ATTACHMENTS[name][0] == 1:
            planes[name] = plane[..., 0].copy()
        else:
            planes[name] = plane.copy()
    if plan.window_depth:
        planes["window_depth"] = staging["window_depth"][::-1].copy()
    return planes


def coverage(color: npt.NDArray[np.generic], background_alpha: float) -> npt.NDArray[np.float32]:
    """Alpha coverage from the colour's alpha a over a background alpha b < 1:
    clamp((a - b) / (1 - b), 0, 1) (fractional at MSAA edges), in float64 then float32."""
    alpha = color[..., 3].astype(np.float64)
    if color.dtype == np.uint8:
        alpha /= 255.0
    return np.clip((alpha - background_alpha) / (1.0 - background_alpha), 0.0, 1.0).astype(
        np.float32)


def object_ids(position: npt.NDArray[np.generic]) -> npt.NDArray[np.int32]:
    """The object ids of a raw position plane (its w, written as whole floats)."""
    ids: npt.NDArray[np.int32] = np.rint(position[..., 3]).astype(np.int32)
    return ids


def surface_outputs(planes: dict[str, npt.NDArray[np.generic]], plan: OutputPlan,
                    eye: tuple[float, ...], forward: npt.ArrayLike, background_alpha: float
                    ) -> dict[str, npt.NDArray[np.generic]]:
    """A surface plan's outputs from its finished planes, computed on the CPU: float32,
    background 0 (object id 0): the mask as the rounded id, the normal re-normalised,
    depth along ``forward`` from ``eye`` (view_depth), alpha as :func:`coverage`."""
    color = planes["color"]
    position = planes["surface_position"]
    ids = object_ids(position)
    covered = ids > 0
    outputs: dict[str, npt.NDArray[np.generic]] = {}
    if plan.color_output:
        outputs["color"] = color
    if "mask" in plan.derived:
        outputs["mask"] = ids
    if "position" in plan.derived:
        outputs["position"] = np.where(covered[..., None], position[..., :3], 0.0).astype(
            np.float32)
    if "normal" in plan.derived:
        n = planes["surface_normal"][..., :3].astype(np.float64)
        length = np.linalg.norm(n, axis=-1, keepdims=True)
        with np.errstate(invalid="ignore", divide="ignore"):
            unit = np.where(covered[..., None] & (length > 0), n / length, 0.0)
        outputs["normal"] = unit.astype(np.float32)
    if "depth" in plan.derived:
        # dot(P - eye, forward) in float64, shaders/outputs/view_depth.glsl's formula
        offset = position[..., :3].astype(np.float64) - np.asarray(eye, np.float64)
        along = offset @ np.asarray(forward, np.float64)
        outputs["depth"] = np.where(covered, along, 0.0).astype(np.float32)
    if "uv" in plan.derived:
        uv = planes["surface_uv"][..., :2]
        outputs["uv"] = np.where(covered[..., None], uv, 0.0).astype(np.float32)
    if plan.window_depth:
        outputs["window_depth"] = planes["window_depth"]
    if plan.alpha:
        outputs["alpha"] = coverage(color, background_alpha)
    return outputs
