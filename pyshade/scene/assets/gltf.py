"""glTF 2.0 (.gltf with .bin / data URIs, and .glb), read from its JSON and buffers.

Triangles (mode 4, and strips / fans turned into triangles) with POSITION, NORMAL,
TEXCOORD_n, COLOR_0 (normalized integers by their type); the node hierarchy (matrix or
TRS) placing each primitive; metallic-roughness materials mapped as
:mod:`.materials` states, with baseColorTexture (its texCoord set, sampler filters and
wrap, sRGB), emissiveFactor x emissiveTexture (x KHR_materials_emissive_strength),
doubleSided, alphaMode / alphaCutoff and KHR_materials_unlit; cameras with their znear,
zfar, aspect ratio and yfov; KHR_lights_punctual lights. Points and lines, unknown
extensions and unused maps are reported as skipped; sparse accessors are read.
"""

from __future__ import annotations

import base64
import json
import math
import struct
from collections.abc import Iterator
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from ...errors import MeshError
from ..model import MAX_INTENSITY, Light, Material, Texture
from .asset import Asset, AssetCamera, AssetPart
from .build import indexed_mesh
from .file_materials import pbr_to_classic, pbr_vertex_color_specular
from .gltf_shapes import check_shapes
from .normals import DEFAULT_CREASE_ANGLE

COMPONENTS = {5120: "i1", 5121: "u1", 5122: "i2", 5123: "u2", 5125: "u4", 5126: "f4"}
WIDTH = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}
NORMALIZE = {"i1": 127.0, "u1": 255.0, "i2": 32767.0, "u2": 65535.0}
MODES = {0: "POINTS", 1: "LINES", 2: "LINE_LOOP", 3: "LINE_STRIP", 4: "TRIANGLES",
         5: "TRIANGLE_STRIP", 6: "TRIANGLE_FAN"}
FILTERS = {9728: "nearest", 9729: "bilinear", 9984: "nearest", 9985: "bilinear",
           9986: "trilinear", 9987: "trilinear"}
WRAPS = {10497: "repeat", 33071: "clamp", 33648: "mirror"}
SUPPORTED_EXTENSIONS = {"KHR_lights_punctual", "KHR_materials_emissive_strength",
                        "KHR_materials_unlit"}


