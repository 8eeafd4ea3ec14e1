"""Render a ``trimesh.Scene`` or ``trimesh.Trimesh`` directly.

The same rules as mesh files (:mod:`pyshade.scene.assets`): each triangle geometry node becomes
a :class:`~pyshade.scene.SceneObject` with the node's world transform; the normals trimesh's
loader kept are used, else crease-angle normals over welded positions; vertex colours
(trimesh's 8-bit RGBA, / 255) and face colours are drawn per vertex / per face; textures
are sampled with the visual's UVs. A ``SimpleMaterial`` maps as an MTL material, a
``PBRMaterial`` as glTF's metallic-roughness (docs/mesh-files.md); trimesh stores their
colours as 8-bit integers, so they are divided by 255 by type, never guessed by value.
Paths and point clouds are skipped with a warning. The scene's camera (its fov, z_near,
z_far) and lights are used when it has them; otherwise a camera frames the model and the
key, fill and back rig of :func:`pyshade.scene.assets.camera.default_lights` lights it.
The scene is written sRGB-encoded, as a model file by path is (``output_encoding``).
"""

from __future__ import annotations

import io
import math
import warnings
from typing import TYPE_CHECKING, Any

import numpy as np
import numpy.typing as npt

from ..errors import MeshError
from .assets.asset import AssetWarning
from .assets.build import indexed_mesh
from .assets.camera import default_lights, fitting_distance, look_at_point, near_far, orbit_camera
from .assets.file_materials import default_material, pbr_to_classic, pbr_vertex_color_specular
from .meshes import DEFAULT_CREASE_ANGLE, Mesh
from .model import (
    MAX_INTENSITY,
    Camera,
    Light,
    Material,
    Scene,
    SceneObject,
    Texture,
    Transform,
    Vec3,
    check_material,
    validate,
)
from .model.types import Encoding

if TYPE_CHECKING:
    import trimesh


def _rgb(color: Any) -> Vec3:
    """An RGB(A) colour as trimesh stores it: 8-bit integers / 255, floats as they are."""
    array = np.asarray(color)
    c = array.astype(np.float64).reshape(-1)[:3]
    if array.dtype.kind in "ui":
        c = c / 255.0
    c = np.clip(c, 0.0, MAX_INTENSITY)
    return (float(c[0]), float(c[1]), float(c[2]))


def _alpha(color: Any) -> float:
    array = np.asarray(color).reshape(-1)
    if len(array) < 4:
        return 1.0
    return float(array[3]) / (255.0 if array.dtype.kind in "ui" else 1.0)


def _texture(image: Any, srgb: bool = True) -> Texture | None:
    if image is None:
        return None
    buffer = io.BytesIO()
    image.save(buffer, format="PNG")
    return Texture(image=getattr(image, "filename", None) or "<trimesh image>",
                   data=buffer.getvalue(), srgb=srgb)


def material_from_visual(visual: Any) -> Material:
    """The pyshade material of a trimesh visual's material (module docstring); plain
    colour visuals get pyshade's default (their colours are drawn per vertex). One that
    breaks a material rule (an alpha cut-off outside [0, 1], ...) raises SceneError."""
    material = _material(visual)
    check_material(material, "<trimesh>", "material")
    return material


