"""File materials in pyshade's terms: MTL statements and glTF's metallic-roughness.

MTL (Wavefront), colours 0-1 floats by the format, never rescaled by their value:
Ka -> rho_a, Kd -> rho_d, Ks -> rho_s, Ke -> emission, Ns -> f (clamped to [0, 1e6]),
d -> opacity, Tr (without d) -> opacity = 1 - Tr but Tr 1 -> opaque (:func:`tr_opacity`),
illum 0 -> unlit, 1 -> rho_s = 0, 2 -> as given (the MTL specification's illum 2
highlight is Blinn's, (N.H)^Ns, so specular_model blinn);
map_Kd -> texture (x Kd), map_Ks -> specular texture (x Ks), map_d -> opacity texture.

glTF 2.0 metallic-roughness (base = baseColorFactor.rgb, m = metallic, r = roughness):
    rho_d = base (1 - m)            rho_s = mix(0.04, base, m)     kind = metal if m >= 0.5
    f = max(2 / alpha^2 - 2, 1), alpha = r^2  (Walter et al. 2007, "Microfacet Models for
    Refraction through Rough Surfaces", eq. 33: Blinn-Phong exponent for a Beckmann
    width alpha; alpha = roughness^2 as glTF's BRDF appendix defines it), f <= 1e6.
    The floor f >= 1 (SPECULAR_FLOOR): eq. 33 reaches 0 at r = 1, and (N.H)^0 = 1 is a
    constant over the whole lit side, a flat specular wash with no shape (glTF's default
    material is r = 1). f = 1 is the broadest Blinn lobe that still falls off over the
    surface; it changes only r > 0.904 (where eq. 33 gives f < 1). Measured on a rough
    metal sphere against pyrender's GGX render of the same glTF
    (scripts/rough_lobe_vs_pyrender.py, the figures in docs/mesh-files.md).
    A vertex colour c (COLOR_0) multiplies the base colour, so on a metal it reaches
    rho_s = 0.04 (1 - m) + base c m: the material carries the part of rho_s it multiplies,
    vertex_color_specular = base m (:func:`pbr_vertex_color_specular`), and the renderers
    draw rho_s' = rho_s + base m (c - 1).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path

from ..model import MAX_INTENSITY, Material, Texture, Vec3
from .image_paths import find_image

DIELECTRIC_F0 = 0.04
# The least Blinn exponent a roughness maps to (module docstring: no constant wash).
SPECULAR_FLOOR = 1.0
MTL_IGNORED = ("Ni", "Tf", "sharpness")  # refraction index, transmission filter: no term


def pbr_to_classic(base: Vec3, metallic: float, roughness: float
                   ) -> tuple[Vec3, Vec3, float, str]:
    """(rho_d, rho_s, f, kind) of a glTF metallic-roughness material (module docstring)."""
    m = min(max(metallic, 0.0), 1.0)
    r = min(max(roughness, 0.0), 1.0)
    diffuse = (base[0] * (1 - m), base[1] * (1 - m), base[2] * (1 - m))
    specular = tuple(DIELECTRIC_F0 + (c - DIELECTRIC_F0) * m for c in base)
    alpha = r * r
    shininess = MAX_INTENSITY if alpha == 0 else min(2.0 / (alpha * alpha) - 2.0,
                                                      MAX_INTENSITY)
    return diffuse, specular, max(shininess, SPECULAR_FLOOR), ("metal" if m >= 0.5 else "plastic")  # type: ignore[return-value]


def pbr_vertex_color_specular(base: Vec3, metallic: float) -> Vec3:
    """The part of rho_s = 0.04 (1 - m) + base m that a vertex colour multiplies: base m
    (COLOR_0 multiplies the base colour, not glTF's dielectric 0.04). Kept within
    :func:`pbr_to_classic`'s rho_s, which rounds its sum on its own."""
    m = min(max(metallic, 0.0), 1.0)
    _, specular, _, _ = pbr_to_classic(base, m, 1.0)
    return tuple(min(c * m, s) for c, s in zip(base, specular, strict=True))  # type: ignore[return-value]


@dataclass
class MtlMaterial:
    """One ``newmtl`` block: its statements as read (for ``pyshade info``)."""

    name: str
    values: dict[str, list[str]] = field(default_factory=dict)


def parse_mtl(text: str) -> list[MtlMaterial]:
    """The materials of an MTL file, statements kept as text (keyword -> arguments)."""
    materials: list[MtlMaterial] = []
    for raw in text.splitlines():
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        keyword, *tail = line.split(None, 1)
        rest = tail[0] if tail else ""
        if keyword == "newmtl":
            materials.append(MtlMaterial(rest.strip()))
        elif materials:
            materials[-1].values[keyword] = rest.split()
    return materials


def _floats(args: list[str], what: str, notes: list[str]) -> list[float] | None:
    try:
        return [float(a) for a in args]
    except ValueError:
        notes.append(f"{what} {' '.join(args)!r} is not numbers: skipped")
        return None


def _rgb(args: list[str], what: str, notes: list[str]) -> Vec3 | None:
    if args and args[0] in ("spectral", "xyz"):
        notes.append(f"{what} {args[0]} colours are not supported: skipped")
        return None
    numbers = _floats(args, what, notes)
    if not numbers:
        return None
    if len(numbers) == 1:  # "Kd 0.5" is a grey
        numbers = numbers * 3
    values = [min(max(v, 0.0), MAX_INTENSITY) for v in numbers[:3]]
    if values != numbers[:3]:
        notes.append(f"{what} {numbers[:3]} clamped to [0, {MAX_INTENSITY:g}]")
    return (values[0], values[1], values[2])


def _map(args: list[str], base_dir: Path, srgb: bool, what: str,
         notes: list[str]) -> Texture | None:
    """A map statement's image; options (-s, -o, -clamp, -bm ...) are reported, not used."""
    if not args:
        return None
    if len(args) > 1 and args[0].startswith("-"):
        notes.append(f"{what} options {' '.join(args[:-1])!r} are not supported: ignored")
    name = args[-1] if args[0].startswith("-") else " ".join(args)
    path, moved = find_image(name, base_dir)
    if path is None:
        notes.append(f"{what} image {name!r} not found next to the file: skipped")
        return None
    if moved:
        notes.append(f"{what}: {moved}")
    return Texture(image=str(path), srgb=srgb)


def tr_opacity(tr: float, notes: list[str]) -> float:
    """The opacity of an MTL ``Tr`` where the block has no ``d`` (``d`` wins where both are
    given, as in tinyobjloader, three.js and Blender): 1 - Tr, as the format defines Tr
    (transparency) and three.js and tinyobjloader read it; but ``Tr 1``, a wholly invisible
    material no writer means, is opaque: Meshlab, vcglib and 3ds Max write ``Tr 1`` for
    opaque (three.js has its invertTrProperty option for them), and Blender and trimesh
    ignore Tr and show the model. The table is in docs/mesh-files.md."""
    if tr >= 1.0:
        notes.append(f"Tr {tr:g} without d read as opaque: Meshlab (and vcglib, 3ds Max) "
                     "write Tr 1 for an opaque material; write d 0 for an invisible one")
        return 1.0
    return 1.0 - tr


def default_material(colored: bool) -> Material:
    """The material of a part its file gives none: pyshade's default (rho_d = 0.8 grey),
    or, for a part with vertex colours c, the same with rho_d = 1, so that rho_d x c = c:
    the colours show as authored, as trimesh, pyrender, MeshLab and Blender show them (the
    grey would darken every colour by a fifth). glTF's own default is
    :func:`pyshade.scene.assets.gltf.vertex_colour_default`."""
    plain = Material()
    return replace(plain, diffuse=(1.0, 1.0, 1.0)) if colored else plain


def mtl_to_material(mtl: MtlMaterial, base_dir: Path) -> tuple[Material, list[str]]:
    """The pyshade material of one MTL block (module docstring), and notes on what was
    skipped or adjusted. Missing Kd is pyshade's default grey, missing Ka is Kd, missing
    Ks is black (no highlight), missing Ns 0 (as MTL readers default it is not agreed:
    with Ks black it has no effect)."""
    notes: list[str] = []
    v = mtl.values
    default = Material()
    diffuse = _rgb(v["Kd"], "Kd", notes) if "Kd" in v else None
    diffuse = diffuse or default.diffuse
    ambient = _rgb(v["Ka"], "Ka", notes) if "Ka" in v else None
    specular = (_rgb(v["Ks"], "Ks", notes) if "Ks" in v else None) or (0.0, 0.0, 0.0)
    emission = (_rgb(v["Ke"], "Ke", notes) if "Ke" in v else None) or (0.0, 0.0, 0.0)
    shininess = 0.0
    if "Ns" in v:
        number = (_floats(v["Ns"], "Ns", notes) or [0.0])[0]
        shininess = min(max(number, 0.0), MAX_INTENSITY)
        if shininess != number:
            notes.append(f"Ns {number:g} is outside [0, {MAX_INTENSITY:g}]: clamped to "
                         f"{shininess:g}")
    opacity = 1.0
    if "d" in v:
        opacity = (_floats(v["d"][-1:], "d", notes) or [1.0])[0]
    elif "Tr" in v:
        opacity = tr_opacity((_floats(v["Tr"][-1:], "Tr", notes) or [0.0])[0], notes)
    if not 0.0 <= opacity <= 1.0:
        notes.append(f"opacity {opacity:g} (d / Tr) clamped to [0, 1]")
        opacity = min(max(opacity, 0.0), 1.0)
    illum = 2
    if "illum" in v:
        illum = int((_floats(v["illum"][:1], "illum", notes) or [2.0])[0])
        if illum not in (0, 1, 2):
            notes.append(f"illum {illum} (ray-traced reflection/refraction) drawn as illum 2")
    texture = _map(v["map_Kd"], base_dir, True, "map_Kd", notes) if "map_Kd" in v else None
    specular_texture = (_map(v["map_Ks"], base_dir, True, "map_Ks", notes)
                        if "map_Ks" in v else None)
    opacity_texture = (_map(v["map_d"], base_dir, False, "map_d", notes)
                       if "map_d" in v else None)
    known = {"Ka", "Kd", "Ks", "Ke", "Ns", "d", "Tr", "illum", "map_Kd", "map_Ks", "map_d"}
    for keyword in v:
        if keyword in MTL_IGNORED:
            notes.append(f"{keyword} has no term in the classic model: ignored")
        elif keyword not in known:
            notes.append(f"{keyword} is not supported: ignored")
    translucent = opacity < 1.0 or opacity_texture is not None
    material = Material(
        diffuse=diffuse, ambient=ambient, specular=(0.0, 0.0, 0.0) if illum == 1 else specular,
        emission=emission, shininess=shininess, specular_model="blinn",
        texture=texture, specular_texture=specular_texture, opacity_texture=opacity_texture,
        opacity=opacity, alpha_mode="blend" if translucent else "opaque", unlit=illum == 0)
    return material, notes

