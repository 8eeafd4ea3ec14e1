"""[camera] and [[cameras]] tables."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from ...errors import SceneError
from ..model import Camera, Intrinsics, check_camera
from ..model.rules import Vector, number
from .table import Table, array_of_tables

FIELDS = ("eye", "target", "up", "fov_y", "near", "far", "size", "projection",
          "ortho_height")


def intrinsics(source: str, key: str, value: Any) -> Intrinsics:
    """{ fx, fy, cx, cy } or [fx, fy, cx, cy]."""
    if isinstance(value, Mapping):
        table = Table(source, key, value)
        numbers = [table.get(name, number, None) for name in ("fx", "fy", "cx", "cy")]
        table.finish()
        if any(n is None for n in numbers):
            raise SceneError(source, key, "needs fx, fy, cx and cy")
    else:
        numbers = list(Vector(4).parse(source, key, value))
    fx, fy, cx, cy = (float(n) for n in numbers)  # type: ignore[arg-type]
    return Intrinsics(fx, fy, cx, cy)


def camera(source: str, data: Any, prefix: str = "camera", name: str = "camera") -> Camera:
    table = Table(source, prefix, data)
    values = {field: table.take(Camera, field) for field in FIELDS}
    made = Camera(**values, intrinsics=table.get("intrinsics", intrinsics, None),
                  name=table.take(Camera, "name", name))
    table.finish()
    k = made.intrinsics
    if k is not None and made.projection != "orthographic":
        if table.has("fov_y"):
            raise SceneError(source, table.key("fov_y"), "conflicts with intrinsics (they fix "
                             "the field of view); give one of them")
        # A file records a calibration in OpenCV's convention, where both are positive.
        if not (k.fx > 0 and k.fy > 0):
            raise SceneError(source, table.key("intrinsics"), f"fx and fy must be positive, "
                             f"got {k.fx}, {k.fy}")
    check_camera(made, source, prefix)
    return made


def cameras(source: str, top: Table) -> tuple[Camera, tuple[Camera, ...]]:
    """[camera], or [[cameras]] (several views of one scene, the first the main one)."""
    if top.has("camera") and top.has("cameras"):
        raise SceneError(source, "cameras", "give either [camera] or [[cameras]], not both")
    if not top.has("cameras"):
        return camera(source, top.data.get("camera", {})), ()
    nothing: list[Any] = []
    listed = top.get("cameras", array_of_tables, nothing)
    if not listed:
        raise SceneError(source, "cameras", "is empty; add a [[cameras]] table")
    views = [camera(source, item, f"cameras[{i}]", f"camera{i}") for i, item in enumerate(listed)]
    return views[0], tuple(views[1:])
