"""The order surfaces are drawn in, shared by the GPU renderer and the NumPy twin.

Opaque and masked objects are drawn first, in scene order, writing depth. Blended objects
follow, farthest first: by the distance from the eye to the centre of the object's world
bounding box (ties keep scene order), and within an object triangle by triangle, farthest
first by the view depth of the triangle's centroid (its distance along the camera's viewing
axis), so an object that overlaps itself on screen (a sphere's back behind its front)
blends its far side first. Blended surfaces test depth against the opaque ones but do not
write it; each one is combined with what lies under it as

    C = alpha C_src + (1 - alpha) C_dst                     (colour, linear light)
    A = alpha + (1 - alpha) A_dst                           (the frame's alpha channel)

which is glBlendFuncSeparate(SRC_ALPHA, ONE_MINUS_SRC_ALPHA, ONE, ONE_MINUS_SRC_ALPHA).
The sort is per object and per triangle, not per pixel: triangles that cross each other
blend in centroid order, as in every sorting renderer.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from ..scene import AlphaMode, Scene, SceneObject


def alpha_mode(obj: SceneObject) -> AlphaMode:
    """The alpha mode an object is drawn with: its material's, except that wireframe edges
    are always drawn opaque (lines have no surface to see through)."""
    return "opaque" if obj.shading == "wireframe" else obj.material.alpha_mode


def world_centre(obj: SceneObject) -> npt.NDArray[np.float64]:
    """The centre of the object's world-space bounding box (its local box's eight corners
    moved by the transform)."""
    low, high = obj.mesh.bounds
    corners = np.array([[x, y, z] for x in (low[0], high[0]) for y in (low[1], high[1])
                        for z in (low[2], high[2])], np.float64)
    model = obj.transform.matrix()
    world = corners @ model[:3, :3].T + model[:3, 3]
    centre: npt.NDArray[np.float64] = (world.min(axis=0) + world.max(axis=0)) / 2.0
    return centre


def draw_order(scene: Scene) -> list[int]:
    """Indices into ``scene.objects`` in drawing order: the opaque and masked objects in
    scene order, then the blended ones farthest first (stable for equal distances)."""
    eye = np.asarray(scene.camera.eye, np.float64)
    solid = [i for i, obj in enumerate(scene.objects) if alpha_mode(obj) != "blend"]
    blended = [i for i, obj in enumerate(scene.objects) if alpha_mode(obj) == "blend"]
    distance = {i: float(np.linalg.norm(world_centre(scene.objects[i]) - eye)) for i in blended}
    return solid + sorted(blended, key=lambda i: -distance[i])


def back_to_front(world_positions: npt.ArrayLike, faces: npt.ArrayLike, scene: Scene
                  ) -> npt.NDArray[np.int64]:
    """The permutation of ``faces`` (M, 3) that draws them farthest first: by the view depth
    (x - eye) . forward of each triangle's centroid, ties in index order."""
    p = np.asarray(world_positions, np.float64)
    f = np.asarray(faces, np.intp)
    # View depth is linear: the centroid's is the mean of its corners' (3 per triangle
    # gathered instead of 9 coordinates).
    depth = (p - np.asarray(scene.camera.eye, np.float64)) @ scene.camera.forward()
    centroid = depth[f].sum(axis=1) / 3.0
    order: npt.NDArray[np.int64] = np.argsort(-centroid, kind="stable")
    return order