class _File:
    """The JSON and its buffers, with accessors read as NumPy arrays."""

    def __init__(self, path: Path) -> None:
        self.path = path
        data = path.read_bytes()
        binary: bytes | None = None
        if data[:4] == b"glTF":
            length = struct.unpack_from("<I", data, 12)[0]
            text = data[20:20 + length]
            offset = 20 + length
            if offset + 8 <= len(data):
                chunk_length, kind = struct.unpack_from("<II", data, offset)
                if kind == 0x004E4942:  # "BIN\0"
                    binary = data[offset + 8:offset + 8 + chunk_length]
        else:
            text = data
        try:
            self.json: dict[str, Any] = json.loads(text)
        except (UnicodeDecodeError, json.JSONDecodeError) as exc:
            raise MeshError(f"{path}: not glTF JSON ({exc})") from None
        check_shapes(self.json, path)
        version = str(self.json.get("asset", {}).get("version", ""))
        if not version.startswith("2"):
            raise MeshError(f"{path}: glTF version {version!r}; pyshade reads glTF 2.0")
        self.buffers = [self._buffer(b, binary) for b in self.json.get("buffers", [])]

    def _uri(self, uri: str) -> bytes:
        if uri.startswith("data:"):
            return base64.b64decode(uri.split(",", 1)[1])
        from urllib.parse import unquote
        target = self.path.parent / unquote(uri)
        if not target.is_file():
            raise MeshError(f"{self.path}: file {uri!r} it refers to is missing")
        return target.read_bytes()

    def _buffer(self, buffer: dict[str, Any], binary: bytes | None) -> bytes:
        if "uri" in buffer:
            return self._uri(buffer["uri"])
        if binary is None:
            raise MeshError(f"{self.path}: a buffer without uri but no GLB binary chunk")
        return binary

    def view(self, index: int) -> bytes:
        view = self.json["bufferViews"][index]
        start = view.get("byteOffset", 0)
        data: bytes = self.buffers[view["buffer"]][start:start + view["byteLength"]]
        return data

    def accessor(self, index: int, normalize: bool = True) -> npt.NDArray[np.float64]:
        """The accessor's values, (count, width), normalized integers as 0-1 (or -1-1)."""
        a = self.json["accessors"][index]
        component = COMPONENTS[a["componentType"]]
        width = WIDTH[a["type"]]
        count = a["count"]
        if "bufferView" not in a:
            values = np.zeros((count, width))
        else:
            view = self.json["bufferViews"][a["bufferView"]]
            raw = self.view(a["bufferView"])
            size = np.dtype(component).itemsize
            stride = view.get("byteStride") or size * width
            start = a.get("byteOffset", 0)
            rows = np.ndarray((count, width), np.dtype("<" + component), raw, start,
                              (stride, size))
            values = rows.astype(np.float64)
        if "sparse" in a:
            values = self._sparse(index, a["sparse"], values, component, width)
        if a.get("normalized") and normalize and component in NORMALIZE:
            values = np.maximum(values / NORMALIZE[component], -1.0)
        return values

    def _sparse(self, index: int, sparse: dict[str, Any], values: npt.NDArray[np.float64],
                component: str, width: int) -> npt.NDArray[np.float64]:
        """``values`` with the sparse substitution applied: ``sparse.count`` rows, their
        indices (unsigned, strictly increasing, below the accessor's count) and their
        values (tightly packed, in the accessor's own component type) each from a
        bufferView; the base is the bufferView's rows, or zeros (glTF 2.0, 3.6.2.3)."""
        count = sparse["count"]
        indices_json, values_json = sparse["indices"], sparse["values"]
        index_type = indices_json["componentType"]
        if index_type not in (5121, 5123, 5125):
            raise MeshError(f"{self.path}: accessor {index}: sparse indices of component "
                            f"type {index_type}; glTF allows 5121, 5123 or 5125 (unsigned)")
        rows = np.frombuffer(self.view(indices_json["bufferView"]),
                             np.dtype("<" + COMPONENTS[index_type]), count,
                             indices_json.get("byteOffset", 0)).astype(np.int64)
        if count and (rows.min() < 0 or rows.max() >= len(values)
                      or (np.diff(rows) <= 0).any()):
            raise MeshError(f"{self.path}: accessor {index}: sparse indices must be strictly "
                            f"increasing and below its count {len(values)}; repair the file")
        replaced = np.frombuffer(self.view(values_json["bufferView"]),
                                 np.dtype("<" + component), count * width,
                                 values_json.get("byteOffset", 0))
        values = values.copy()
        values[rows] = replaced.reshape(count, width)
        return values

    def image(self, index: int) -> tuple[str, bytes]:
        image = self.json["images"][index]
        if "bufferView" in image:
            return image.get("name") or f"image {index}", self.view(image["bufferView"])
        return image["uri"] if not image["uri"].startswith("data:") else f"image {index}", \
            self._uri(image["uri"])


def _node_matrix(node: dict[str, Any]) -> npt.NDArray[np.float64]:
    if "matrix" in node:
        return np.asarray(node["matrix"], np.float64).reshape(4, 4).T  # column-major
    t = node.get("translation", [0, 0, 0])
    x, y, z, w = node.get("rotation", [0, 0, 0, 1])
    s = node.get("scale", [1, 1, 1])
    rotation = np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
    m = np.eye(4)
    m[:3, :3] = rotation @ np.diag(s)
    m[:3, 3] = t
    return m


def _texture(f: _File, info: dict[str, Any] | None, srgb: bool, what: str,
             asset: Asset) -> tuple[Texture | None, int]:
    """The texture of a textureInfo and its texCoord set."""
    if info is None:
        return None, 0
    for extension in info.get("extensions", {}):
        asset.skip(f"{what}: extension {extension} not supported: ignored")
    texture = f.json["textures"][info["index"]]
    source = texture.get("source")
    if source is None:
        asset.skip(f"{what}: texture {info['index']} has no PNG/JPEG source "
                   f"({', '.join(texture.get('extensions', {})) or 'none'}): skipped")
        return None, 0
    name, data = f.image(source)
    sampler = f.json.get("samplers", [])[texture["sampler"]] if "sampler" in texture else {}
    wrap_s = WRAPS[sampler.get("wrapS", 10497)]
    wrap_t = WRAPS[sampler.get("wrapT", 10497)]
    if wrap_s != wrap_t:
        asset.skip(f"{what}: wrapS {wrap_s} and wrapT {wrap_t} differ; {wrap_s} used for both")
    min_filter = FILTERS.get(sampler.get("minFilter", 9987), "trilinear")
    mag = FILTERS.get(sampler.get("magFilter", 9729), "bilinear")
    chosen = "nearest" if mag == "nearest" and min_filter == "nearest" else min_filter
    if mag == "nearest" and chosen != "nearest":
        asset.skip(f"{what}: magFilter NEAREST with a linear minFilter: {chosen} used")
    texture = Texture(image=name, data=data, srgb=srgb, filter=chosen,  # type: ignore[arg-type]
                      wrap=wrap_s)  # type: ignore[arg-type]
    return texture, int(info.get("texCoord", 0))


