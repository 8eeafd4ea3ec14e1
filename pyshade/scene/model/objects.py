"""Scene objects: a mesh placed by a transform, drawn with a material and a shading model;
the planar mirror's plane."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
import numpy.typing as npt

from ...errors import SceneError
from .material import Material, check_material
from .rules import (
    COLOR,
    MAX_COORDINATE,
    VEC3,
    Boolean,
    Choice,
    OrNone,
    Rule,
    Text,
    check_fields,
    is_number,
    join,
    ruled,
)
from .types import SHADING_MODELS, Matrix, Shading, Vec3

if TYPE_CHECKING:
    from ..meshes import Mesh


class Scale(Rule):
    """Per-axis scale factors, none 0; a scene file may give one number for all three."""

    def parse(self, source: str, key: str, value: Any) -> tuple[float, ...]:
        if is_number(value):
            value = [value] * 3
        return self._nonzero(source, key, VEC3.parse(source, key, value))

    def check(self, source: str, key: str, value: Any) -> None:
        self._nonzero(source, key, VEC3.parse(source, key, value))

    def describe(self) -> str:
        return "3 numbers, none 0 (a file: or one number for all three)"

    @staticmethod
    def _nonzero(source: str, key: str, vector: tuple[float, ...]) -> tuple[float, ...]:
        if any(v == 0 for v in vector):
            raise SceneError(source, key, f"must not contain 0 (a flat object has no normal), "
                             f"got {list(vector)}")
        return vector


def checked_model(matrix: Any) -> Matrix:
    """``matrix`` as a float64 4 x 4 array; ValueError unless it is finite, its magnitudes
    are up to MAX_COORDINATE and its upper 3 x 3 is invertible.

    The one rule for a model matrix, whether from_matrix builds the Transform or a scene
    built in code gives ``Transform(model=...)`` directly (check_object)."""
    try:
        m = np.asarray(matrix, np.float64)
    except (TypeError, ValueError):
        # A ragged or non-numeric value: report it the way the rule reports a bad shape.
        raise ValueError(f"a model matrix must be a 4 x 4 array of numbers, got "
                         f"{matrix!r}") from None
    if m.shape != (4, 4):
        raise ValueError(f"a model matrix must be a 4 x 4 array, got shape {m.shape}")
    if not np.isfinite(m).all():
        raise ValueError("a model matrix must be finite (it holds NaN or Inf)")
    if float(np.abs(m).max()) > MAX_COORDINATE:
        raise ValueError(f"the model matrix is too large for float32 shading (magnitudes "
                         f"up to {MAX_COORDINATE:g})")
    if abs(np.linalg.det(m[:3, :3])) < 1e-300:
        raise ValueError("the model matrix is singular (it flattens the object)")
    return m


@dataclass(frozen=True)
class Transform:
    """Scale, then rotate (degrees about x, then y, then z), then translate; or a whole
    4 x 4 ``model`` matrix (row-major, column vectors), as a scene graph gives it."""

    translate: Vec3 = ruled((0.0, 0.0, 0.0), VEC3)
    rotate: Vec3 = ruled((0.0, 0.0, 0.0), VEC3)
    scale: Vec3 = ruled((1.0, 1.0, 1.0), Scale())
    model: tuple[tuple[float, float, float, float], ...] | None = None

    @classmethod
    def from_matrix(cls, matrix: npt.ArrayLike) -> Transform:
        m = checked_model(matrix)
        rows = [(float(r[0]), float(r[1]), float(r[2]), float(r[3])) for r in m]
        return cls(model=tuple(rows))

    def matrix(self) -> Matrix:
        if self.model is not None:
            return np.array(self.model, np.float64)
        rx, ry, rz = (math.radians(a) for a in self.rotate)
        cx, sx, cy, sy, cz, sz = (math.cos(rx), math.sin(rx), math.cos(ry), math.sin(ry),
                                  math.cos(rz), math.sin(rz))
        about_x = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
        about_y = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
        about_z = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
        matrix = np.eye(4)
        matrix[:3, :3] = about_z @ about_y @ about_x @ np.diag(self.scale)  # x first
        matrix[:3, 3] = self.translate
        return matrix


@dataclass(frozen=True)
class SceneObject:
    """A mesh drawn with a material, a transform and a shading model.

    Shading models: ``wireframe`` (edges only, hidden lines removed by depth; in
    ``edge_color``, default rho_d, or lit per fragment with ``lit_edges``), ``flat``
    (once per face, true face normal, at the centroid), ``gouraud`` (once per vertex,
    colours interpolated), ``phong`` (once per fragment, normal re-normalised).
    """

    mesh: Mesh
    material: Material = field(default_factory=Material)
    transform: Transform = field(default_factory=Transform)
    shading: Shading = ruled("phong", Choice(SHADING_MODELS))
    name: str = ruled("object", Text())
    edge_color: Vec3 | None = ruled(None, OrNone(COLOR))
    lit_edges: bool = ruled(False, Boolean())
    # Two-sided lighting for this object alone (glTF doubleSided); None: the scene's.
    two_sided: bool | None = ruled(None, OrNone(Boolean()))

    @property
    def wire_color(self) -> Vec3:
        return self.material.diffuse if self.edge_color is None else self.edge_color

    def model_matrix(self) -> Matrix:
        """World from the mesh's stored positions: ``transform.matrix() @
        translate(mesh.origin)`` in float64 (the transform's own matrix where the origin is
        0); whatever pairs the stored positions with a placement uses this one."""
        return placed(self.transform.matrix(), self.mesh.origin)


def placed(model: Matrix, origin: tuple[float, float, float]) -> Matrix:
    """``model @ translate(origin)``: the matrix that takes positions stored relative to
    ``origin`` (a far mesh's, pyshade.scene.mesh_origin) where ``model`` takes the mesh's
    own coordinates; ``model`` itself (the same array) for the zero origin."""
    if origin == (0.0, 0.0, 0.0):
        return model
    result = model.copy()
    result[:3, 3] = model[:3, :3] @ np.asarray(origin, np.float64) + model[:3, 3]
    return result


def check_object(obj: SceneObject, source: str, prefix: str) -> None:
    """An object's fields, its material and transform, and edge settings only on
    wireframes."""
    check_fields(obj, source, prefix)
    if not isinstance(obj.material, Material):
        raise SceneError(source, join(prefix, "material"), "must be a Material, got "
                         f"{type(obj.material).__name__}")
    check_material(obj.material, source, join(prefix, "material"))
    if not isinstance(obj.transform, Transform):
        raise SceneError(source, join(prefix, "transform"), "must be a Transform, got "
                         f"{type(obj.transform).__name__}")
    if obj.transform.model is None:
        check_fields(obj.transform, source, join(prefix, "transform"))
    else:
        try:
            checked_model(obj.transform.model)
        except ValueError as error:
            raise SceneError(source, join(prefix, "transform"), str(error)) from None
    if obj.shading != "wireframe" and (obj.edge_color is not None or obj.lit_edges):
        key = "edge_color" if obj.edge_color is not None else "lit_edges"
        raise SceneError(source, join(prefix, key), "only applies to shading = \"wireframe\" "
                         f"(this object is {obj.shading!r})")


def mirror_plane(obj: SceneObject, eye: Vec3) -> tuple[npt.NDArray[np.float64], float]:
    """(n, d): the world-space plane n.x + d = 0 of a flat object, unit n toward ``eye``.

    Raises ValueError when the object is not flat (its vertices off their best-fitting
    plane by more than 1e-6 of its size)."""
    model = obj.model_matrix()
    points = obj.mesh.positions.astype(np.float64) @ model[:3, :3].T + model[:3, 3]
    centre = points.mean(axis=0)
    _, spread, axes = np.linalg.svd(points - centre, full_matrices=False)
    n = axes[-1]
    size = float(spread[0]) or 1.0
    if len(points) < 3 or float(np.abs((points - centre) @ n).max()) > 1e-6 * size \
            or spread[1] <= 1e-9 * size:
        raise ValueError(f"a mirror must be flat: {obj.name}'s vertices do not lie on one "
                         "plane (use mesh = \"plane\" or a flat mesh)")
    if float(n @ (np.asarray(eye, np.float64) - centre)) < 0:
        n = -n
    return n, float(-n @ centre)
