"""Where each shadow map looks from: the light's view of the scene's bounding sphere.

Pure NumPy (and pyrr): the frame plan computes these matrices once per frame, the GPU's
shadow pass draws with them and the main and mirror passes look the maps up with them.
A directional light gets an orthographic box around the sphere, a spot light a
perspective frustum of its cone, a point light six 90-degree cube faces.
"""

from __future__ import annotations

from collections import OrderedDict

import numpy as np
import numpy.typing as npt

from ..scene import Light, Scene, Transform
from ..scene.mesh_origin import placed
from ..scene.meshes import Mesh

# World boxes by (mesh.key, transform): keyed on the mesh's digest, so the cache keeps no
# mesh (and its arrays) alive.
_MESH_BOUNDS: OrderedDict[tuple[str, Transform], npt.NDArray[np.float64]] = OrderedDict()
_MAX_MESH_BOUNDS = 256


def mesh_bounds(mesh: Mesh, transform: Transform) -> npt.NDArray[np.float64]:
    """(2, 3) exact world-space box of the mesh's vertices under ``transform``."""
    key = (mesh.key, transform)
    bounds = _MESH_BOUNDS.get(key)
    if bounds is None:
        model = placed(transform.matrix(), mesh.origin)
        points = mesh.positions.astype(np.float64) @ model[:3, :3].T + model[:3, 3]
        bounds = np.array([points.min(axis=0), points.max(axis=0)])
        bounds.flags.writeable = False
        _MESH_BOUNDS[key] = bounds
        while len(_MESH_BOUNDS) > _MAX_MESH_BOUNDS:
            _MESH_BOUNDS.popitem(last=False)
    else:
        _MESH_BOUNDS.move_to_end(key)
    return bounds


def scene_bounds(scene: Scene) -> npt.NDArray[np.float64]:
    """(2, 3) world-space box around every object (cached per mesh and transform)."""
    boxes = np.array([mesh_bounds(o.mesh, o.transform) for o in scene.objects])
    return np.array([boxes[:, 0].min(axis=0), boxes[:, 1].max(axis=0)])


def bounding_sphere(bounds: npt.NDArray[np.float64]) -> tuple[npt.NDArray[np.float64], float]:
    """Centre and radius of the sphere through a (2, 3) box's corners (radius >= 1e-6)."""
    return bounds.mean(axis=0), max(float(np.linalg.norm(bounds[1] - bounds[0]) / 2), 1e-6)


# The six faces of a point light's shadow map, in GL's cube-map order (+x, -x, +y, -y, +z,
# -z): the axis each looks along and the axes its s and t run along (table 3.23, see
# texture/cube_face_coordinates.glsl), so a face's image is that cube face.
CUBE_FACE_AXES = (
    ((1, 0, 0), (0, 0, -1), (0, -1, 0)),
    ((-1, 0, 0), (0, 0, 1), (0, -1, 0)),
    ((0, 1, 0), (1, 0, 0), (0, 0, 1)),
    ((0, -1, 0), (1, 0, 0), (0, 0, -1)),
    ((0, 0, 1), (1, 0, 0), (0, -1, 0)),
    ((0, 0, -1), (-1, 0, 0), (0, -1, 0)),
)


def point_light_faces(light: Light, bounds: npt.NDArray[np.float64]
                      ) -> tuple[list[npt.NDArray[np.float64]], float, float]:
    """World to clip space of the six 90-degree faces around a point light, and their near
    and far planes. A face measures depth along its axis, the offset's largest component,
    which lies between |offset| / sqrt(3) and |offset|: far reaches the scene's bounding
    sphere, near is where the sphere can begin along any axis (at least 2 % of far, for
    depth precision)."""
    import pyrr

    centre, radius = bounding_sphere(bounds)
    eye = np.asarray(light.position, np.float64)
    distance = float(np.linalg.norm(centre - eye))
    far = distance + radius
    near = max((distance - radius) / np.sqrt(3.0), far * 0.02)
    projection = np.asarray(pyrr.matrix44.create_perspective_projection(90.0, 1.0, near, far),
                            np.float64).T
    matrices = []
    for forward, right, up in CUBE_FACE_AXES:
        view = np.eye(4)
        view[0, :3], view[1, :3], view[2, :3] = right, up, -np.asarray(forward, np.float64)
        view[:3, 3] = -view[:3, :3] @ eye
        matrices.append(projection @ view)
    return matrices, near, far


def light_view_projection(light: Light, bounds: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
    """World to the light's clip space: an orthographic box around the scene's bounding
    sphere for a directional light, a perspective frustum of the cone for a spot."""
    import pyrr

    centre, radius = bounding_sphere(bounds)
    if light.type == "directional":
        toward = np.asarray(light.direction, float) / np.linalg.norm(light.direction)
        eye = centre + toward * 2 * radius
        target = centre
        near, far = radius * 0.5, radius * 3.5
    else:
        eye = np.asarray(light.position, float)
        axis = np.asarray(light.direction, float) / np.linalg.norm(light.direction)
        target = eye + axis
        reach = float(np.linalg.norm(centre - eye)) + radius
        # Depth precision goes with far / near: start where the scene can begin.
        near = max(float(np.linalg.norm(centre - eye)) - radius, reach * 0.02)
        far = reach
    forward = target - eye
    up = np.array([0.0, 1.0, 0.0])
    if np.linalg.norm(np.cross(forward, up)) < 1e-6 * np.linalg.norm(forward):
        up = np.array([1.0, 0.0, 0.0])
    view = np.asarray(pyrr.matrix44.create_look_at(eye, target, up), np.float64).T
    if light.type == "directional":
        projection = pyrr.matrix44.create_orthogonal_projection(
            -radius, radius, -radius, radius, near, far)
    else:
        projection = pyrr.matrix44.create_perspective_projection(
            min(2 * light.spot_cutoff + 2.0, 179.0), 1.0, near, far)
    result: npt.NDArray[np.float64] = np.asarray(projection, np.float64).T @ view
    return result


