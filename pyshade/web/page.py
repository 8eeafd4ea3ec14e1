"""The self-contained web page: one ``index.html`` with the scene payload and the viewer
inline, so it opens from a file with no network (nothing from a CDN)."""

from __future__ import annotations

import html
import json
from pathlib import Path

from ..scene import Scene
from .payload import scene_payload
from .viewer_source import viewer_script

HELP = ("1 wireframe, 2 flat, 3 Gouraud, 4 Phong, 0 the scene's shading; F1..F12 light "
        "1..12 on/off; H shadows on/off; R reset; ? this help. Mouse: left drag orbits, "
        "right (or middle) drag pans, the wheel zooms.")


def page_html(scene: Scene, size: tuple[int, int] | None = None,
              title: str = "pyshade scene") -> str:
    """The page's text: a canvas at the scene's size (or ``size``) filling the page from
    its top-left corner, the help overlay hidden until ``?`` asks for it."""
    payload = scene_payload(scene, size)
    width, height = payload["size"]
    # "</" cannot appear inside a script element; JSON allows "<\/" for it.
    scene_json = json.dumps(payload, separators=(",", ":")).replace("</", "<\\/")
    script = viewer_script().replace("</", "<\\/")
    return f"""<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>{html.escape(title)}</title>
<style>
html, body {{ margin: 0; padding: 0; overflow: hidden; background: #000; }}
canvas {{ display: block; width: {width}px; height: {height}px; }}
#pyshade-help {{ position: absolute; left: 0; top: 0; margin: 4px; padding: 4px;
  font: 12px sans-serif; color: #fff; background: rgba(0, 0, 0, 0.7); max-width: 40em; }}
</style>
</head>
<body>
<canvas id="pyshade-canvas" width="{width}" height="{height}" tabindex="0"></canvas>
<div id="pyshade-help" hidden>{html.escape(HELP)}</div>
<script type="application/json" id="pyshade-scene">{scene_json}</script>
<script>
{script}
window.pyshade = pyshadeViewer(
  JSON.parse(document.getElementById("pyshade-scene").textContent),
  document.getElementById("pyshade-canvas"), document.getElementById("pyshade-help"), window);
</script>
</body>
</html>
"""


def write_page(scene: Scene, directory: Path | str, size: tuple[int, int] | None = None,
               title: str = "pyshade scene") -> Path:
    """Write ``directory/index.html`` for ``scene`` and return its path."""
    folder = Path(directory)
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / "index.html"
    path.write_text(page_html(scene, size, title))
    return path
