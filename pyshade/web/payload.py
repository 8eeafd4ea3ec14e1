"""A scene as the web page draws it: meshes as per-face vertex buffers, the std140
blocks as bytes, the matrices and the ES variants of every shading model.

The page is a WebGL2 host of pyshade's ``gles300`` target (pyshade.variant.gles). Every
mesh is split into per-face vertices (no vertex shared between faces), so one buffer
serves every shading model: Gouraud and Phong interpolate the same corner values a
shared vertex would have, flat shading reads each face's corners (``in_corner0..2``) and
wireframe edges the barycentric corner (``in_barycentric``). Arrays travel as base64
little-endian float32, the blocks packed by pyshade.gpu.std140 exactly as the renderer
uploads them.
"""

from __future__ import annotations

import base64
from dataclasses import replace
from typing import Any, Literal

import numpy as np
import numpy.typing as npt

from ..gpu.embedding import shader_source
from ..gpu.std140 import pack_frame, pack_lights, pack_material
from ..plan import features_for
from ..render.draw.matrices import model_matrices
from ..scene import Scene, SceneObject
from ..scene.meshes import with_uvs
from ..scene.model.types import Shading
from ..scene.model.validate import validate
from ..variant.gles import gles_refusals
from ..variant.source import ShaderFeatures
from .blending import blend_payload
from .environment import environment_payload
from .mirror import mirror_payload
from .shadows import shadow_payload
from .srgb import srgb_pass_sources
from .textures import bound_textures

SHADINGS: tuple[Shading, ...] = ("wireframe", "flat", "gouraud", "phong")
# The attributes of the per-face vertex buffer, in order, with their float counts.
LAYOUT: tuple[tuple[str, int], ...] = (
    ("in_position", 3), ("in_normal", 3), ("in_corner0", 3), ("in_corner1", 3),
    ("in_corner2", 3), ("in_barycentric", 3),
)
# The second buffer, only for a mesh with vertex colours: in_color for Gouraud and Phong
# (the corner's), then for flat shading (the face's mean), 4 floats each.
COLOR_LAYOUT: tuple[tuple[str, int], ...] = (("corner_color", 4), ("face_color", 4))


def web_features(scene: Scene, obj: SceneObject, shading: Shading,
                 kind: Literal["main", "mirror"] = "main") -> ShaderFeatures:
    """The variant the page draws ``obj`` with in ``shading`` in the main pass (or the
    mirror's, of the mirrored scene): its features without what the page does not draw
    (:func:`web_refusals` names each), so the rest of the object is drawn as ``pyshade
    render`` draws it."""
    features = features_for(scene, replace(obj, shading=shading), kind)
    return replace(features, lit_edges=False, surface_outputs=False, outputs=())


def web_variants(scene: Scene, obj: SceneObject,
                 kind: Literal["main", "mirror"] = "main") -> dict[str, Any]:
    """The ES stages of every shading model of ``obj`` (``variants``) and, where a light
    of ``scene`` casts shadows, of the same models without shadow lookups
    (``unshadowed``, the variants ``pyshade view``'s H key draws with: controls.apply
    turns every light's casts_shadows off, which only empties ShaderFeatures.shadows)."""
    variants: dict[str, dict[str, str]] = {}
    unshadowed: dict[str, dict[str, str]] = {}
    for shading in SHADINGS:
        features = web_features(scene, obj, shading, kind)
        variants[shading] = _stages(features)
        unshadowed[shading] = _stages(replace(features, shadows=()))
    casting = any(light.casts_shadows for light in scene.lights)
    return {"variants": variants, "unshadowed": unshadowed if casting else None}


def _stages(features: ShaderFeatures) -> dict[str, str]:
    source = shader_source(features, target="gles300")
    return {"vertex": source.vertex, "fragment": source.fragment}


def web_refusals(scene: Scene) -> list[str]:
    """What of ``scene`` the web page does not draw, each named with where it is (empty:
    the page draws the scene as ``pyshade render`` does)."""
    scene = scene.prepared()
    found: dict[str, list[str]] = {}

    def note(what: str, where: str) -> None:
        found.setdefault(what, []).append(where)

    for obj in scene.objects:
        for refused in gles_refusals(features_for(scene, obj, "main")):
            note(refused, obj.name)
    return [f"{what} (on {', '.join(where)})" for what, where in found.items()]


