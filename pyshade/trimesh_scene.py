"""Render a ``trimesh.Scene`` or ``trimesh.Trimesh`` directly.

Each geometry node becomes a :class:`~pyshade.scene.SceneObject` with the node's world
transform. Visuals map to materials where they carry colours: a ``SimpleMaterial``'s
ambient, diffuse, specular and glossiness; a ``PBRMaterial``'s base colour (metallic
above 0.5 makes a metal); face or vertex colours and textures by their mean colour
(pyshade shades one material per object; textures are not sampled). The scene's camera and
lights are used when it has them; otherwise the camera frames the bounding sphere from
+z and a white key light plus an ambient fill light it.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

import numpy as np
import numpy.typing as npt

from .errors import MeshError
from .meshes import Mesh, from_trimesh
from .scene import Camera, Light, Material, Scene, SceneObject, Transform, Vec3

if TYPE_CHECKING:
    import trimesh


def _rgb(color: Any) -> Vec3:
    c = np.asarray(color, np.float64).reshape(-1)[:3]
    if c.max(initial=0) > 1.0:  # 8-bit colours
        c = c / 255.0
    return (float(c[0]), float(c[1]), float(c[2]))


def material_from_visual(visual: Any) -> Material:
    """The pyshade material closest to a trimesh visual."""
    import trimesh
    kind = getattr(visual, "kind", None)
    if kind == "texture":
        material = getattr(visual, "material", None)
        if isinstance(material, trimesh.visual.material.PBRMaterial):
            base = _rgb(material.baseColorFactor if material.baseColorFactor is not None
                        else material.main_color)
            metallic = float(material.metallicFactor or 0.0)
            roughness = float(material.roughnessFactor if material.roughnessFactor is not None
                              else 1.0)
            shininess = max(2.0 / max(roughness, 0.05) ** 2 - 2.0, 1.0)
            if metallic > 0.5:
                return Material(diffuse=base, specular=base, shininess=shininess, kind="metal")
            return Material(diffuse=base, specular=(0.04, 0.04, 0.04), shininess=shininess)
        if isinstance(material, trimesh.visual.material.SimpleMaterial):
            return Material(diffuse=_rgb(material.diffuse), ambient=_rgb(material.ambient),
                            specular=_rgb(material.specular),
                            shininess=float(material.glossiness or 1.0))
        if material is not None:
            return Material(diffuse=_rgb(material.main_color))
    if kind in ("face", "vertex"):
        colors = visual.face_colors if kind == "face" else visual.vertex_colors
        return Material(diffuse=_rgb(np.asarray(colors, np.float64)[:, :3].mean(axis=0)))
    return Material()


def _mesh(geometry: trimesh.Trimesh, name: str) -> Mesh:
    import trimesh
    if not isinstance(geometry, trimesh.Trimesh) or len(geometry.faces) == 0:
        raise MeshError(f"trimesh geometry {name!r} holds no triangles")
    return from_trimesh(geometry, name)


def _world_bounds(objects: list[SceneObject]) -> npt.NDArray[np.float64]:
    """(2, 3) min and max corner of the objects in world space (trimesh's Scene.bounds
    copies every visual, which needs SciPy for face colours)."""
    corners = []
    for obj in objects:
        model = obj.transform.matrix()
        points = obj.mesh.positions.astype(np.float64) @ model[:3, :3].T + model[:3, 3]
        corners += [points.min(axis=0), points.max(axis=0)]
    stacked = np.array(corners)
    return np.array([stacked.min(axis=0), stacked.max(axis=0)])


def _camera(scene: trimesh.Scene, size: tuple[int, int],
            bounds: npt.NDArray[np.float64]) -> Camera:
    if scene.has_camera:
        transform = np.asarray(scene.camera_transform, np.float64)  # camera to world
        eye = transform[:3, 3]
        forward = -transform[:3, 2]  # trimesh cameras look along -z, like GL's
        up = transform[:3, 1]
        fov_y = float(scene.camera.fov[1])
        radius = float(np.linalg.norm(bounds[1] - bounds[0])) or 10.0
        return Camera(eye=_vec(eye), target=_vec(eye + forward), up=_vec(up), fov_y=fov_y,
                      near=max(radius * 1e-3, 1e-4), far=radius * 20 + 1.0,
                      size=size)
    # Frame the bounding box's circumscribed sphere (trimesh's minimal sphere needs SciPy).
    low, high = bounds
    centre, radius = (low + high) / 2, float(np.linalg.norm(high - low) / 2) or 1.0
    fov_y = 40.0
    distance = radius / math.sin(math.radians(fov_y) / 2) * 1.05
    eye = np.asarray(centre) + np.array([0.0, 0.0, distance])
    return Camera(eye=_vec(eye), target=_vec(centre), fov_y=fov_y,
                  near=max(distance - 2 * radius, distance * 1e-3), far=distance + 2 * radius,
                  size=size)


def _vec(values: npt.ArrayLike) -> Vec3:
    x, y, z = (float(v) for v in np.asarray(values, np.float64).reshape(3))
    return (x, y, z)


def _lights(scene: trimesh.Scene) -> tuple[Light, ...]:
    import trimesh
    lights = []
    # Scene.lights invents two dim point lights when a scene has none; use only real ones.
    for light in scene.__dict__.get("_lights") or []:
        transform = np.asarray(scene.graph.get(light.name)[0], np.float64)
        colour = _vec(np.minimum(np.asarray(_rgb(light.color)) * float(light.intensity or 1.0),
                                 1e6))
        if isinstance(light, trimesh.scene.lighting.DirectionalLight):
            lights.append(Light("directional", direction=_vec(transform[:3, 2]),
                                diffuse=colour, specular=colour))
        elif isinstance(light, trimesh.scene.lighting.SpotLight):
            lights.append(Light("spot", position=_vec(transform[:3, 3]),
                                direction=_vec(-transform[:3, 2]), diffuse=colour,
                                specular=colour,
                                spot_cutoff=min(math.degrees(light.outerConeAngle), 90.0)))
        else:
            lights.append(Light("point", position=_vec(transform[:3, 3]), diffuse=colour,
                                specular=colour))
    if lights:
        return tuple(lights)
    return (Light("directional", direction=(0.5, 1.0, 1.0), diffuse=(0.9, 0.9, 0.9),
                  specular=(0.6, 0.6, 0.6)), Light("ambient", ambient=(0.15, 0.15, 0.15)))


def scene_from_trimesh(source: trimesh.Scene | trimesh.Trimesh,
                       size: tuple[int, int] = (256, 256)) -> Scene:
    """A pyshade scene of a trimesh scene or mesh (camera and lights as described above)."""
    import trimesh
    scene = source if isinstance(source, trimesh.Scene) else trimesh.Scene(source)
    if scene.is_empty:
        raise MeshError("the trimesh scene has no geometry")
    objects = []
    for node in scene.graph.nodes_geometry:
        transform, geometry_name = scene.graph[node]
        geometry = scene.geometry[geometry_name]
        objects.append(SceneObject(_mesh(geometry, str(node)),
                                   material_from_visual(geometry.visual),
                                   Transform.from_matrix(transform), name=str(node)))
    camera = _camera(scene, size, _world_bounds(objects))
    return Scene(camera=camera, lights=_lights(scene), objects=tuple(objects),
                 source="<trimesh>")
