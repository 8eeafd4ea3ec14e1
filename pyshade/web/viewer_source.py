"""The viewer's JavaScript (viewer.js), as the page and the notebook widget embed it."""

from __future__ import annotations

from functools import cache
from pathlib import Path

VIEWER_JS = Path(__file__).with_name("viewer.js")


@cache
def viewer_script() -> str:
    """viewer.js's text: the function ``pyshadeViewer(data, canvas, overlay, keys)``."""
    return VIEWER_JS.read_text()
