"""The shapes of a glTF document's JSON, checked before anything is read from it.

The glTF 2.0 schema gives each property one type; a file whose ``uri`` is a number or
whose ``materials`` are not objects is refused here with the property's path and the type
it must have, instead of failing wherever the reader first touches it. Only the
properties pyshade reads are checked (``extras`` and unknown extensions are left alone);
index ranges are checked where the index is used.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from ...errors import MeshError

# property name -> expected kind; the same name means the same thing across glTF's objects
INDICES = {"bufferView", "buffer", "source", "sampler", "index", "mesh", "camera", "material",
           "indices", "skin", "scene", "texCoord", "count", "componentType", "byteOffset",
           "byteLength", "byteStride", "mode", "light", "wrapS", "wrapT", "minFilter",
           "magFilter"}
NUMBERS = {"metallicFactor", "roughnessFactor", "alphaCutoff", "yfov", "znear", "zfar",
           "aspectRatio", "xmag", "ymag", "intensity", "range", "strength",
           "emissiveStrength", "innerConeAngle", "outerConeAngle"}
VECTORS = {"translation": 3, "rotation": 4, "matrix": 16, "baseColorFactor": 4,
           "emissiveFactor": 3, "color": 3, "min": 0, "max": 0, "weights": 0}
STRINGS = {"uri", "name", "alphaMode", "type", "mimeType", "version", "generator"}
BOOLEANS = {"normalized", "doubleSided"}
OBJECT_LISTS = {"accessors", "bufferViews", "buffers", "cameras", "images", "materials",
                "meshes", "samplers", "scenes", "textures", "primitives", "lights",
                "targets"}
OBJECTS = {"asset", "pbrMetallicRoughness", "attributes", "perspective", "orthographic",
           "baseColorTexture", "emissiveTexture", "normalTexture", "occlusionTexture",
           "metallicRoughnessTexture", "sparse", "spot", "extensions",
           "KHR_lights_punctual", "KHR_materials_emissive_strength", "KHR_materials_unlit"}
INDEX_LISTS = {"children"}
NAME_LISTS = {"extensionsUsed", "extensionsRequired"}
SKIPPED = {"extras"}


def check_shapes(document: Any, path: Path) -> None:
    """MeshError naming the first property whose JSON type breaks the schema."""
    if not isinstance(document, dict):
        raise MeshError(f"{path}: the glTF JSON must be an object, not {_kind(document)}")
    _object(document, "", path, top=True)


def _kind(value: Any) -> str:
    return {dict: "an object", list: "an array", str: "a string", bool: "a boolean",
            type(None): "null"}.get(type(value), f"the number {value!r}")


def _fail(where: str, value: Any, expected: str, path: Path) -> MeshError:
    return MeshError(f"{path}: glTF property {where} is {_kind(value)}; it must be "
                     f"{expected} (glTF 2.0 schema)")


def _object(node: dict[str, Any], where: str, path: Path, top: bool = False) -> None:
    for key, value in node.items():
        here = f"{where}.{key}" if where else key
        if key in SKIPPED:
            continue
        if (top and key == "nodes") or key in OBJECT_LISTS:
            if not isinstance(value, list) or not all(isinstance(v, dict) for v in value):
                raise _fail(here, value, "an array of objects", path)
            for i, item in enumerate(value):
                _object(item, f"{here}[{i}]", path)
        elif key == "nodes" or key in INDEX_LISTS:  # a scene's root nodes, a node's children
            if not isinstance(value, list) or not all(_is_index(v) for v in value):
                raise _fail(here, value, "an array of indices (integers >= 0)", path)
        elif key == "scale":  # a node's 3 factors, or a normal texture's one number
            if not (_is_number(value) or _is_vector(value, 3)):
                raise _fail(here, value, "3 finite numbers", path)
        elif key in OBJECTS or where.endswith("extensions"):
            if not isinstance(value, dict):
                raise _fail(here, value, "an object", path)
            if key == "attributes":
                bad = [k for k, v in value.items() if not _is_index(v)]
                if bad:
                    raise _fail(f"{here}.{bad[0]}", value[bad[0]], "an accessor index", path)
            elif key == "sparse":  # its "indices" is an object, not an accessor index
                _sparse(value, here, path)
            else:
                _object(value, here, path)
        else:
            _scalar(key, value, here, path)


def _sparse(sparse: dict[str, Any], where: str, path: Path) -> None:
    """A sparse accessor's count, and its indices' and values' bufferView, byteOffset and
    (for indices) componentType."""
    if not _is_index(sparse.get("count")):
        raise _fail(f"{where}.count", sparse.get("count"), "an integer >= 1", path)
    for part, keys in (("indices", ("bufferView", "byteOffset", "componentType")),
                       ("values", ("bufferView", "byteOffset"))):
        value = sparse.get(part)
        if not isinstance(value, dict):
            raise _fail(f"{where}.{part}", value, "an object", path)
        for key in keys:
            if (key in value or key != "byteOffset") and not _is_index(value.get(key)):
                raise _fail(f"{where}.{part}.{key}", value.get(key),
                            "an integer >= 0", path)


def _scalar(key: str, value: Any, here: str, path: Path) -> None:
    if key in INDICES and not _is_index(value):
        raise _fail(here, value, "an index (an integer >= 0)", path)
    if key in NUMBERS and not _is_number(value):
        raise _fail(here, value, "a finite number", path)
    if key in VECTORS and not _is_vector(value, VECTORS[key]):
        size = VECTORS[key]
        raise _fail(here, value, f"{size or 'an array of'} finite numbers", path)
    if key in STRINGS and not isinstance(value, str):
        raise _fail(here, value, "a string", path)
    if key in BOOLEANS and not isinstance(value, bool):
        raise _fail(here, value, "true or false", path)
    if key in NAME_LISTS and not (isinstance(value, list)
                                  and all(isinstance(v, str) for v in value)):
        raise _fail(here, value, "an array of extension names", path)


def _is_index(value: Any) -> bool:
    return isinstance(value, int) and not isinstance(value, bool) and value >= 0


def _is_number(value: Any) -> bool:
    return (isinstance(value, (int, float)) and not isinstance(value, bool)
            and math.isfinite(value))


def _is_vector(value: Any, size: int) -> bool:
    return (isinstance(value, list) and (size == 0 or len(value) == size)
            and all(_is_number(v) for v in value))
