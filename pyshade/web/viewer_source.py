"""The viewer's JavaScript, as the page and the notebook widget embed it: its files, one
concern each, concatenated in the order below (the helpers before ``viewer.js``, whose
``pyshadeViewer`` calls them)."""

from __future__ import annotations

from functools import cache
from pathlib import Path

HERE = Path(__file__).parent
# viewer_float_target.js: the float RGBA32F target the sRGB pass and the mirror draw into;
# viewer_order.js: the draw order (opaque first, blended back to front) per eye.
# viewer_shadows.js: the shadow maps' depth passes and their binding;
# viewer_environment.js: the environment cube map reflections look up;
# viewer_mirror.js: the planar mirror's reflection pass.
VIEWER_FILES = ("viewer_float_target.js", "viewer_order.js", "viewer_shadows.js",
                "viewer_environment.js", "viewer_mirror.js", "viewer.js")
VIEWER_JS = HERE / "viewer.js"


@cache
def viewer_script() -> str:
    """The files' text: the function ``pyshadeViewer(data, canvas, overlay, keys)`` and
    the helpers it calls."""
    return "\n".join((HERE / name).read_text() for name in VIEWER_FILES)
