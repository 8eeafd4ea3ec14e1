"""COLLADA 1.4 / 1.5 (.dae), read through pycollada.

Triangles, polylists and polygons (fanned into triangles by pycollada) with VERTEX, NORMAL,
the first TEXCOORD set and COLOR; the node hierarchy placing each ``instance_geometry``
with its ``bind_material`` symbols; ``<unit meter>`` (lengths scaled to metres) and
``<up_axis>`` (Z_UP and X_UP turned to pyshade's Y-up); images through their samplers.
Lines, controllers (skins, morphs), cameras and lights are reported as skipped.

COLLADA's common profile is the classic model, so each field maps to one of pyshade's
(``docs/mesh-files.md`` has the table):

    emission -> emission       ambient -> rho_a      diffuse -> rho_d
    specular -> rho_s          shininess -> f        (phong: specular_model phong;
    blinn: blinn; lambert: rho_s = 0; constant: unlit, rho_d = 0, so emission alone)
    opacity = transparent.a x transparency            (opaque="A_ONE", the default)
    opacity = 1 - luminance(transparent.rgb) x transparency   (opaque="RGB_ZERO")

A texture in diffuse is the texture (rho_d white, as COLLADA replaces the colour by the
map), in emission the emission texture, in specular the specular texture, in transparent
the opacity texture (its alpha, A_ONE). ``reflective`` / ``reflectivity`` are listed by
``pyshade info`` but not drawn: a mesh file's scene has no environment to reflect.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from ...errors import MeshError
from ..model import MAX_INTENSITY, Material, Texture, Vec3
from .asset import Asset, AssetPart
from .build import indexed_mesh
from .file_materials import default_material
from .image_paths import find_image
from .normals import DEFAULT_CREASE_ANGLE

# COLLADA's up axis -> the rotation taking it to +y (column vectors, model to world)
UP_AXIS_TO_Y = {
    "Y_UP": np.eye(3),
    "Z_UP": np.array([[1.0, 0, 0], [0, 0, 1], [0, -1, 0]]),  # (x, y, z) -> (x, z, -y)
    "X_UP": np.array([[0.0, -1, 0], [1, 0, 0], [0, 0, 1]]),  # (x, y, z) -> (-y, x, z)
}
NEAREST_FILTERS = ("NEAREST", "NEAREST_MIPMAP_NEAREST", "NEAREST_MIPMAP_LINEAR")
SHADERS = ("phong", "blinn", "lambert", "constant")
RGB_ZERO_WEIGHTS = (0.212671, 0.715160, 0.072169)  # COLLADA 1.4.1 spec, luminance of RGB_ZERO


def read_dae(path: Path, crease_angle: float = DEFAULT_CREASE_ANGLE,
             up_axis: bool = True) -> Asset:
    """A COLLADA file (see the module docstring); ``up_axis=False`` keeps the file's own
    axes (its unit still applies), as a URDF link mesh is drawn."""
    import collada
    from lxml.etree import LxmlError

    asset = Asset(str(path), "COLLADA")
    ignored = [collada.common.DaeUnsupportedError, collada.common.DaeBrokenRefError]
    try:
        document = collada.Collada(str(path), ignore=ignored)
        broken = _unloaded_materials(document)
        if broken:
            # pycollada drops a whole <instance_geometry> that binds a material it could not
            # load (an effect naming a missing surface, say): unbind those instead.
            asset.skip(f"material(s) {', '.join(sorted(broken))} could not be read (broken "
                       "references in the file): their geometry is drawn in the default")
            document = collada.Collada(_unbound(path, broken), ignore=ignored)
        bound = list(document.scene.objects("geometry")) if document.scene is not None else []
    except (collada.common.DaeError, LxmlError, AttributeError) as exc:
        # pycollada raises AttributeError on elements missing where it expects them
        raise MeshError(f"{path}: not a readable COLLADA document ({type(exc).__name__}: "
                        f"{exc}); is it complete and valid?") from None
    if document.scene is None:
        raise MeshError(f"{path}: the COLLADA file has no <scene> to draw (no "
                        "instance_visual_scene)")
    root = _root_matrix(document, asset, up_axis)
    _note_unused(document, asset)
    for geometry in bound:
        for index, primitive in enumerate(geometry.original.primitives):
            _add_primitive(asset, path, geometry, index, primitive, root, crease_angle)
    if not asset.parts:
        raise MeshError(f"mesh file {str(path)!r} holds no triangles in its scene (no "
                        "instance_geometry with triangles, polylist or polygons)")
    return asset


def _unloaded_materials(document: Any) -> set[str]:
    """Ids of the materials ``<instance_material>`` elements bind that pycollada did not
    load."""
    loaded = {material.id for material in document.materials}
    targets = {node.get("target", "")[1:] for node in
               document.xmlnode.iter("{*}instance_material")}
    return targets - loaded - {""}


def _unbound(path: Path, broken: set[str]) -> Any:
    """The document with the ``<instance_material>`` elements naming ``broken`` removed."""
    import io

    from lxml import etree

    tree = etree.parse(str(path))
    for node in list(tree.iter("{*}instance_material")):
        if node.get("target", "")[1:] in broken:
            node.getparent().remove(node)
    return io.BytesIO(etree.tostring(tree))


def _root_matrix(document: Any, asset: Asset, up_axis: bool) -> npt.NDArray[np.float64]:
    """Scale to metres and turn the file's up axis to +y (where ``up_axis``)."""
    meter = document.assetInfo.unitmeter
    scale = 1.0 if meter is None else float(meter)
    if not np.isfinite(scale) or scale <= 0:
        asset.skip(f"<unit meter={meter}> is not a positive length: read as 1")
        scale = 1.0
    up = str(document.assetInfo.upaxis or "Y_UP") if up_axis else "Y_UP"
    matrix = np.eye(4)
    matrix[:3, :3] = UP_AXIS_TO_Y.get(up, np.eye(3)) * scale
    notes = []
    if scale != 1.0:
        notes.append(f"unit {scale:g} m")
    if up != "Y_UP":
        notes.append(f"{up} turned to Y-up")
    if notes:
        asset.notes.append(", ".join(notes))
    return matrix


