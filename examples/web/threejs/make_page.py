"""Write a three.js page that draws a pyshade scene with pyshade's own shaders.

    python examples/web/threejs/make_page.py scenes/single_directional.toml -o site/
    python -m http.server -d site/    # then open http://localhost:8000/

SCENE is a scene file (TOML) or a mesh file, which becomes the scene `pyshade render MODEL`
draws (written sRGB). DIR gets index.html (the scene payload of pyshade.web.payload
inline: meshes, vertex colours, texture coordinates, textures' texels, the std140 blocks
and the sRGB encode pass; an import map naming the local three.js), pyshade_three.js (the
RawShaderMaterial glue) and three.bundle.min.js (three.js from npm, bundled; see
examples/web/vendor/README.md). Nothing is fetched from the network; the folder is served
over HTTP because browsers load module scripts from http(s) only, never from file: URLs.
"""

from __future__ import annotations

import argparse
import html
import json
import shutil
import sys
from dataclasses import replace
from pathlib import Path
from typing import Any

from pyshade.cli.options import size
from pyshade.errors import PyshadeError, SceneError
from pyshade.scene import Scene, load_scene
from pyshade.web import web_refusals
from pyshade.web.payload import scene_payload

HERE = Path(__file__).resolve().parent
THREE_BUNDLE = HERE.parent / "vendor" / "three.bundle.min.js"
GLUE = HERE / "pyshade_three.js"


def page_html(payload: dict[str, Any], title: str) -> str:
    """index.html: a canvas at the payload's size at the page's top left, the payload as
    JSON and a module that hands both to pyshade_three.drawPayload."""
    width, height = payload["size"]
    # "</" cannot appear inside a script element; JSON allows "<\/" for it.
    scene_json = json.dumps(payload, separators=(",", ":")).replace("</", "<\\/")
    return f"""<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>{html.escape(title)} (three.js)</title>
<style>
html, body {{ margin: 0; padding: 0; overflow: hidden; background: #000; }}
canvas {{ display: block; width: {width}px; height: {height}px; }}
</style>
<script type="importmap">{{"imports": {{"three": "./three.bundle.min.js"}}}}</script>
</head>
<body>
<canvas id="pyshade-canvas" width="{width}" height="{height}"></canvas>
<script type="application/json" id="pyshade-scene">{scene_json}</script>
<script type="module">
import {{ drawPayload }} from "./pyshade_three.js";
window.pyshade = {{ ready: false, error: null }};
try {{
  const data = JSON.parse(document.getElementById("pyshade-scene").textContent);
  window.pyshade = {{ ...drawPayload(data, document.getElementById("pyshade-canvas")),
                     ready: true, error: null }};
}} catch (error) {{
  window.pyshade = {{ ready: false, error: String(error && error.message || error) }};
  console.error(window.pyshade.error);
}}
</script>
</body>
</html>
"""


def without_what_the_example_leaves_out(scene: Scene) -> tuple[Scene, list[str]]:
    """``scene`` without what this example does not draw, and a note for each thing left
    out: what pyshade's own page does not draw (:func:`pyshade.web.web_refusals`), and what
    the page draws in passes of its own that one three.js material per object does not
    give (blending in order, shadow-map depth passes, the environment cube, the mirror's
    reflection pass). Each variant is then made without them, so no sampler is unbound."""
    notes = list(web_refusals(scene))
    found: dict[str, list[str]] = {}
    objects = []
    for obj in scene.objects:
        material = obj.material
        if material.alpha_mode != "opaque" or material.opacity < 1.0 \
                or material.opacity_texture is not None:
            found.setdefault("transparency and opacity maps (drawn opaque)", []).append(obj.name)
            material = replace(material, alpha_mode="opaque", opacity=1.0,
                               opacity_texture=None)
        if material.reflectivity > 0.0 or material.mirror:
            found.setdefault("reflections and the mirror (drawn without)", []).append(obj.name)
            material = replace(material, reflectivity=0.0, mirror=False)
        objects.append(replace(obj, material=material))
    lights = scene.lights
    if any(light.casts_shadows for light in lights):
        found.setdefault("shadow maps (drawn unshadowed)", []).append("the scene's lights")
        lights = tuple(replace(light, casts_shadows=False) for light in lights)
    notes += [f"{what} (on {', '.join(where)})" for what, where in found.items()]
    return replace(scene, objects=tuple(objects), lights=lights), notes


def write_scene_page(scene: Scene, directory: Path, canvas_size: tuple[int, int] | None = None,
                     shading: str | None = None, title: str | None = None) -> Path:
    """Write the page for ``scene`` into ``directory``, every object drawn in ``shading``
    (default: each object's own); return index.html's path. Nothing is written for a
    scene the example cannot draw (a wireframe object: SceneError naming it)."""
    scene, left_out = without_what_the_example_leaves_out(scene)
    payload = scene_payload(scene, canvas_size)
    if shading is not None:
        payload["shading"] = [shading] * len(scene.objects)
    for index, drawn in enumerate(payload["shading"]):
        if drawn == "wireframe":
            raise SceneError(scene.source, f"objects[{index}].shading",
                             "wireframe is not drawn by this example (pyshade draws it in "
                             "two passes; one three.js material gives one)",
                             allowed="flat, gouraud, phong, or pass --shading")
    directory.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(THREE_BUNDLE, directory / THREE_BUNDLE.name)
    shutil.copyfile(GLUE, directory / GLUE.name)
    path = directory / "index.html"
    path.write_text(page_html(payload, title or scene.source))
    for refused in left_out:
        print(f"make_page: warning: this example does not draw {refused}", file=sys.stderr)
    return path


def write_page(scene_path: Path, directory: Path, canvas_size: tuple[int, int] | None = None,
               shading: str | None = None) -> Path:
    """The page for a scene file (TOML) or a mesh file (framed, lit and written sRGB as
    ``pyshade render MODEL`` does), as :func:`write_scene_page` writes it."""
    return write_scene_page(load_scene(scene_path), directory, canvas_size, shading,
                            scene_path.name)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("scene", type=Path, help="the scene file (TOML), or a mesh file "
                        "(.obj .glb .gltf .ply .stl .off), framed as pyshade render frames it")
    parser.add_argument("-o", "--output", type=Path, required=True, metavar="DIR",
                        help="the folder the page is written into (made if missing)")
    parser.add_argument("--size", type=size, help="canvas size WIDTHxHEIGHT (default: "
                        "the scene camera's size)")
    parser.add_argument("--shading", choices=("flat", "gouraud", "phong"),
                        help="draw every object so (default: each object's own; "
                        "wireframe takes two passes, which one three.js material cannot)")
    args = parser.parse_args(argv)
    try:
        path = write_page(args.scene, args.output, args.size, args.shading)
    except PyshadeError as error:
        print(f"make_page: {error}", file=sys.stderr)
        return 2
    print(f"make_page: wrote {path}; serve its folder over HTTP to open it")
    return 0


if __name__ == "__main__":
    sys.exit(main())
