"""``pyshade export-web``: a scene or mesh file as a self-contained web page (index.html
with the scene, its GLSL ES 3.00 variants and the viewer inline; no network needed)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from .options import size

if TYPE_CHECKING:
    from .options import Commands


def add_parser(commands: Commands) -> None:
    export = commands.add_parser(
        "export-web", help="write a self-contained web page (WebGL2) of a scene or mesh file")
    export.set_defaults(run=run)
    export.add_argument("scene", type=Path, help="the scene file (TOML), or a mesh file "
                        "(.obj .glb .gltf .ply .stl .off)")
    export.add_argument("-o", "--output", type=Path, required=True, metavar="DIR",
                        help="the folder index.html is written into (made if missing)")
    export.add_argument("--size", type=size, help="canvas size WIDTHxHEIGHT (default: the "
                        "scene camera's size)")
    export.add_argument("--explain", action="store_true", help="also print each object's "
                        "gles300 variant, or what the target cannot draw of it")
    # A mesh file becomes a scene as `pyshade render MODEL` makes it.
    export.add_argument("--azimuth", type=float, help="mesh files: camera angle about +y "
                        "in degrees")
    export.add_argument("--elevation", type=float, help="mesh files: camera angle above "
                        "the horizon in degrees")
    export.add_argument("--shading", choices=("flat", "gouraud", "phong", "wireframe"),
                        default="phong", help="mesh files: shading model (default phong)")
    export.add_argument("--crease-angle", type=float, default=30.0, help="mesh files "
                        "without normals: smooth across edges below this angle (degrees)")


def run(args: argparse.Namespace) -> int:
    from ..scene import load_scene
    from ..scene.meshes import MESH_SUFFIXES
    from ..web import web_refusals, write_page
    from ..web.explain import explain_gles

    if args.scene.suffix.lower() in MESH_SUFFIXES:
        from .model_file import model_scene
        scene = model_scene(args)
    else:
        scene = load_scene(args.scene)
    if args.explain:
        for report in explain_gles(scene):
            print("\n".join(report.lines()))
    for refused in web_refusals(scene):
        print(f"pyshade: warning: the web page does not draw {refused}", file=sys.stderr)
    path = write_page(scene, args.output, args.size, title=args.scene.name)
    print(f"pyshade: wrote {path}")
    return 0