def _note_unused(document: Any, asset: Asset) -> None:
    for what, items in (("controller (skin/morph)", document.controllers),
                        ("camera", document.cameras), ("light", document.lights)):
        if len(items):
            asset.skip(f"{len(items)} {what}(s) skipped: pyshade draws the static geometry "
                       "and frames its own camera and lights")


def _add_primitive(asset: Asset, path: Path, geometry: Any, index: int, primitive: Any,
                   root: npt.NDArray[np.float64], crease_angle: float) -> None:
    import collada

    label = f"{geometry.original.name or geometry.original.id}:{index}"
    if isinstance(primitive, collada.lineset.LineSet):
        asset.skip(f"geometry {label!r}: lines skipped: pyshade draws triangles only")
        return
    if isinstance(primitive, collada.polylist.Polylist):  # polygons too (a subclass)
        primitive = primitive.triangleset()
    if not isinstance(primitive, collada.triangleset.TriangleSet):
        asset.skip(f"geometry {label!r}: {type(primitive).__name__} skipped")
        return
    if primitive.ntriangles == 0 or primitive.vertex is None:
        return
    symbol = primitive.material
    bound = geometry.materialnodebysymbol.get(symbol)
    effect = None if bound is None or bound.target is None else bound.target.effect
    mesh, how = _mesh(f"{path.name}:{label}", primitive, crease_angle)
    if effect is None:
        material, two_sided, name = default_material(mesh.colors is not None), None, ""
        if symbol:
            asset.skip(f"geometry {label!r}: material symbol {symbol!r} is not bound "
                       "(bind_material): default drawn")
    else:
        name = bound.target.name or bound.target.id
        material, two_sided = effect_material(effect, path.parent, asset, name)
    matrix = root @ np.asarray(geometry.matrix, np.float64)
    if not np.isfinite(matrix).all():
        raise MeshError(f"{path}: geometry {label!r} is placed by a non-finite node "
                        "transform; repair the <node> matrices")
    asset.parts.append(AssetPart(mesh, material, matrix, label, how, two_sided, name))


