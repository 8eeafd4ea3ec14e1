"""The three.js example (examples/web/threejs) against the NumPy twin: per scene and
shading model, the largest interior difference and the share of covered pixels
mismatched on edges (the three.js table in docs/web.md), on the rows of the web page's
table (scripts/web_agreement.py: five scenes, then sRGB output, vertex colours, bilinear
textures and the trilinear floor). Needs Chromium (Debian's chromium) and Playwright.

    python scripts/threejs_agreement.py [--size 64x48] [--only TEXT]

--only keeps the rows whose label contains TEXT, as in scripts/web_agreement.py.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import threading
from dataclasses import replace
from functools import partial
from http.server import SimpleHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT), str(ROOT / "scripts"), str(ROOT / "examples" / "web" / "threejs")]

from make_page import write_scene_page  # noqa: E402
from web_agreement import FEATURES, SCENES, measure  # noqa: E402

from pyshade.scene import load_scene  # noqa: E402
from tests.support.browser import (  # noqa: E402
    SWIFTSHADER_SUBPIXEL_BITS,
    Browser,
    ShownPage,
    find_chromium,
)


class _QuietHandler(SimpleHTTPRequestHandler):
    """Serves the pages without a log line per request."""

    def log_message(self, format: str, *args: object) -> None:
        pass


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", default="64x48")
    parser.add_argument("--only", default="")
    args = parser.parse_args()
    width, height = (int(v) for v in args.size.split("x"))
    executable = find_chromium()
    if executable is None:
        sys.exit("no chromium: install Debian's chromium or set PYSHADE_CHROMIUM")
    browser = Browser(executable)
    print("| scene | shading | max interior error (1/255) | edge mismatch share |")
    print("|---|---|---|---|")
    with tempfile.TemporaryDirectory() as folder:
        server = ThreadingHTTPServer(("127.0.0.1", 0),
                                     partial(_QuietHandler, directory=folder))
        threading.Thread(target=server.serve_forever, daemon=True).start()
        url = f"http://127.0.0.1:{server.server_address[1]}/"
        cases = [(name, name, lambda scene: scene) for name in SCENES] + FEATURES
        for index, (label, name, change) in enumerate(cases):
            if args.only not in label:
                continue
            scene = change(load_scene(ROOT / "scenes" / f"{name}.toml")).with_size(
                (width, height))
            for shading in ("flat", "gouraud", "phong"):
                site = f"{index}-{name}-{shading}"
                write_scene_page(scene, Path(folder) / site, (width, height), shading)
                page = browser.new_page((width, height))
                page.goto(f"{url}{site}/index.html")
                page.wait_for_function("window.pyshade && (window.pyshade.ready || "
                                       "window.pyshade.error)", timeout=60_000)
                error = page.evaluate("window.pyshade.error")
                if error is not None:
                    sys.exit(f"{site}: {error}")
                shaded = replace(scene, objects=tuple(replace(o, shading=shading)
                                                      for o in scene.objects))
                interior, edges = measure(ShownPage(page).pixels(), shaded,
                                          SWIFTSHADER_SUBPIXEL_BITS)
                print(f"| {label} | {shading} | {interior:.0f} | {100 * edges:.2f} % |",
                      flush=True)
                page.close()
        server.shutdown()
    browser.close()


if __name__ == "__main__":
    main()
