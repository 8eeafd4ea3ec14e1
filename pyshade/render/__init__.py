"""The frame step: a :class:`Renderer` checks a request, has the frame plan executed
(:mod:`.executor` with the pass drawers of :mod:`.draw`) and reads back only the planes
asked for (:mod:`.readback`, the sRGB pass in :mod:`.srgb_pass`); :mod:`.views` draws many
cameras of one scene (readback pipelined where the driver overlaps it)."""

from .renderer import (
    IMAGE_FORMATS,
    MSAA_SAMPLES,
    OUTPUT_TYPES,
    OUTPUTS,
    Frame,
    OutputType,
    Renderer,
    get_renderer,
    image_format,
    render,
    render_frame,
    save_png,
)

__all__ = [
    "IMAGE_FORMATS", "MSAA_SAMPLES", "OUTPUTS", "OUTPUT_TYPES", "Frame", "OutputType",
    "Renderer", "get_renderer", "image_format", "render", "render_frame", "save_png",
]
