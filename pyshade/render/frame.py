"""A rendered frame: the colour image and the outputs asked for, and how the read-back
planes become one (:func:`planned_frame` for an output plan, :func:`surface_frame` for
the raw surface planes of the twin tests)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt

from ..outputs.encoding import Encoding
from ..plan.outputs import OutputPlan
from ..plan.render_origin import ZERO, Origin, camera_origin, shifted_point
from ..scene import Scene
from ..variant.output_layout import RAW_SURFACE_PLANES
from .readback import coverage, object_ids, surface_outputs


@dataclass(frozen=True)
class Frame:
    """A rendered image and, on request, the per-pixel inputs the shader lit with.

    ``color`` is (H, W, 4), uint8 or float32, row 0 at the top. With surface outputs,
    ``position`` and ``normal`` are (H, W, 3) float32 world-space values (the normal as
    interpolated, before re-normalisation) and ``object_id`` is (H, W) with 0 for the
    background and i + 1 for ``scene.objects[i]``.
    """

    color: npt.NDArray[np.uint8] | npt.NDArray[np.float32]
    backend: str
    position: npt.NDArray[np.float32] | None = None
    normal: npt.NDArray[np.float32] | None = None
    object_id: npt.NDArray[np.int32] | None = None
    uv: npt.NDArray[np.float32] | None = None  # texture coordinates as the shader sampled
    # The first shadow-casting light's visibility (1 without shadows, and for wireframes).
    visibility: npt.NDArray[np.float32] | None = None
    # The outputs asked for with ``outputs=`` (see OUTPUTS), by name.
    outputs: dict[str, npt.NDArray[np.generic]] = field(default_factory=dict)
    camera: str = "camera"
    # The output encoding asked for (pyshade.outputs.encoding): 8-bit ``color`` holds it; float
    # ``color`` stays linear, and 8/16-bit files written from it apply it.
    encoding: Encoding = "linear"

    def _repr_png_(self) -> bytes:
        from ..outputs.notebook import frame_png

        return frame_png(self)

    def _repr_html_(self) -> str:
        from ..outputs.notebook import frame_html

        return frame_html(self)


# What ``render(..., outputs=...)`` can return; background values in brackets:
OUTPUTS: dict[str, str] = {
    "color": "the lit image, (H, W, 4) [the scene's background colour]",
    "depth": "distance along the camera's viewing axis in scene units, (H, W) float32 [0]",
    "window_depth": "the depth buffer's normalised window depth in [0, 1], (H, W) float32 [1]",
    "normal": "unit world-space surface normal as modelled (the face normal for flat "
              "shading, the interpolated vertex normal for compatibility mode's GL_FLAT; "
              "not flipped toward the eye), (H, W, 3) float32 [0, 0, 0]",
    "position": "world-space position, (H, W, 3) float32 [0, 0, 0]",
    "mask": "object id, i + 1 for scene.objects[i], (H, W) int32 [0]",
    "alpha": "coverage in [0, 1] (fractional at edges with MSAA), (H, W) float32 [0]",
    "uv": "texture coordinates as the shader sampled them, (H, W, 2) float32 [0, 0]",
    "albedo": "the unlit base colour, rho_d x vertex colour x texel (linear; an unlit "
              "wireframe's edge colour), in every shading model, (H, W, 3) float32 [0, 0, 0]",
}


def planned_frame(planes: dict[str, npt.NDArray[np.generic]], plan: OutputPlan, scene: Scene,
                  backend: str) -> Frame:
    """The Frame of an output plan's read-back planes (pyshade.gpu.plan_target.finish_planes):
    every output already in its final form, alpha from the colour's alpha, a far
    camera's positions moved back from its render origin. Without colour or alpha asked
    for, ``color`` is an empty (0, 0, 4) array."""
    color = planes.get("color")
    outputs = {name: planes[name] for name in ("color", *plan.data, "window_depth")
               if name in planes and (name != "color" or plan.color_output)}
    origin = camera_origin(scene.camera)
    if "position" in outputs and origin != ZERO:
        # The GPU wrote positions relative to the render origin; the background's 0 stays
        # 0 (a surface point exactly at the origin, to float32's last bit, would too).
        position = outputs["position"]
        outputs["position"] = np.where(
            (position != 0).any(axis=-1, keepdims=True),
            position.astype(np.float64) + np.asarray(origin, np.float64), 0.0).astype(np.float32)
    if color is None:
        color = _NO_COLOR
    elif plan.alpha:
        outputs["alpha"] = coverage(color, scene.background[3])
    return Frame(color=color, backend=backend, outputs=outputs,  # type: ignore[arg-type]
                 camera=scene.camera.name)


_NO_COLOR = np.zeros((0, 0, 4), np.uint8)
_NO_COLOR.flags.writeable = False


def surface_frame(planes: dict[str, npt.NDArray[np.generic]], plan: OutputPlan, scene: Scene,
                  backend: str) -> Frame:
    """The Frame of a surface plan's read-back planes: colour, the raw surface planes
    (position, normal, object id, uv, visibility) and the outputs asked for, derived from
    them on the CPU (pyshade.render.readback.surface_outputs)."""
    position, normal, uv = (planes[name] for name in RAW_SURFACE_PLANES)
    camera = scene.camera
    origin = camera_origin(camera)
    outputs = surface_outputs(planes, plan, shifted_point(camera.eye, origin), camera.forward(),
                              scene.background[3], origin)
    return Frame(
        color=planes["color"],  # type: ignore[arg-type]
        backend=backend,
        position=_unshifted(position[..., :3], origin),  # type: ignore[arg-type]
        normal=normal[..., :3].copy(),  # type: ignore[arg-type]
        object_id=object_ids(position),
        uv=uv[..., :2].copy(),  # type: ignore[arg-type]
        visibility=uv[..., 2].copy(),  # type: ignore[arg-type]
        outputs=outputs, camera=camera.name)


def _unshifted(position: npt.NDArray[np.generic], origin: Origin) -> npt.NDArray[np.float32]:
    """A raw position plane (relative to the render origin) in world space, float32."""
    if origin == ZERO:
        return position.copy()  # type: ignore[return-value]
    moved: npt.NDArray[np.float32] = (position.astype(np.float64)
                                      + np.asarray(origin, np.float64)).astype(np.float32)
    return moved