def _material(visual: Any) -> Material:
    import trimesh
    material = getattr(visual, "material", None) if getattr(visual, "kind", None) in (
        "texture", None) else None
    if isinstance(material, trimesh.visual.material.PBRMaterial):
        factor = material.baseColorFactor
        base = _rgb(factor) if factor is not None else (1.0, 1.0, 1.0)
        metallic = 1.0 if material.metallicFactor is None else float(material.metallicFactor)
        roughness = 1.0 if material.roughnessFactor is None else float(material.roughnessFactor)
        diffuse, specular, shininess, kind = pbr_to_classic(base, metallic, roughness)
        texture = _texture(material.baseColorTexture)
        emissive = material.emissiveFactor
        mode = str(material.alphaMode or "OPAQUE").lower()
        return Material(diffuse=diffuse, specular=specular, shininess=shininess,
                        kind=kind,  # type: ignore[arg-type]
                        texture=texture,
                        emission=_rgb(emissive) if emissive is not None else (0.0, 0.0, 0.0),
                        emission_texture=_texture(material.emissiveTexture),
                        opacity=_alpha(factor) if factor is not None else 1.0,
                        alpha_mode=mode if mode in ("opaque", "mask", "blend") else "opaque",  # type: ignore[arg-type]
                        # glTF's default only when none is given: a cut-off of 0 keeps
                        # every fragment and must stay 0.
                        alpha_cutoff=0.5 if material.alphaCutoff is None
                        else float(material.alphaCutoff),
                        vertex_color_specular=pbr_vertex_color_specular(base, metallic))
    if isinstance(material, trimesh.visual.material.SimpleMaterial):
        shininess = float(np.clip(material.glossiness or 0.0, 0.0, MAX_INTENSITY))
        return Material(diffuse=_rgb(material.diffuse), ambient=_rgb(material.ambient),
                        specular=_rgb(material.specular), shininess=shininess,
                        texture=_texture(material.image),
                        opacity=_alpha(material.diffuse))
    if material is not None:
        return Material(diffuse=_rgb(material.main_color))
    # Colour visuals: the colours drawn per vertex, as authored (default_material).
    return default_material(getattr(visual, "kind", None) in ("vertex", "face"))


def _mesh(geometry: trimesh.Trimesh, name: str, crease_angle: float) -> Mesh:
    """The mesh of a trimesh geometry, its loader's normals kept (module docstring)."""
    vertices = np.asarray(geometry.vertices, np.float64)
    faces = np.asarray(geometry.faces, np.int64)
    visual: Any = geometry.visual
    stored = geometry._cache.cache.get("vertex_normals")  # set by loaders that read normals
    normals = np.asarray(stored) if stored is not None and len(stored) == len(vertices) \
        else None
    uv = getattr(visual, "uv", None) if getattr(visual, "kind", None) == "texture" else None
    uvs = np.asarray(uv, np.float64) if uv is not None and len(uv) == len(vertices) else None
    colours = None
    kind = getattr(visual, "kind", None)
    attributes = getattr(visual, "vertex_attributes", {}) if kind == "texture" else {}
    if kind == "vertex":
        colours = np.asarray(visual.vertex_colors, np.float64) / 255.0
    elif "color" in attributes and len(attributes["color"]) == len(vertices):
        stored = np.asarray(attributes["color"])  # glTF COLOR_0 beside a texture, 8-bit
        colours = stored.astype(np.float64) / (255.0 if stored.dtype.kind in "ui" else 1.0)
        if colours.shape[1] == 3:
            colours = np.concatenate([colours, np.ones((len(colours), 1))], axis=1)
    elif kind == "face":  # one vertex per corner, so each face keeps its colour
        corner = faces.reshape(-1)
        colours = np.repeat(np.asarray(visual.face_colors, np.float64) / 255.0, 3, axis=0)
        vertices = vertices[corner]
        normals = None if normals is None else normals[corner]
        uvs = None if uvs is None else uvs[corner]
        faces = np.arange(len(corner)).reshape(-1, 3)
    mesh, _ = indexed_mesh(name, vertices, faces, normals, uvs, colours, crease_angle)
    return mesh


def _world_bounds(objects: list[SceneObject]) -> npt.NDArray[np.float64]:
    corners = []
    for obj in objects:
        model = obj.model_matrix()
        points = obj.mesh.positions.astype(np.float64) @ model[:3, :3].T + model[:3, 3]
        corners += [points.min(axis=0), points.max(axis=0)]
    stacked = np.array(corners)
    return np.array([stacked.min(axis=0), stacked.max(axis=0)])


# A camera farther from the model's centre than this many framing distances sees it at
# under a twentieth of the view: taken as misplaced (see _camera).
MISPLACED_CAMERA = 20.0