def _material(f: _File, index: int | None, asset: Asset
              ) -> tuple[Material, bool, int, str]:
    """(material, doubleSided, texCoord set, name) of a glTF material."""
    if index is None:
        material_json: dict[str, Any] = {}
        name = "default"
    else:
        material_json = f.json["materials"][index]
        name = material_json.get("name") or f"material {index}"
    pbr = material_json.get("pbrMetallicRoughness", {})
    factor = [float(v) for v in pbr.get("baseColorFactor", [1, 1, 1, 1])]
    metallic = float(pbr.get("metallicFactor", 1.0))
    roughness = float(pbr.get("roughnessFactor", 1.0))
    extensions = material_json.get("extensions", {})
    unlit = "KHR_materials_unlit" in extensions
    what = f"material {name!r}"
    for extension in extensions:
        if extension not in SUPPORTED_EXTENSIONS:
            asset.skip(f"{what}: extension {extension} not supported: ignored")
    base_texture, emission_texture, tex_coord = _material_textures(f, material_json, what,
                                                                   asset)
    emissive = _emissive(material_json)
    base = (factor[0], factor[1], factor[2])
    colored_specular: tuple[float, float, float] = (0.0, 0.0, 0.0)
    if unlit:
        diffuse, specular, shininess, kind = base, (0.0, 0.0, 0.0), 0.0, "plastic"
    else:
        diffuse, specular, shininess, kind = pbr_to_classic(base, metallic, roughness)
        colored_specular = pbr_vertex_color_specular(base, metallic)
    if base_texture is not None and kind == "metal":
        base_texture = replace(base_texture, modulate_specular=True)
    alpha_mode = _alpha_mode(material_json, what, asset)
    material = Material(
        diffuse=diffuse, specular=specular, shininess=shininess, kind=kind,  # type: ignore[arg-type]
        emission=(emissive[0], emissive[1], emissive[2]), texture=base_texture,
        emission_texture=emission_texture, opacity=min(max(factor[3], 0.0), 1.0),
        alpha_mode=alpha_mode, alpha_cutoff=float(material_json.get("alphaCutoff", 0.5)),  # type: ignore[arg-type]
        unlit=unlit, vertex_color_specular=colored_specular)
    asset.materials[name] = {"baseColorFactor": factor, "metallicFactor": metallic,
                             "roughnessFactor": roughness, "emissiveFactor": emissive,
                             "alphaMode": alpha_mode.upper(),
                             "doubleSided": bool(material_json.get("doubleSided", False)),
                             "unlit": unlit}
    return material, bool(material_json.get("doubleSided", False)), tex_coord, name


def vertex_colour_default(asset: Asset, what: str) -> Material:
    """The material of a primitive with COLOR_0 and no material: glTF's default is a white
    rough metal (m = 1, r = 1), whose colour in the classic model is all in rho_s (rho_d =
    0): under direct lights alone its COLOR_0 would show only inside the broad specular
    lobe, dark elsewhere, where every viewer (lit by an environment too) shows the colours
    over the whole model. It is mapped as the white dielectric (m = 0, r = 1): rho_d = 1 x
    COLOR_0 (pbr_to_classic, the mapping table)."""
    diffuse, specular, shininess, kind = pbr_to_classic((1.0, 1.0, 1.0), 0.0, 1.0)
    asset.skip(f"{what}: no material: its COLOR_0 drawn as the diffuse colour of glTF's "
               "default white, as a dielectric (metallic 0), so the colours show as in "
               "glTF viewers")
    return Material(diffuse=diffuse, specular=specular, shininess=shininess,
                    kind=kind)  # type: ignore[arg-type]


