"""``pyshade info MODEL``: what a mesh file holds, as pyshade reads it."""

from __future__ import annotations

import numpy as np

from ..model import Light, Material, Texture
from .asset import Asset


def _texture(texture: Texture | None) -> str:
    if texture is None:
        return "none"
    where = "embedded" if texture.data is not None else "file"
    return (f"{texture.image} ({where}, {'sRGB' if texture.srgb else 'linear'}, "
            f"{texture.filter}, {texture.wrap})")


def rgb(values: object) -> str:
    """Numbers for people: 4 significant digits (3.5999999999999996 reads 3.6)."""
    if isinstance(values, int | float) and not isinstance(values, bool):
        return f"{values:.4g}"
    if isinstance(values, list | tuple | np.ndarray):
        return "[" + ", ".join(rgb(v) for v in values) + "]"
    return str(values)


def _light(light: Light) -> str:
    """A light's type, colour and only the placement its type has: a directional light
    has a direction, a point light a position, a spot light both and its cutoff."""
    line = f"light: {light.type}, diffuse {rgb(light.diffuse)}"
    if light.type in ("point", "spot"):
        line += f", position {rgb(light.position)}"
    if light.type in ("directional", "spot"):
        line += f", direction {rgb(light.direction)}"
    if light.type == "spot":
        line += f", cutoff {rgb(light.spot_cutoff)} deg"
    return line


def _material(material: Material) -> list[str]:
    lines = [f"rho_a {rgb(material.rho_a)}  rho_d {rgb(material.diffuse)}  "
             f"rho_s {rgb(material.specular)}  f {material.shininess:.4g}  "
             f"{material.kind}, {material.specular_model}",
             f"emission {rgb(material.emission)}  opacity {material.opacity:.4g}  "
             f"alpha {material.alpha_mode}"
             + (f" (cutoff {material.alpha_cutoff:g})" if material.alpha_mode == "mask" else "")
             + ("  unlit" if material.unlit else "")]
    for label, texture in (("texture", material.texture),
                           ("emission texture", material.emission_texture),
                           ("specular texture", material.specular_texture),
                           ("opacity texture", material.opacity_texture)):
        if texture is not None:
            lines.append(f"{label}: {_texture(texture)}")
    return lines


def describe(asset: Asset) -> list[str]:
    """The report's lines: parts, materials, normals, cameras, lights, skipped content."""
    low, high = asset.world_bounds()
    lines = [f"{asset.path}: {asset.format}, {len(asset.parts)} part(s), "
             f"{asset.triangle_count} triangles",
             f"bounds {np.round(low, 6).tolist()} .. {np.round(high, 6).tolist()}"]
    for part in asset.parts:
        mesh = part.mesh
        extras = [name for name, present in (("UVs", mesh.uvs is not None),
                                             ("vertex colours", mesh.colors is not None))
                  if present]
        sided = {None: "", True: ", two-sided", False: ", one-sided"}[part.two_sided]
        lines.append(f"part {part.name!r}: {mesh.triangle_count} triangles, "
                     f"{len(mesh.positions)} vertices, normals: {part.normals}"
                     + (", " + ", ".join(extras) if extras else "") + sided
                     + (", closed" if mesh.closed else ""))
        if any(mesh.origin):  # far from the origin: stored relative to its centre
            lines.append(f"  vertices stored relative to {np.round(mesh.origin, 6).tolist()}"
                         " (far from the origin for its size)")
        lines.append(f"  material {part.material_name or '(none: default)'!r}")
        lines += ["    " + line for line in _material(part.material)]
    for name, values in asset.materials.items():
        lines.append(f"file material {name!r}: " + ", ".join(f"{k} {rgb(v)}" for k, v in
                                                             values.items()))
    for camera in asset.cameras:
        eye = np.round(camera.matrix[:3, 3], 6).tolist()
        lines.append(f"camera {camera.name!r}: {camera.projection}, eye {eye}, yfov "
                     f"{camera.yfov:.4g} deg, znear {camera.znear:g}, zfar "
                     f"{'infinite' if camera.zfar is None else f'{camera.zfar:g}'}"
                     + (f", aspect {camera.aspect:.4g}" if camera.aspect else ""))
    if not asset.cameras:
        lines.append("cameras: none (pyshade render frames the model)")
    for light in asset.lights:
        lines.append(_light(light))
    if not asset.lights:
        lines.append("lights: none (pyshade render adds a key, fill and back light and an "
                     "ambient)")
    for note in asset.notes:
        lines.append(f"skipped/adjusted: {note}")
    return lines
