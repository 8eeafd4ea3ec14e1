"""What the frame's read-back planes become: alpha coverage, object ids, and a surface
plan's outputs derived on the CPU from its raw planes (an independent route to the values
the data attachments hold)."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from ..plan.outputs import OutputPlan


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
                    eye: tuple[float, ...], forward: npt.ArrayLike, background_alpha: float,
                    origin: tuple[float, float, float] = (0.0, 0.0, 0.0)
                    ) -> dict[str, npt.NDArray[np.generic]]:
    """A surface plan's outputs from its finished planes, computed on the CPU: float32,
    background 0 (object id 0): the mask as the rounded id, the normal re-normalised,
    depth along ``forward`` from ``eye`` (view_depth), alpha as :func:`coverage`.

    The position plane and ``eye`` are relative to the pass's render ``origin``
    (pyshade.plan.render_origin): depth is taken between them, the position output is
    moved back by ``origin`` in float64."""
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
        world = position[..., :3] if not any(origin) else \
            position[..., :3].astype(np.float64) + np.asarray(origin, np.float64)
        outputs["position"] = np.where(covered[..., None], world, 0.0).astype(np.float32)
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