def _material_textures(f: _File, material_json: dict[str, Any], what: str, asset: Asset
                       ) -> tuple[Texture | None, Texture | None, int]:
    """(baseColorTexture, emissiveTexture, the texCoord set they are drawn with). A mesh
    has one UV set, so an emissive map on another set than the base colour's is skipped;
    the maps with no term in the classic model are noted as ignored."""
    pbr = material_json.get("pbrMetallicRoughness", {})
    base_texture, tex_coord = _texture(f, pbr.get("baseColorTexture"), True,
                                       f"{what} baseColorTexture", asset)
    emission_texture, emissive_coord = _texture(f, material_json.get("emissiveTexture"), True,
                                                f"{what} emissiveTexture", asset)
    if base_texture is None:
        tex_coord = emissive_coord
    elif emission_texture is not None and emissive_coord != tex_coord:
        asset.skip(f"{what}: emissiveTexture uses TEXCOORD_{emissive_coord}, the base colour "
                   f"TEXCOORD_{tex_coord}: the emissive map is skipped (one UV set per mesh)")
        emission_texture = None
    for key in ("normalTexture", "occlusionTexture"):
        if key in material_json:
            asset.skip(f"{what}: {key} has no term in the classic model: ignored")
    if "metallicRoughnessTexture" in pbr:
        asset.skip(f"{what}: metallicRoughnessTexture ignored (one metallic and roughness "
                   "per material: the factors)")
    return base_texture, emission_texture, tex_coord


def _emissive(material_json: dict[str, Any]) -> list[float]:
    """Ke = emissiveFactor x KHR_materials_emissive_strength, each channel at most
    MAX_INTENSITY."""
    extensions = material_json.get("extensions", {})
    strength = float(extensions.get("KHR_materials_emissive_strength", {})
                     .get("emissiveStrength", 1.0))
    return [min(float(v) * strength, MAX_INTENSITY)
            for v in material_json.get("emissiveFactor", [0, 0, 0])]


def _alpha_mode(material_json: dict[str, Any], what: str, asset: Asset) -> str:
    """alphaMode in lower case: opaque, mask or blend; an unknown one is drawn opaque."""
    alpha_mode = str(material_json.get("alphaMode", "OPAQUE")).lower()
    if alpha_mode not in ("opaque", "mask", "blend"):
        asset.skip(f"{what}: alphaMode {alpha_mode!r} unknown: drawn opaque")
        alpha_mode = "opaque"
    return alpha_mode


