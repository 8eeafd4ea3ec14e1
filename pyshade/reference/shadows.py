"""The NumPy twin of shadows: exact visibility by ray casting.

A point is lit by a light when the segment from it toward the light (to the light's
position, or to infinity along a directional light's direction) meets no triangle of the
scene (Moller-Trumbore, vectorised over points and chunks of triangles, in float64). The
GPU's shadow maps approximate this; ``shadowing_disagreement`` counts where they differ,
which is how their acne, peter-panning and edge aliasing are measured.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from ..scene import Light, Scene
from .environment import cube_face_coordinates

Array = npt.NDArray[np.float64]
_CHUNK = 48


def scene_triangles(scene: Scene) -> Array:
    """(T, 3, 3) world-space corners of every triangle in the scene."""
    chunks = []
    for obj in scene.objects:
        model = obj.model_matrix()
        points = obj.mesh.positions.astype(np.float64) @ model[:3, :3].T + model[:3, 3]
        chunks.append(points[obj.mesh.faces.astype(np.int64)])
    return np.concatenate(chunks)


def exact_visibility(scene: Scene, points: npt.ArrayLike, light: Light,
                     triangles: Array | None = None) -> npt.NDArray[np.bool_]:
    """True where the segment from each point (N, 3) to ``light`` meets no triangle."""
    P = np.asarray(points, np.float64)
    tris = scene_triangles(scene) if triangles is None else triangles
    scale = float(np.abs(tris).max()) or 1.0
    if light.type == "directional":
        d = np.broadcast_to(np.asarray(light.direction, float), P.shape)
        t_max = np.full(len(P), np.inf)
    else:
        d = np.asarray(light.position, float) - P
        t_max = np.linalg.norm(d, axis=1)
    d = d / np.maximum(np.linalg.norm(d, axis=1, keepdims=True), 1e-300)
    # Leave the surface the point lies on: a relative step along the ray.
    epsilon = 1e-5 * scale
    origin = P + d * epsilon
    blocked = np.zeros(len(P), bool)
    for start in range(0, len(tris), _CHUNK):
        v0, v1, v2 = (tris[start:start + _CHUNK, i] for i in range(3))
        e1, e2 = v1 - v0, v2 - v0                                  # (K, 3)
        p = np.cross(d[:, None, :], e2[None, :, :])                # (N, K, 3)
        det = np.einsum("nkc,kc->nk", p, e1)
        with np.errstate(divide="ignore", invalid="ignore"):
            inv = 1.0 / det
            s = origin[:, None, :] - v0[None, :, :]
            u = np.einsum("nkc,nkc->nk", s, p) * inv
            q = np.cross(s, e1[None, :, :])
            v = np.einsum("nc,nkc->nk", d, q) * inv
            t = np.einsum("kc,nkc->nk", e2, q) * inv
        hit = (np.abs(det) > 1e-14 * scale * scale) & (u >= 0) & (v >= 0) & (u + v <= 1) \
            & (t > epsilon) & (t < t_max[:, None] - epsilon)
        blocked |= hit.any(axis=1)
    return ~blocked


def shadowing_disagreement(gpu_visibility: npt.ArrayLike, exact: npt.ArrayLike,
                           reached: npt.ArrayLike) -> tuple[int, float]:
    """Pixels the light reaches whose shadowing differs (|GPU - exact| > 0.5): (count,
    share of the reached pixels)."""
    reached = np.asarray(reached, bool)
    differ = (np.abs(np.asarray(gpu_visibility, float) - np.asarray(exact, float)) > 0.5) \
        & reached
    return int(differ.sum()), float(differ.sum() / max(int(reached.sum()), 1))


def point_shadow_coordinates(from_light: npt.ArrayLike, near: float, far: float) -> Array:
    """(s, t, face, depth) (N, 4) where points (N, 3, relative to a point light) fall in
    its six-face shadow map: the cube-map face and (s, t) of the direction, and the window
    depth of the face's 90-degree perspective with planes ``near`` and ``far``:
    ((f + n) / (f - n) - 2 f n / ((f - n) |major|)) / 2 + 1/2.
    The geometry of shadow/point_shadow_visibility.glsl (whose depth comparison is
    measured against exact_visibility)."""
    d = np.asarray(from_light, np.float64)
    face = cube_face_coordinates(d)
    major = np.abs(d).max(axis=1)
    with np.errstate(divide="ignore"):
        depth = ((far + near) / (far - near) - 2 * far * near / ((far - near) * major)) / 2 + 0.5
    return np.column_stack([face, depth])
