"""pyshade in the browser: a scene and its GLSL ES 3.00 variants as one self-contained
page (:func:`write_page`), the payload it carries (:func:`scene_payload`) and what the
page does not draw (:func:`web_refusals`)."""

from __future__ import annotations

from .page import write_page
from .payload import scene_payload, web_refusals

__all__ = ["scene_payload", "web_refusals", "write_page"]
