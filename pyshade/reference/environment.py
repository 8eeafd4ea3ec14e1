"""Environment maps: the twin of GL's cube-map lookup and of the reflections that use it.

GL picks the face by the direction's largest component and maps the other two to (s, t)
(OpenGL 3.3, table 3.23):

    +x: s = -z, t = -y    -x: s = +z, t = -y    +y: s = +x, t = +z
    -y: s = +x, t = -z    +z: s = +x, t = -y    -z: s = -x, t = -y
    then s = (s / |major| + 1) / 2, t likewise; texel row = t * N.

Faces are stored in that order (+x, -x, +y, -y, +z, -z), row t * N, so the sky and
equirectangular faces (built by :mod:`pyshade.scene.texels`, for the GPU and the twin alike;
re-exported here) and the lookup agree with the GPU by construction.
Filtering stays inside a face (GL's default, non-seamless cube maps).
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

# The faces themselves are texel decoding, shared with the GPU path.
from ..scene.texels import environment_faces, face_directions, sky_colour
from .lighting import reflection_vector, schlick_fresnel

Array = npt.NDArray[np.float64]

__all__ = ["cube_face_coordinates", "cube_lookup", "environment_faces",
           "environment_reflection", "face_directions", "planar_reflection",
           "reflection_weight", "sky_colour"]


def cube_face_coordinates(d: npt.ArrayLike) -> Array:
    """(s, t, face) (N, 3) where directions d (N, 3) meet a cube map, by GL's rule: the face
    of the largest component, 0..5 for +x, -x, +y, -y, +z, -z (ties go to x, then y), and
    the other two components over it mapped to [0, 1] (table in the module docstring).
    Twin of texture/cube_face_coordinates.glsl."""
    d = np.asarray(d, np.float64)
    a = np.abs(d)
    x, y, z = d[:, 0], d[:, 1], d[:, 2]
    on_x = (a[:, 0] >= a[:, 1]) & (a[:, 0] >= a[:, 2])
    on_y = ~on_x & (a[:, 1] >= a[:, 2])
    major = np.select([on_x, on_y], [a[:, 0], a[:, 1]], a[:, 2])
    positive = np.select([on_x, on_y], [x, y], z) > 0
    face = np.select([on_x, on_y], [0, 2], 4) + (~positive)
    sc = np.select([face == 0, face == 1, face == 2, face == 3, face == 4, face == 5],
                   [-z, z, x, x, x, -x])
    tc = np.select([face == 0, face == 1, face == 2, face == 3, face == 4, face == 5],
                   [-y, -y, z, -z, -y, -y])
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.stack([(sc / major + 1) / 2, (tc / major + 1) / 2, face.astype(np.float64)],
                        axis=1)


def cube_lookup(faces: npt.ArrayLike, directions: npt.ArrayLike, filter_: str) -> Array:
    """RGBA (N, 4) of cube faces (6, S, S, 4) in directions (N, 3), as GL samples them."""
    texels = np.asarray(faces, np.float64)
    size = texels.shape[1]
    coordinates = cube_face_coordinates(directions)
    face = coordinates[:, 2].astype(np.int64)
    s = coordinates[:, 0] * size
    t = coordinates[:, 1] * size
    if filter_ == "nearest":
        col = np.clip(np.floor(s).astype(np.int64), 0, size - 1)
        row = np.clip(np.floor(t).astype(np.int64), 0, size - 1)
        result: Array = texels[face, row, col]
        return result
    s0, t0 = np.floor(s - 0.5).astype(np.int64), np.floor(t - 0.5).astype(np.int64)
    a, b = (s - 0.5 - s0)[:, None], (t - 0.5 - t0)[:, None]
    c0, c1 = np.clip(s0, 0, size - 1), np.clip(s0 + 1, 0, size - 1)
    r0, r1 = np.clip(t0, 0, size - 1), np.clip(t0 + 1, 0, size - 1)
    blended: Array = ((1 - a) * (1 - b) * texels[face, r0, c0] + a * (1 - b) * texels[face, r0, c1]
                      + (1 - a) * b * texels[face, r1, c0] + a * b * texels[face, r1, c1])
    return blended


def reflection_weight(v: npt.ArrayLike, m: npt.ArrayLike, reflectivity: float,
                      fresnel: bool, two_sided: bool = False) -> Array:
    """How much of a mirror-like reflection a surface shows: ``reflectivity``, or with
    ``fresnel`` Schlick's reflectivity + (1 - reflectivity)(1 - cos(m, v))^5 (the normal m
    standing for the halfway vector). Seen from behind (dot(v, m) < 0) a surface reflects
    nothing, as it is lit by nothing but ambient there, unless ``two_sided`` turns its
    normal toward the eye. Twin of reflection/reflection_weight.glsl."""
    v, m = np.asarray(v, np.float64), np.asarray(m, np.float64)
    behind = np.einsum("ij,ij->i", v, m) < 0
    m = np.where(behind[:, None], -m, m)
    weight = np.full(len(m), float(reflectivity))
    if fresnel:
        weight = schlick_fresnel(np.full((len(m), 3), reflectivity), m, v)[:, 0]
    result: Array = np.where(behind & (not two_sided), 0.0, weight)
    return result


def environment_reflection(color: npt.ArrayLike, faces: npt.ArrayLike, filter_: str,
                           v: npt.ArrayLike, m: npt.ArrayLike, reflectivity: float,
                           orientation: npt.ArrayLike, fresnel: bool,
                           two_sided: bool = False) -> Array:
    """mix(color, environment(orientation r), w) with r = reflection_vector(v, m) and
    w = reflection_weight(v, m, reflectivity); ``orientation`` (3, 3) turns world
    directions into the map's."""
    r = reflection_vector(v, m)  # = reflect(-v, m): the view ray bounced off the surface
    weight = reflection_weight(v, m, reflectivity, fresnel, two_sided)
    env = cube_lookup(faces, r @ np.asarray(orientation, np.float64).T, filter_)[:, :3]
    colour = np.asarray(color, np.float64)
    mixed: Array = colour * (1 - weight[:, None]) + env * weight[:, None]
    return mixed


def planar_reflection(color: npt.ArrayLike, reflected: npt.ArrayLike, v: npt.ArrayLike,
                      m: npt.ArrayLike, reflectivity: float, fresnel: bool,
                      two_sided: bool = False) -> Array:
    """mix(color, reflected, w), w = reflection_weight(v, m, reflectivity): a planar
    mirror's fragment over the mirror pass's pixel. Twin of
    reflection/planar_reflection.glsl."""
    weight = reflection_weight(v, m, reflectivity, fresnel, two_sided)
    mixed: Array = (np.asarray(color, np.float64) * (1 - weight[:, None])
                    + np.asarray(reflected, np.float64) * weight[:, None])
    return mixed
