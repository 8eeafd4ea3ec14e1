"""How a model far from the origin renders: the same scene moved by d along (1, -1/3, 1/2),
camera, light and model together, against the scene at the origin.

    .venv/bin/python scripts/large_coordinates.py [--backend egl|osmesa] [--size N]
        [--figure PATH [--above EARLIER.png]] [--timing FRAMES]

Three routes put the model far away: ``mesh`` (a Mesh built in code from far vertices),
``transform`` (the mesh at the origin, its Transform translated) and ``OBJ`` (an
icosphere's OBJ text at the far coordinates, read by pyshade's reader and framed and lit
as ``pyshade render MODEL`` does). Prints a Markdown table: per route and shading model,
for each distance, the share of covered pixels (of either image) differing by more than
1/255 from the origin's image, and the largest difference. ``--figure`` writes the
Phong images of the mesh route side by side (origin, then each distance), under
``--above``'s rows when given.

``--timing FRAMES`` times instead: the median of FRAMES renders of the Phong sphere at the
origin and at 1e7 (alternating, each frame a new camera a little further round the orbit,
so no per-camera cache is warm), to show what the float64 composition costs per frame.

The scenes use only the public API, so the same command run on an older checkout
measures it too (docs/checking.md, "Far from the origin", shows both).
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
import numpy.typing as npt
import trimesh

from pyshade.outputs.images import save_png
from pyshade.render import Renderer, get_renderer
from pyshade.scene import Camera, Light, Material, Scene, SceneObject, Transform
from pyshade.scene.assets import load_asset
from pyshade.scene.assets.compose import asset_scene
from pyshade.scene.meshes import Mesh, sphere

DISTANCES = (1e3, 1e4, 1e5, 1e6, 1e7)
SHADINGS = ("flat", "gouraud", "phong")
DIRECTION = np.array([1.0, -1.0 / 3.0, 0.5])


def _at(offset: npt.NDArray[np.float64], x: float, y: float, z: float
        ) -> tuple[float, float, float]:
    p = offset + np.array([x, y, z])
    return (float(p[0]), float(p[1]), float(p[2]))


def sphere_scene(distance: float, shading: str, route: str, size: int) -> Scene:
    """A unit sphere 3.3 units from the eye, lit by a point light, moved by ``distance``."""
    offset = DIRECTION * distance
    ball = sphere(1.0, (48, 24))
    if route == "mesh":
        mesh = Mesh(ball.positions.astype(np.float64) + offset, ball.normals, ball.faces, "far")
        placement = Transform()
    else:
        mesh, placement = ball, Transform(translate=_at(offset, 0.0, 0.0, 0.0))
    camera = Camera(eye=_at(offset, 0.4, 0.8, 3.2), target=_at(offset, 0.0, 0.0, 0.0),
                    size=(size, size), near=0.5, far=12.0)
    light = Light("point", position=_at(offset, 1.5, 3.0, 1.0), ambient=(0.1, 0.1, 0.1),
                  diffuse=(0.8, 0.8, 0.8), specular=(0.6, 0.6, 0.6))
    material = Material(diffuse=(0.7, 0.4, 0.2), shininess=30.0)
    return Scene(camera=camera, lights=(light,), objects=(
        SceneObject(mesh, material, placement, shading=shading),))  # type: ignore[arg-type]


def icosphere() -> tuple[npt.NDArray[np.float64], npt.NDArray[np.int64]]:
    """A twice-subdivided icosahedron on the unit sphere (162 vertices, 320 faces)."""
    mesh = trimesh.creation.icosphere(subdivisions=2, radius=1.0)
    return np.asarray(mesh.vertices, np.float64), np.asarray(mesh.faces, np.int64)


def obj_scene(distance: float, shading: str, size: int, folder: Path) -> Scene:
    """The icosphere's OBJ at ``distance``, read and framed as ``pyshade render`` does."""
    positions, faces = icosphere()
    path = folder / f"icosphere-{distance:g}.obj"
    lines = [f"v {x:.17g} {y:.17g} {z:.17g}" for x, y, z in positions + DIRECTION * distance]
    path.write_text("\n".join(lines + [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in faces]))
    scene = asset_scene(load_asset(path), size=(size, size))
    return replace(scene, objects=tuple(replace(o, shading=shading) for o in scene.objects))