def _corner_index(primitive: Any, semantic: str) -> tuple[Any, Any] | None:
    """(data rows, per-corner index) of the first input with this semantic, else None."""
    inputs = primitive.sources.get(semantic) or []
    if not inputs:
        return None
    offset, source = inputs[0][0], inputs[0][4]
    return np.asarray(source.data, np.float64), np.asarray(primitive.index)[:, :, offset]


def _mesh(name: str, primitive: Any, crease_angle: float) -> tuple[Any, str]:
    """Corners sharing position, normal, UV and colour rows share a vertex."""
    positions = np.asarray(primitive.vertex, np.float64)
    columns = [np.asarray(primitive.vertex_index).reshape(-1)]
    rows: list[npt.NDArray[np.float64] | None] = []
    for semantic in ("NORMAL", "TEXCOORD", "COLOR"):
        found = _corner_index(primitive, semantic)
        if found is None:
            rows.append(None)
            columns.append(np.zeros_like(columns[0]))
            continue
        data, corner = found
        corner = corner.reshape(-1)
        if len(data) == 0 or corner.min() < 0 or corner.max() >= len(data):
            raise MeshError(f"{name}: a {semantic} index is outside the {len(data)} given")
        rows.append(data)
        columns.append(corner)
    if columns[0].min() < 0 or columns[0].max() >= len(positions):
        raise MeshError(f"{name}: a vertex index is outside the {len(positions)} positions")
    keys, inverse = np.unique(np.stack(columns, axis=1), axis=0, return_inverse=True)
    faces = inverse.reshape(-1, 3)
    normal_rows, uv_rows, colour_rows = rows
    normals = None if normal_rows is None else normal_rows[keys[:, 1], :3]
    uvs = None if uv_rows is None else uv_rows[keys[:, 2], :2]
    colours = None
    if colour_rows is not None:
        rgba = colour_rows[keys[:, 3]]
        alpha = rgba[:, 3:4] if rgba.shape[1] >= 4 else np.ones((len(rgba), 1))
        colours = np.clip(np.concatenate([rgba[:, :3], alpha], axis=1), 0.0, 1.0)
    return indexed_mesh(name, positions[keys[:, 0]], faces, normals, uvs, colours,
                        crease_angle)


def _rgb(value: Any) -> Vec3:
    rgb = [min(max(float(c), 0.0), MAX_INTENSITY) for c in tuple(value)[:3]]
    return (rgb[0], rgb[1], rgb[2])


def _texture(value: Any, base_dir: Path, srgb: bool, what: str, asset: Asset,
             material: str) -> Texture | None:
    """The image a ``<texture>`` names through its sampler and surface (else noted)."""
    sampler = value.sampler
    image = sampler.surface.image if sampler.surface is not None else None
    if image is None or not image.path:
        asset.skip(f"material {material!r}: {what} texture has no image: skipped")
        return None
    from urllib.parse import unquote
    target, moved = find_image(unquote(str(image.path).removeprefix("file://")), base_dir)
    if target is None:
        asset.skip(f"material {material!r}: {what} image {image.path!r} not found next to "
                   "the file: skipped")
        return None
    if moved:
        asset.skip(f"material {material!r}: {what} {moved}")
    filters = {sampler.minfilter, sampler.magfilter} - {None}
    nearest = bool(filters) and filters <= set(NEAREST_FILTERS)
    return Texture(image=str(target), srgb=srgb, filter="nearest" if nearest else "bilinear")