def _camera(scene: trimesh.Scene, size: tuple[int, int],
            bounds: npt.NDArray[np.float64]) -> Camera:
    if not scene.has_camera:
        return orbit_camera(bounds, size, azimuth=0.0, elevation=0.0)
    transform = np.asarray(scene.camera_transform, np.float64)  # camera to world
    eye = transform[:3, 3]
    forward = -transform[:3, 2]  # trimesh cameras look along -z, like GL's
    forward = forward / (np.linalg.norm(forward) or 1.0)
    up = transform[:3, 1]
    camera = scene.camera
    fov_y = float(camera.fov[1])
    z_near = getattr(camera, "z_near", None)
    z_far = getattr(camera, "z_far", None)
    centre = bounds.mean(axis=0)
    fit = fitting_distance(bounds, -forward, up, size, fov_y)
    ahead = float((centre - eye) @ forward)
    if ahead <= 0.0 or ahead > MISPLACED_CAMERA * fit:
        # trimesh hangs a glTF camera node on the world with its own transform alone, its
        # parents' dropped (Duck.glb's camera sits under a 0.01 scale: 400 units out, not
        # 4); such a camera sees the model as a speck or not at all.
        warnings.warn(f"the trimesh scene's camera sees the model from {ahead:.4g} units "
                      f"where {fit:.4g} frames it (trimesh drops a glTF camera's parent "
                      "transforms): moved along its view to frame the model; "
                      "pyshade.render(PATH) reads the file's camera as placed",
                      AssetWarning, stacklevel=3)
        eye = centre - fit * forward
        z_near = z_far = None
    near, far = near_far(eye, forward, bounds)
    near = float(z_near or near)
    return Camera(eye=_vec(eye), target=_vec(look_at_point(eye, forward, bounds)),
                  up=_vec(up), fov_y=fov_y, near=near,
                  far=float(z_far) if z_far else max(far, near * 2), size=size)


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
                                 MAX_INTENSITY))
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
    return tuple(lights)


def scene_from_trimesh(source: trimesh.Scene | trimesh.Trimesh,
                       size: tuple[int, int] = (256, 256),
                       crease_angle: float = DEFAULT_CREASE_ANGLE,
                       output_encoding: Encoding = "srgb") -> Scene:
    """A pyshade scene of a trimesh scene or mesh (module docstring). Its 8-bit images
    are sRGB-encoded unless ``output_encoding`` says "linear", by the rule of a model file
    by path (:func:`pyshade.scene.assets.compose.asset_scene`): what trimesh loads is a
    model file's content, its colours and textures authored as they look on an sRGB
    display (``render(..., encoding="linear")`` also asks for linear)."""
    import trimesh
    scene = source if isinstance(source, trimesh.Scene) else trimesh.Scene(source)
    if scene.is_empty:
        raise MeshError("the trimesh scene has no geometry")
    objects = []
    for node in scene.graph.nodes_geometry:
        transform, geometry_name = scene.graph[node]
        geometry = scene.geometry[geometry_name]
        if not isinstance(geometry, trimesh.Trimesh) or len(geometry.faces) == 0:
            warnings.warn(f"trimesh geometry {node!r} ({type(geometry).__name__}) skipped: "
                          "pyshade draws triangles", AssetWarning, stacklevel=2)
            continue
        material = _material(geometry.visual)
        # glTF's doubleSided, which trimesh keeps on its PBRMaterial: lit from both sides.
        two_sided = bool(getattr(getattr(geometry.visual, "material", None), "doubleSided",
                                 False))
        objects.append(SceneObject(_mesh(geometry, str(node), crease_angle), material,
                                   Transform.from_matrix(transform), name=str(node),
                                   two_sided=two_sided))
    if not objects:
        raise MeshError("the trimesh scene holds no triangles (only paths or points)")
    camera = _camera(scene, size, _world_bounds(objects))
    made = Scene(camera=camera, lights=_lights(scene) or default_lights(camera),
                 objects=tuple(objects), source="<trimesh>", output_encoding=output_encoding)
    validate(made)  # the scene rules, as a scene file is held to them
    return made