def difference(renderer: Renderer, near: Scene, far: Scene) -> tuple[float, int, np.ndarray]:
    """Share of the pixels covered in either image that differ by more than 1/255, the
    largest difference, and the far image."""
    a = renderer.render(near).color.astype(int)
    b = renderer.render(far).color
    covered = (a[..., 3] > 0) | (b[..., 3] > 0)
    off = np.abs(a - b.astype(int))[..., :3].max(axis=-1)
    return float((off[covered] > 1).mean()), int(off.max()), b


def timing(renderer: Renderer, frames: int, size: int) -> None:
    """Median render time at the origin and at 1e7, interleaved, new camera every frame."""
    scenes = {0.0: sphere_scene(0.0, "phong", "mesh", size),
              1e7: sphere_scene(1e7, "phong", "mesh", size)}
    times: dict[float, list[float]] = {d: [] for d in scenes}
    for k in range(frames + 2):  # two warm-up frames: programs compiled, buffers made
        for d, scene in scenes.items():
            angle = 0.01 * k
            offset = DIRECTION * d
            eye = _at(offset, 3.3 * np.sin(angle), 0.8, 3.3 * np.cos(angle))
            view = replace(scene, camera=replace(scene.camera, eye=eye))
            start = time.perf_counter()
            renderer.render(view)
            if k >= 2:
                times[d].append(time.perf_counter() - start)
    for d, values in times.items():
        print(f"d = {d:g}: median {1e3 * statistics.median(values):.3f} ms per frame "
              f"({frames} frames, {size} x {size})")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--backend", default="egl", choices=("egl", "osmesa"))
    parser.add_argument("--size", type=int, default=128)
    parser.add_argument("--figure", type=Path, help="write the Phong mesh-route images here")
    parser.add_argument("--above", type=Path,
                        help="an earlier run's --figure (another checkout's), put above this "
                             "run's images in --figure")
    parser.add_argument("--timing", type=int, metavar="FRAMES",
                        help="time FRAMES renders at the origin and at 1e7 instead")
    args = parser.parse_args()
    renderer = get_renderer(args.backend)
    if args.timing:
        timing(renderer, args.timing, args.size)
        return
    print(f"{args.size} x {args.size}, {args.backend}; pixels off by more than 1/255 "
          "(share of covered pixels, largest difference in 1/255)\n")
    print("| route | shading | " + " | ".join(f"d = {d:g}" for d in DISTANCES) + " |")
    print("|---|---|" + "---|" * len(DISTANCES))
    strip = []
    with tempfile.TemporaryDirectory() as folder:
        for route in ("mesh", "transform", "OBJ"):
            for shading in SHADINGS:
                def scene(d: float, route: str = route, shading: str = shading) -> Scene:
                    if route == "OBJ":
                        return obj_scene(d, shading, args.size, Path(folder))
                    return sphere_scene(d, shading, route, args.size)
                origin = scene(0.0)
                cells = []
                for d in DISTANCES:
                    share, worst, image = difference(renderer, origin, scene(d))
                    cells.append(f"{100 * share:.1f} % ({worst})")
                    if route == "mesh" and shading == "phong":
                        strip.append(image)
                if route == "mesh" and shading == "phong":
                    strip.insert(0, renderer.render(origin).color)
                print(f"| {route} | {shading} | " + " | ".join(cells) + " |")
    if args.figure is not None:
        rows = [np.concatenate(strip, axis=1)]
        if args.above is not None:
            from PIL import Image

            rows.insert(0, np.asarray(Image.open(args.above).convert("RGBA")))
        save_png(np.concatenate(rows, axis=0), args.figure)
        print(f"\nwrote {args.figure} (origin, then d = "
              + ", ".join(f"{d:g}" for d in DISTANCES) + ")")


if __name__ == "__main__":
    main()