def _opacity(effect: Any, asset: Asset, name: str) -> tuple[float, bool]:
    """Opacity from transparent and transparency by the opaque mode; True where the
    transparent field is a texture (drawn as the opacity texture)."""
    import collada

    transparency = effect.transparency
    factor = 1.0 if isinstance(transparency, collada.material.Map) else float(transparency)
    transparent = effect.transparent
    if transparent is None:  # no <transparent>: opaque whatever transparency says
        return 1.0, False
    if isinstance(transparent, collada.material.Map):
        return min(max(factor, 0.0), 1.0), True
    if effect.opaque_mode == collada.material.OPAQUE_MODE.RGB_ZERO:
        luminance = sum(w * float(c) for w, c in zip(RGB_ZERO_WEIGHTS, transparent[:3],
                                                       strict=True))
        opacity = 1.0 - luminance * factor
    else:
        opacity = float(transparent[3]) * factor
    if not np.isfinite(opacity):
        asset.skip(f"material {name!r}: transparency is not a number: drawn opaque")
        return 1.0, False
    if opacity <= 0.0:
        # Exporters that write transparency 0 for "not transparent" under A_ONE (SketchUp,
        # 3ds Max's old exporter) would otherwise vanish; viewers draw them opaque.
        asset.skip(f"material {name!r}: transparent/transparency make it fully transparent "
                   "(opacity 0), which exporters write for opaque: drawn opaque")
        return 1.0, False
    return min(opacity, 1.0), False


def effect_material(effect: Any, base_dir: Path, asset: Asset, name: str
                    ) -> tuple[Material, bool | None]:
    """The pyshade material of a common-profile effect (module docstring), and whether it
    is double-sided (None where the file does not say)."""
    import collada

    shader = effect.shadingtype
    if shader not in SHADERS:
        asset.skip(f"material {name!r}: shader {shader!r} drawn as phong")
        shader = "phong"
    fields: dict[str, Any] = {}
    for key, value in (("emission", effect.emission), ("ambient", effect.ambient),
                       ("diffuse", effect.diffuse), ("specular", effect.specular)):
        if isinstance(value, collada.material.Map):
            target = {"diffuse": "texture", "emission": "emission_texture",
                      "specular": "specular_texture"}.get(key)
            texture = (None if target is None else
                       _texture(value, base_dir, True, key, asset, name))
            if texture is None and target is None:
                asset.skip(f"material {name!r}: {key} texture not supported: its colour "
                           "drawn white")
            if texture is not None and target is not None:
                fields[target] = texture
            fields[key] = (1.0, 1.0, 1.0)
        elif value is not None:
            fields[key] = _rgb(value)
    shininess = effect.shininess
    if isinstance(shininess, collada.material.Map) or shininess is None:
        shininess = 0.0
    fields["shininess"] = min(max(float(shininess), 0.0), MAX_INTENSITY)
    if not np.isfinite(fields["shininess"]):
        fields["shininess"] = 0.0
    opacity, opacity_map = _opacity(effect, asset, name)
    if opacity_map:
        fields["opacity_texture"] = _texture(effect.transparent, base_dir, False,
                                             "transparent", asset, name)
    translucent = opacity < 1.0 or fields.get("opacity_texture") is not None
    if shader == "constant":
        # COLLADA's constant is emission (+ ambient x the scene's ambient, which a mesh
        # file's scene does not set); pyshade's unlit draws rho_d + emission.
        fields["diffuse"] = (0.0, 0.0, 0.0)
        fields.pop("texture", None)
    if shader in ("lambert", "constant"):
        fields["specular"] = (0.0, 0.0, 0.0)
        fields.pop("specular_texture", None)
    reflectivity = effect.reflectivity
    if isinstance(reflectivity, (int, float)) and reflectivity > 0:
        asset.notes.append(f"material {name!r}: reflectivity {reflectivity:g} not drawn "
                           "(a mesh file's scene has no environment to reflect)")
    asset.materials[name] = {"shader": shader, **{
        key: _described(getattr(effect, key)) for key in collada.material.Effect.supported
        if getattr(effect, key, None) is not None}, "opaque": effect.opaque_mode}
    material = Material(
        specular_model="phong" if shader == "phong" else "blinn", opacity=opacity,
        alpha_mode="blend" if translucent else "opaque", unlit=shader == "constant",
        **fields)
    return material, (True if effect.double_sided else None)


def _described(value: Any) -> str:
    import collada

    if isinstance(value, collada.material.Map):
        image = value.sampler.surface.image if value.sampler.surface is not None else None
        return f"texture {getattr(image, 'path', None)!r} ({value.texcoord})"
    if isinstance(value, tuple):
        return "[" + ", ".join(f"{float(c):.4g}" for c in value) + "]"
    return f"{value:.4g}" if isinstance(value, float) else str(value)