def scene_payload(scene: Scene, size: tuple[int, int] | None = None) -> dict[str, Any]:
    """Everything the page draws ``scene`` with at ``size`` (default: the camera's), as
    JSON-ready values; raises PyshadeError (via validate) for a broken scene."""
    validate(scene)
    scene = scene.prepared()
    if size is not None:
        scene = scene.with_size(size)
    camera = scene.camera
    width, height = camera.size
    view_direction = camera.view_direction()
    lights = scene.directed_lights()
    infinite = any(features_for(scene, obj, "main").infinite_viewer for obj in scene.objects)
    return {
        "size": [width, height],
        "background": [float(c) for c in scene.background],
        # "srgb": drawn into a float target, then encoded by one pass (pyshade.web.srgb).
        "encoding": scene.output_encoding,
        "encode_pass": srgb_pass_sources(scene.output_encoding),
        "camera": {"eye": list(camera.eye), "target": list(camera.target),
                   "up": list(camera.up), "fov_y": camera.fov_y, "near": camera.near,
                   "view": _column_major(camera.view_matrix()),
                   "projection": _column_major(camera.projection_matrix((width, height)))},
        "infinite_viewer": infinite,
        # scene.lights in order (the F keys' numbering): a directed light's slot in
        # PyshadeLights, or an ambient one's La (in u_global_ambient's sum).
        "lights": _light_switches(scene),
        "blocks": {
            "PyshadeLights": _b64(pack_lights(
                lights, max(len(lights), 1),
                view_direction=view_direction if infinite else None)),
            "PyshadeFrame": _b64(pack_frame(camera.eye, view_direction,
                                            scene.total_global_ambient())),
        },
        # Each shadow-casting light's depth pass (pyshade.web.shadows), or None.
        "shadows": shadow_payload(scene),
        # The cube map reflections look up (pyshade.web.environment), where one does.
        "environment": environment_payload(scene) if any(
            obj.material.reflectivity > 0 and not obj.material.mirror
            for obj in scene.objects) else None,
        # The planar mirror's reflection pass (pyshade.web.mirror), or None.
        "mirror": mirror_payload(scene, infinite),
        "shading": [obj.shading for obj in scene.objects],
        "objects": [_object_payload(scene, obj) for obj in scene.objects],
    }


def _light_switches(scene: Scene) -> list[dict[str, Any]]:
    switches: list[dict[str, Any]] = []
    slot = 0
    for light in scene.lights:
        if light.type == "ambient":
            switches.append({"type": "ambient", "ambient": [float(c) for c in light.ambient]})
        else:
            switches.append({"type": light.type, "slot": slot})
            slot += 1
    return switches


def _object_payload(scene: Scene, obj: SceneObject) -> dict[str, Any]:
    model, normal_matrix, winding = model_matrices(obj.transform, obj.mesh.origin)
    return {
        "name": obj.name,
        "vertices": _b64(face_vertices(obj.mesh.positions, obj.mesh.normals,
                                       obj.mesh.faces).tobytes()),
        "colors": None if obj.mesh.colors is None else _b64(
            face_vertex_colors(obj.mesh.colors, obj.mesh.faces).tobytes()),
        "uvs": _face_uvs(obj, web_features(scene, obj, obj.shading)),
        "textures": bound_textures(obj.material, web_features(scene, obj, obj.shading)),
        "count": int(3 * len(obj.mesh.faces)),
        "material": _b64(pack_material(obj.material)),
        "u_model": _b64(model),
        "u_normal_matrix": _b64(normal_matrix),
        "u_winding_sign": winding,
        "u_edge_color": [float(c) for c in obj.wire_color],
        # k, the part of rho_s the vertex colour multiplies (a glTF metal's base x
        # metallic); read only by variants with vertex_colored_specular.
        "u_vertex_color_specular": [float(c) for c in obj.material.vertex_color_specular],
        **blend_payload(obj),
        "u_reflectivity": float(obj.material.reflectivity),
        **web_variants(scene, obj),
    }


def face_vertices(positions: npt.ArrayLike, normals: npt.ArrayLike,
                  faces: npt.ArrayLike) -> npt.NDArray[np.float32]:
    """The interleaved per-face vertex buffer (LAYOUT): row 3f + k is corner k of face f
    with its position, normal, the face's three corners and e_k."""
    p = np.asarray(positions, np.float64)
    n = np.asarray(normals, np.float64)
    f = np.asarray(faces, np.int64)
    corners = p[f]  # (F, 3, 3)
    rows = np.concatenate([
        corners, n[f],
        np.repeat(corners[:, None, 0], 3, axis=1), np.repeat(corners[:, None, 1], 3, axis=1),
        np.repeat(corners[:, None, 2], 3, axis=1),
        np.broadcast_to(np.eye(3), corners.shape),
    ], axis=2)
    return np.ascontiguousarray(rows.reshape(-1, 18), np.float32)


def face_vertex_colors(colors: npt.ArrayLike,
                       faces: npt.ArrayLike) -> npt.NDArray[np.float32]:
    """The per-face vertex colours (COLOR_LAYOUT), row 3f + k: corner k's RGBA, then the
    face's mean RGBA (c0 + c1 + c2) / 3, which flat shading lights the face with (as
    flat_shading.geom averages them; ES has no geometry stage to do it)."""
    c = np.asarray(colors, np.float32)[np.asarray(faces, np.int64)]  # (F, 3, 4)
    # float32 in the order the geometry stage adds them.
    mean = ((c[:, 0] + c[:, 1]) + c[:, 2]) / np.float32(3.0)
    rows = np.concatenate([c, np.repeat(mean[:, None], 3, axis=1)], axis=2)
    return np.ascontiguousarray(rows.reshape(-1, 8), np.float32)


def _face_uvs(obj: SceneObject, features: ShaderFeatures) -> str | None:
    """The per-face vertices' (u, v), as the renderer gives them (meshes.with_uvs: the
    shapes' own parameterisation), where the variant reads them."""
    if not features.uv:
        return None
    mesh = with_uvs(obj.mesh)
    if mesh.uvs is None:
        return None
    uvs = np.asarray(mesh.uvs, np.float32)[np.asarray(mesh.faces, np.int64)]
    return _b64(np.ascontiguousarray(uvs.reshape(-1, 2)).tobytes())


def _column_major(matrix: npt.NDArray[np.float64]) -> list[float]:
    return [float(v) for v in np.asarray(matrix, np.float64).T.reshape(-1)]


def _b64(data: bytes) -> str:
    return base64.b64encode(data).decode("ascii")
