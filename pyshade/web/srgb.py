"""The page's sRGB output pass: the ES stages of ``shaders/programs/encode_srgb``.

A scene written sRGB is drawn, as ``pyshade render`` draws it (pyshade.render.srgb_pass),
into a linear float target (RGBA32F: WebGL2's EXT_color_buffer_float), then one
full-screen pass writes ``encode_srgb(clamp(I, 0, 1))`` to the 8-bit canvas, whose
conversion rounds it to the nearest of 255 steps: the twin's
``pyshade.outputs.encoding.quantize(I, "srgb")``. Encoding at the end of every object's
fragment stage would encode the background and the wireframe fill differently from one
place to the other; one pass over the image encodes every pixel the same way.
"""

from __future__ import annotations

from ..scene.model.types import Encoding
from ..variant.gles import GLES_HEADER
from ..variant.source import assemble, shader_root


def srgb_pass_sources(encoding: Encoding) -> dict[str, str] | None:
    """{"vertex": ..., "fragment": ...} of the encoding pass for an sRGB scene (None for
    a linear one: the page draws straight into the canvas)."""
    if encoding != "srgb":
        return None
    root = shader_root()
    return {stage: assemble(f"programs/encode_srgb.{ext}", (), root,
                            header=GLES_HEADER).text
            for stage, ext in (("vertex", "vert"), ("fragment", "frag"))}