def _triangles(mode: int, indices: npt.NDArray[np.int64]) -> npt.NDArray[np.int64]:
    if mode == 4:
        return indices[:len(indices) // 3 * 3].reshape(-1, 3)
    k = np.arange(len(indices) - 2)
    if mode == 5:  # strip: every other triangle flipped to keep the winding
        even = k % 2 == 0
        a = indices[k]
        b = np.where(even, indices[k + 1], indices[k + 2])
        c = np.where(even, indices[k + 2], indices[k + 1])
        return np.stack([a, b, c], axis=1)
    return np.stack([np.full(len(k), indices[0]), indices[k + 1], indices[k + 2]], axis=1)


def read_gltf(path: Path, crease_angle: float = DEFAULT_CREASE_ANGLE) -> Asset:
    """A glTF 2.0 file (see the module docstring)."""
    asset = Asset(str(path), "glTF 2.0")
    f = _File(path)
    _check_extensions(f, asset)
    reader = _SceneReader(f, asset, crease_angle)
    for index, node, world in _walk(f.json.get("nodes", []), _scene_roots(f.json, asset),
                                    f.path):
        reader.node(index, node, world)
    if not asset.parts:
        raise MeshError(f"mesh file {str(path)!r} holds no triangles in its scene")
    return asset


def _check_extensions(f: _File, asset: Asset) -> None:
    """A required extension pyshade does not read stops the read; a used one is noted."""
    document = f.json
    for extension in document.get("extensionsRequired", []):
        if extension not in SUPPORTED_EXTENSIONS:
            raise MeshError(f"{f.path}: requires extension {extension}, which pyshade does "
                            "not read (for KHR_draco_mesh_compression / "
                            "EXT_meshopt_compression: re-export uncompressed)")
    for extension in document.get("extensionsUsed", []):
        if extension not in SUPPORTED_EXTENSIONS and extension not in \
                document.get("extensionsRequired", []):
            asset.skip(f"extension {extension} is used by the file but not read by pyshade")


def _scene_roots(document: dict[str, Any], asset: Asset) -> list[int]:
    """The root nodes of the scene drawn: ``scene`` (default 0), or, in a file without
    scenes, every node no other node lists as a child; other scenes are noted skipped."""
    nodes = document.get("nodes", [])
    scene_index = document.get("scene", 0)
    scenes = document.get("scenes", [])
    roots: list[int] = scenes[scene_index]["nodes"] if scenes else [
        i for i in range(len(nodes)) if not any(i in n.get("children", []) for n in nodes)]
    if len(scenes) > 1:
        asset.skip(f"{len(scenes) - 1} other scene(s) in the file skipped (scene "
                   f"{scene_index} drawn)")
    return roots


def _walk(nodes: list[dict[str, Any]], roots: list[int], path: Path
          ) -> Iterator[tuple[int, dict[str, Any], npt.NDArray[np.float64]]]:
    """Every node under ``roots``, depth first in file order, with its model-to-world
    matrix (its parents' matrices times its own). glTF's hierarchy is disjoint trees, so a
    node reached twice (a cycle, or two parents) is refused: it would never end."""
    stack = [(root, np.eye(4)) for root in reversed(roots)]
    seen: set[int] = set()
    while stack:
        index, parent = stack.pop()
        if index in seen:
            raise MeshError(f"{path}: glTF node {index} is reached twice in the scene's "
                            "hierarchy (a cycle in 'children', or a node with two parents); "
                            "glTF nodes form disjoint trees")
        seen.add(index)
        node = nodes[index]
        world = parent @ _node_matrix(node)
        stack.extend((child, world) for child in reversed(node.get("children", [])))
        yield index, node, world


class _SceneReader:
    """Turns the scene's nodes into the asset's parts, cameras and lights; each material
    is converted once, each (mesh, primitive, UV set) built once however many nodes use
    it."""

    def __init__(self, f: _File, asset: Asset, crease_angle: float) -> None:
        self.f, self.asset, self.crease_angle = f, asset, crease_angle
        self.materials: dict[int | None, tuple[Material, bool, int, str]] = {}
        self.meshes: dict[tuple[int, int, int], tuple[Any, str]] = {}
        self.lights = (f.json.get("extensions", {}).get("KHR_lights_punctual", {})
                       .get("lights", []))

    def node(self, index: int, node: dict[str, Any], world: npt.NDArray[np.float64]) -> None:
        """One node's camera, light and mesh primitives, placed by ``world``."""
        document, asset = self.f.json, self.asset
        if "skin" in node or "weights" in node:
            asset.skip(f"node {index}: skinning / morph weights not applied (bind pose drawn)")
        if "camera" in node:
            asset.cameras.append(_camera(document["cameras"][node["camera"]], world,
                                         node.get("name") or f"camera {node['camera']}"))
        light_ref = node.get("extensions", {}).get("KHR_lights_punctual")
        if light_ref is not None:
            asset.lights.append(_light(self.lights[light_ref["light"]], world, asset))
        if "mesh" not in node:
            return
        mesh_json = document["meshes"][node["mesh"]]
        mesh_name = mesh_json.get("name") or f"mesh {node['mesh']}"
        for p, primitive in enumerate(mesh_json["primitives"]):
            self.primitive(node["mesh"], mesh_name, p, primitive, world)

    def primitive(self, mesh_index: int, mesh_name: str, p: int, primitive: dict[str, Any],
                  world: npt.NDArray[np.float64]) -> None:
        """One primitive as a part, unless it draws no triangles (noted)."""
        asset = self.asset
        mode = primitive.get("mode", 4)
        if mode not in (4, 5, 6):
            asset.skip(f"mesh {mesh_name!r} primitive {p}: mode {MODES.get(mode, mode)} "
                       "skipped (pyshade draws triangles)")
            return
        if primitive.get("targets"):
            asset.skip(f"mesh {mesh_name!r} primitive {p}: morph targets not applied")
        material_index = primitive.get("material")
        if material_index not in self.materials:
            self.materials[material_index] = _material(self.f, material_index, asset)
        material, double_sided, tex_coord, material_name = self.materials[material_index]
        key = (mesh_index, p, tex_coord)
        if key not in self.meshes:
            self.meshes[key] = _primitive(self.f, primitive, f"{mesh_name}[{p}]", tex_coord,
                                          self.crease_angle, asset)
        mesh, how = self.meshes[key]
        if mesh is None:
            return
        if material.texture is not None and mesh.uvs is None:
            asset.skip(f"mesh {mesh_name!r} primitive {p}: material {material_name!r} has "
                       f"a texture but the primitive no TEXCOORD_{tex_coord}: untextured")
            material = replace(material, texture=None, emission_texture=None)
        if material_index is None and mesh.colors is not None:
            material = vertex_colour_default(asset, f"mesh {mesh_name!r} primitive {p}")
        asset.parts.append(AssetPart(mesh, material, world, f"{mesh_name}[{p}]", how,
                                     two_sided=double_sided, material_name=material_name))


def _primitive(f: _File, primitive: dict[str, Any], name: str, tex_coord: int,
               crease_angle: float, asset: Asset) -> tuple[Any, str]:
    attributes = primitive["attributes"]
    positions = f.accessor(attributes["POSITION"])
    indices = (f.accessor(primitive["indices"], normalize=False).reshape(-1).astype(np.int64)
               if "indices" in primitive else np.arange(len(positions)))
    faces = _triangles(primitive.get("mode", 4), indices)
    if len(faces) == 0:
        asset.skip(f"{name}: no whole triangle: skipped")
        return None, ""
    normals = f.accessor(attributes["NORMAL"]) if "NORMAL" in attributes else None
    uv_key = f"TEXCOORD_{tex_coord}"
    uvs = None
    if uv_key in attributes:
        uv = f.accessor(attributes[uv_key])
        uvs = np.stack([uv[:, 0], 1.0 - uv[:, 1]], axis=1)  # glTF's v runs down the image
    colours = None
    if "COLOR_0" in attributes:
        c = np.clip(f.accessor(attributes["COLOR_0"]), 0.0, 1.0)
        colours = c if c.shape[1] == 4 else np.concatenate([c, np.ones((len(c), 1))], axis=1)
    for key in attributes:
        if key not in ("POSITION", "NORMAL", uv_key, "COLOR_0") and not key.startswith(
                "TEXCOORD_"):
            asset.skip(f"{name}: attribute {key} not used")
    return indexed_mesh(name, positions, faces, normals, uvs, colours, crease_angle)


def _camera(camera: dict[str, Any], world: npt.NDArray[np.float64], name: str) -> AssetCamera:
    # The camera looks along its node's -z with +y up; scale is removed from the axes.
    matrix = world.copy()
    for axis in range(3):
        length = np.linalg.norm(matrix[:3, axis])
        if length > 0:
            matrix[:3, axis] /= length
    if camera.get("type") == "orthographic":
        o = camera["orthographic"]
        return AssetCamera(matrix, 45.0, float(o["znear"]), float(o["zfar"]),
                           float(o["xmag"]) / float(o["ymag"]), "orthographic",
                           float(o["ymag"]), name)
    p = camera["perspective"]
    return AssetCamera(matrix, math.degrees(float(p["yfov"])), float(p["znear"]),
                       float(p["zfar"]) if "zfar" in p else None,
                       float(p["aspectRatio"]) if "aspectRatio" in p else None, name=name)


def _light(light: dict[str, Any], world: npt.NDArray[np.float64], asset: Asset) -> Light:
    """KHR_lights_punctual: colour x intensity as Ld and Ls; point and spot lights fall off
    as 1 / d^2 (attenuation (0, 0, 1)), as the extension defines; a spot's outer cone is its
    cut-off (the smooth inner-to-outer falloff is not modelled: reported)."""
    colour = [min(float(c) * float(light.get("intensity", 1.0)), MAX_INTENSITY)
              for c in light.get("color", [1, 1, 1])]
    rgb = (colour[0], colour[1], colour[2])
    forward = -world[:3, 2] / (np.linalg.norm(world[:3, 2]) or 1.0)
    position = (float(world[0, 3]), float(world[1, 3]), float(world[2, 3]))
    kind = light.get("type")
    if "range" in light:
        asset.skip(f"light {light.get('name', '')!r}: range not modelled (1 / d^2 everywhere)")
    if kind == "directional":
        return Light("directional", diffuse=rgb, specular=rgb,
                     direction=(float(-forward[0]), float(-forward[1]), float(-forward[2])))
    direction = (float(forward[0]), float(forward[1]), float(forward[2]))
    if kind == "spot":
        spot = light.get("spot", {})
        outer = math.degrees(float(spot.get("outerConeAngle", math.pi / 4)))
        asset.skip(f"spot light {light.get('name', '')!r}: hard cone at the outer angle "
                   f"{outer:.3g} deg (the inner-to-outer falloff is not modelled)")
        return Light("spot", diffuse=rgb, specular=rgb, position=position, direction=direction,
                     attenuation=(0.0, 0.0, 1.0), spot_cutoff=min(outer, 90.0))
    return Light("point", diffuse=rgb, specular=rgb, position=position,
                 attenuation=(0.0, 0.0, 1.0))
