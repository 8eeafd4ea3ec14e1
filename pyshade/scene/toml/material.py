"""Material tables (or a named material), with their texture tables."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from typing import Any

from ...errors import SceneError, UnknownNameError, did_you_mean
from ..model import GL_DEFAULT_MATERIAL, Material, Texture, check_material, check_texture
from ..model.rules import Text
from ..texels import texture_texels
from .table import Table

TEXTURE_FIELDS = ("checker_colors", "filter", "wrap", "scale", "modulate_specular")
MAP_NAMES = ("emission", "specular", "opacity")


def texture(source: str, key: str, data: Any, base_dir: Path, colour: bool = True) -> Texture:
    """A texture table (or "file" / "checker"); ``colour`` False for data maps (opacity),
    whose images are not sRGB-encoded unless the table says srgb = true."""
    if isinstance(data, str):  # texture = "wood.png" or "checker"
        data = {"checker": [8, 8]} if data == "checker" else {"image": data}
    table = Table(source, key, data)
    image = table.take(Texture, "image")
    made = Texture(image=image, checker=table.take(Texture, "checker"),
                   srgb=table.take(Texture, "srgb", image is not None and colour),
                   **{name: table.take(Texture, name) for name in TEXTURE_FIELDS})
    table.finish()
    check_texture(made, source, key)
    if image is not None:
        path = Path(image) if Path(image).is_absolute() else base_dir / image
        if not path.is_file():
            raise SceneError(source, table.key("image"), f"texture file {str(path)!r} does not "
                             "exist (paths are relative to the scene file)")
        made = replace(made, image=str(path))
        try:
            texture_texels(made)
        except SceneError as exc:
            raise SceneError(source, table.key("image"), exc.problem) from None
    return made


def _base(table: Table, name: str | None, gl21: bool) -> Material:
    from ..named_materials import MATERIAL_NAMES, named_material

    if name is None:
        return GL_DEFAULT_MATERIAL if gl21 else Material()
    try:
        return named_material(name)
    except UnknownNameError:
        raise SceneError(table.source, table.key("name"),
                         f"unknown material {name!r}{did_you_mean(name, MATERIAL_NAMES)}",
                         ", ".join(MATERIAL_NAMES)) from None


def _maps(table: Table, base_dir: Path) -> dict[str, Any]:
    maps: dict[str, Any] = {}
    if table.has("texture"):
        maps["texture"] = texture(table.source, table.key("texture"), table.data["texture"],
                                  base_dir)
    for name in MAP_NAMES:
        if table.has(f"{name}_texture"):
            maps[f"{name}_texture"] = texture(table.source, table.key(f"{name}_texture"),
                                              table.data[f"{name}_texture"], base_dir,
                                              colour=name != "opacity")
    table.used.update({"texture", *(f"{name}_texture" for name in MAP_NAMES)})
    return maps


def material(source: str, prefix: str, data: Any, gl21: bool = False,
             base_dir: Path = Path(".")) -> Material:
    """A material table, or a named material (``material = "gold"``), over pyshade's
    default material (glMaterial's under lighting = "gl21")."""
    if isinstance(data, str):  # material = "gold"
        data = {"name": data}
    table = Table(source, prefix, data)
    name = table.get("name", Text().parse, None)
    base = _base(table, name, gl21)
    kind = table.take(Material, "kind", base.kind)
    diffuse = table.take(Material, "diffuse", base.diffuse)
    # A metal's highlight takes the metal's colour unless its rho_s is given.
    default_specular = diffuse if kind == "metal" and name is None else base.specular
    made = Material(
        diffuse=diffuse, kind=kind,
        ambient=table.take(Material, "ambient", base.ambient if name or gl21 else diffuse),
        specular=table.take(Material, "specular", default_specular),
        emission=table.take(Material, "emission", base.emission),
        shininess=table.take(Material, "shininess", base.shininess),
        specular_model=table.take(Material, "specular_model", base.specular_model),
        fresnel=table.take(Material, "fresnel", False),  # off unless given, named or not
        **{field: table.take(Material, field) for field in (
            "reflectivity", "reflect_fresnel", "mirror", "opacity", "alpha_mode",
            "alpha_cutoff", "unlit", "vertex_color_specular")},
        **_maps(table, base_dir),
    )
    table.finish()
    check_material(made, source, prefix)
    return made
