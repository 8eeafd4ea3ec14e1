"""pyshade against pyrender on real model files: silhouettes and unlit colours.

    python scripts/fetch_corpus.py corpus/                 # the public files, from PyPI
    python scripts/conformance.py corpus/ tests/assets --out docs/conformance

Each file (.obj .gltf .glb .ply .stl .off .dae .urdf, found under the paths given) is
read twice: by pyshade (its own readers) and by trimesh (with yourdfpy for URDF), which
pyrender draws. Both render it at 128 x 128 from one camera, pyshade's orbit camera
framing the model's bounds (azimuth 30, elevation 20 degrees):

- silhouette: pyshade's alpha against pyrender's depth. A pixel covered by one and not
  the other counts as agreeing when the other covers a pixel within one pixel of it
  (pyrender blends its edges, so raw coverage differs along every edge); the share that
  agrees, over the pixels either covers, must be at least 99.5 %.
- colour: pyshade with every material unlit (rho_d x texel x vertex colour + emission)
  against pyrender's FLAT render (base colour x texel x vertex colour, texels as stored),
  both 8-bit; textured files compared with pyshade's output sRGB-encoded (so a texel
  shows as stored, as pyrender's flat shader shows it), untextured ones linear (pyrender
  writes the factor as given). Mean absolute difference over the RGB of interior pixels
  (covered in both, 1 pixel from any edge of either) at most 2 / 255. Files that give no
  colour at all (no material found, no texture or vertex colour) are drawn in each
  viewer's own default grey: their colour is not compared ("-").

trimesh ignores COLLADA's <unit> and <up_axis>; the harness applies them to trimesh's
scene from its own reading of the file (pyshade honours them, as the specification asks),
and says so in the table. Writes ``conformance.md`` (one row per file) and a montage per
file (pyshade lit | pyshade unlit | pyrender flat | silhouette difference) under --out;
exit 1 when any file fails.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import warnings
import xml.etree.ElementTree as ET
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

os.environ.setdefault("PYOPENGL_PLATFORM", "egl")  # pyrender's GL platform, before import
os.environ.setdefault("EGL_PLATFORM", "surfaceless")

import numpy as np
import numpy.typing as npt

SIZE = 128
SUFFIXES = (".obj", ".gltf", ".glb", ".ply", ".stl", ".off", ".dae", ".urdf")
SILHOUETTE_MIN = 0.995
COLOUR_MAX = 2.0  # mean |difference| in 8-bit steps
Z_UP_TO_Y_UP = np.array([[1.0, 0, 0, 0], [0, 0, 1, 0], [0, -1, 0, 0], [0, 0, 0, 1]])


@dataclass
class Result:
    path: Path
    triangles: int = 0
    silhouette: float = float("nan")
    colour: float = float("nan")
    coverage: float = 0.0
    textured: bool = False
    note: str = ""
    error: str = ""

    @property
    def passed(self) -> bool:
        return (not self.error and self.silhouette >= SILHOUETTE_MIN
                and (math.isnan(self.colour) or self.colour <= COLOUR_MAX))


def corpus_files(roots: list[Path]) -> list[Path]:
    """Every model file under ``roots`` (files given directly are taken as they are)."""
    found: list[Path] = []
    for root in roots:
        if root.is_file():
            found.append(root)
        else:
            found += sorted(p for p in root.rglob("*") if p.suffix.lower() in SUFFIXES
                            and p.is_file())
    return found


def pyshade_asset(path: Path) -> Any:
    from pyshade.scene.assets import load_asset
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return load_asset(path)


def dae_root(path: Path) -> npt.NDArray[np.float64]:
    """The unit scale and up-axis turn COLLADA asks for, from the file's own <asset>."""
    root = ET.parse(path).getroot()
    ns = root.tag.split("}")[0] + "}" if root.tag.startswith("{") else ""
    unit = root.find(f"{ns}asset/{ns}unit")
    meter = float(unit.get("meter", "1")) if unit is not None else 1.0
    up = (root.findtext(f"{ns}asset/{ns}up_axis") or "Y_UP").strip()
    turn = {"Z_UP": Z_UP_TO_Y_UP,
            "X_UP": np.array([[0.0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
            }.get(up, np.eye(4))
    return turn @ np.diag([meter, meter, meter, 1.0])


def trimesh_scene(path: Path) -> tuple[Any, str]:
    """trimesh's reading of the file, in pyshade's world frame, and a note."""
    import trimesh
    if path.suffix.lower() == ".urdf":
        import yourdfpy
        robot = yourdfpy.URDF.load(str(path), build_scene_graph=True, load_meshes=True)
        scene = robot.scene.copy()
        scene.apply_transform(Z_UP_TO_Y_UP)
        return scene, "URDF z-up turned to y-up"
    loaded = trimesh.load(str(path), force="scene", process=False)
    if path.suffix.lower() == ".dae":
        root = dae_root(path)
        if not np.allclose(root, np.eye(4)):
            loaded.apply_transform(root)
            return loaded, "trimesh ignores <unit>/<up_axis>: applied by the harness"
    return loaded, ""


def look_at_pose(eye: Any, target: Any, up: Any) -> npt.NDArray[np.float64]:
    """Camera to world, looking along -z (pyrender's convention)."""
    z = np.asarray(eye, float) - np.asarray(target, float)
    z /= np.linalg.norm(z)
    x = np.cross(np.asarray(up, float), z)
    x /= np.linalg.norm(x)
    pose = np.eye(4)
    pose[:3, 0], pose[:3, 1], pose[:3, 2], pose[:3, 3] = x, np.cross(z, x), z, eye
    return pose


def render_pyrender(scene: Any, camera: Any, renderer: Any) -> tuple[Any, Any]:
    import pyrender
    import trimesh
    world = pyrender.Scene(bg_color=(0, 0, 0, 0), ambient_light=(1, 1, 1))
    for node in scene.graph.nodes_geometry:
        pose, name = scene.graph[node]
        geometry = scene.geometry[name]
        if not isinstance(geometry, trimesh.Trimesh) or not len(geometry.faces):
            continue  # lines and points: pyshade skips them too
        # pyrender refuses face colours on smooth meshes: draw those faceted
        smooth = geometry.visual.kind != "face"
        world.add(pyrender.Mesh.from_trimesh(geometry, smooth=smooth), pose=pose)
    lens = pyrender.PerspectiveCamera(yfov=math.radians(camera.fov_y), znear=camera.near,
                                      zfar=camera.far, aspectRatio=1.0)
    world.add(lens, pose=look_at_pose(camera.eye, camera.target, camera.up))
    colour, depth = renderer.render(world, flags=pyrender.RenderFlags.FLAT
                                    | pyrender.RenderFlags.RGBA)
    return colour, depth


def unlit(scene: Any) -> Any:
    objects = tuple(replace(o, material=replace(o.material, unlit=True)) for o in scene.objects)
    return replace(scene, objects=objects)


def silhouette_agreement(a: npt.NDArray[np.bool_], b: npt.NDArray[np.bool_]) -> float:
    """Share of the pixels either covers where the other covers it or a neighbour."""
    from pyshade.compare import dilate
    union = a | b
    if not union.any():
        return float("nan")
    agree = (a & b) | (a & dilate(b, 1)) | (b & dilate(a, 1))
    return float(agree[union].mean())


def erode(mask: npt.NDArray[np.bool_]) -> npt.NDArray[np.bool_]:
    from pyshade.compare import dilate
    return ~dilate(~mask, 1)


def reasons(asset: Any, tm_scene: Any) -> list[str]:
    """Known causes of a colour difference, found from the two readings."""
    found = []
    if not tm_scene.geometry:
        found.append("yourdfpy/trimesh found no mesh (package:// not resolved or an unread "
                     "format): pyrender draws nothing; pyshade found them")
    theirs = {getattr(getattr(g, "visual", None), "kind", None)  # paths have no visual
              for g in tm_scene.geometry.values()}
    if any(p.mesh.colors is not None for p in asset.parts) and not theirs & {"vertex", "face"}:
        found.append("trimesh read no vertex colours (pyrender draws none); pyshade does")
    if any(p.material.opacity == 0 for p in asset.parts):
        found.append("an MTL Tr 1 read literally (invisible) by pyshade; Meshlab writes it "
                     "for opaque")
    if asset.format == "URDF" and any("unit" in note for note in asset.notes):
        found.append("COLLADA link meshes with a <unit>: trimesh ignores it, pyshade "
                     "scales by it")
    if any(p.material.kind == "metal" for p in asset.parts):
        found.append("metal: pyshade's unlit colour is rho_d = base (1 - m), pyrender's "
                     "flat one the base colour")
    return found


def compare(path: Path, gl: Any, peer: Any) -> tuple[Result, list[Any]]:
    from pyshade.scene.assets.compose import asset_scene
    result = Result(path)
    asset = pyshade_asset(path)
    result.triangles = asset.triangle_count
    # One camera for both: the orbit framing pyshade's reading of the bounds.
    scene = asset_scene(asset, (SIZE, SIZE), azimuth=30.0, elevation=20.0)
    textured = any(o.material.texture is not None for o in scene.objects)
    result.textured = textured
    # Where the file gives no colour at all (no material found, no texture or vertex
    # colour), each viewer draws its own default grey: nothing to compare (the silhouette
    # still is).
    authored = any(part.material_name in asset.materials or part.mesh.colors is not None
                   or part.material.texture is not None for part in asset.parts)
    lit = gl.render(scene, encoding="srgb").color
    flat = gl.render(unlit(scene), encoding="srgb" if textured else "linear").color
    tm_scene, result.note = trimesh_scene(path)
    colour, depth = render_pyrender(tm_scene, scene.camera, peer)
    ours, theirs = flat[..., 3] > 0, depth > 0
    result.coverage = float(ours.mean())
    result.silhouette = silhouette_agreement(ours, theirs)
    interior = erode(ours) & erode(theirs)
    result.note = "; ".join(filter(None, [result.note, *reasons(asset, tm_scene)]))
    if interior.any() and authored:
        diff = np.abs(flat[..., :3].astype(float) - colour[..., :3].astype(float))
        result.colour = float(diff[interior].mean())
    edge = np.zeros((SIZE, SIZE, 4), np.uint8)
    edge[..., 0] = 255 * (ours & ~theirs)
    edge[..., 1] = 255 * (theirs & ~ours)
    edge[..., 2] = 80 * (ours & theirs)
    edge[..., 3] = 255
    return result, [lit, flat, colour, edge]


def montage(images: list[Any], path: Path) -> None:
    from PIL import Image
    tiles = []
    for image in images:
        rgba = np.asarray(image, np.uint8)
        background = np.full((*rgba.shape[:2], 3), 40, np.uint8)
        alpha = rgba[..., 3:4].astype(float) / 255
        tiles.append((rgba[..., :3] * alpha + background * (1 - alpha)).astype(np.uint8))
    Image.fromarray(np.concatenate(tiles, axis=1)).save(path)


def shown_name(path: Path, roots: list[Path]) -> str:
    """The file's path inside the corpus folder holding it (that folder's name first)."""
    for root in roots:
        try:
            return str(path.resolve().relative_to(root.resolve().parent))
        except ValueError:
            continue
    return str(path)


def row(result: Result, name: str, montage_name: str) -> str:
    if result.error:
        return f"| `{name}` | | | | | error: {result.error} |"
    colour = "-" if math.isnan(result.colour) else f"{result.colour:.2f}"
    verdict = "pass" if result.passed else "FAIL"
    note = "; ".join(filter(None, [result.note, "textured (sRGB)" if result.textured else ""]))
    return (f"| `{name}` | {result.triangles} | {100 * result.silhouette:.2f} % | {colour} | "
            f"{verdict} | {note} [montage]({montage_name}) |")


def run(roots: list[Path], out: Path | None, limit: int | None = None,
        backend: str | None = None, every: int = 1, images_url: str = "") -> list[Result]:
    import pyrender

    from pyshade.render.renderer import get_renderer
    files = corpus_files(roots)[::every][:limit]
    gl = get_renderer(backend)
    peer = pyrender.OffscreenRenderer(SIZE, SIZE)
    results = []
    lines = ["| file | triangles | silhouette agreement | unlit colour, mean abs (8-bit) | "
             "verdict | notes |", "|---|---|---|---|---|---|"]
    if out is not None:
        out.mkdir(parents=True, exist_ok=True)
    try:
        for number, path in enumerate(files):
            name = f"{number:03d}-{path.stem}.png"
            try:
                result, images = compare(path, gl, peer)
                if out is not None:
                    montage(images, out / name)
            except Exception as exc:  # a file either side cannot read: one row, go on
                result = Result(path, error=f"{type(exc).__name__}: {str(exc)[:160]}")
            results.append(result)
            lines.append(row(result, shown_name(path, roots), f"{images_url}{name}"))
            print(lines[-1], flush=True)
    finally:
        peer.delete()
    passed = sum(r.passed for r in results)
    summary = (f"{passed} of {len(results)} files pass (silhouette >= "
               f"{100 * SILHOUETTE_MIN:g} %, unlit colour <= {COLOUR_MAX:g}/255 mean)")
    if out is not None:
        (out / "conformance.md").write_text("\n".join([summary, "", *lines, ""]))
    print(summary)
    return results


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("corpus", type=Path, nargs="+", help="folders or files")
    parser.add_argument("--out", type=Path, default=None,
                        help="folder for conformance.md and the montages")
    parser.add_argument("--limit", type=int, default=None, help="the first N files only")
    parser.add_argument("--every", type=int, default=1,
                        help="every Nth file only (a sample spread over the corpus)")
    parser.add_argument("--images-url", default="",
                        help="prefix of the montage links in the table (where they will lie "
                        "relative to the table)")
    parser.add_argument("--backend", default=None, help="pyshade's backend (egl, osmesa)")
    args = parser.parse_args(argv)
    results = run(args.corpus, args.out, args.limit, args.backend, args.every,
                  args.images_url)
    return 0 if results and all(r.passed for r in results) else 1


if __name__ == "__main__":
    sys.exit(main())
