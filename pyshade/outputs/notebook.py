"""Frames in Jupyter: PNG and HTML displays, and :func:`show`.

A :class:`~pyshade.render.Frame` displays itself: ``Frame._repr_png_`` is its colour
image as a PNG (tagged with its output encoding), ``Frame._repr_html_`` its colour and,
side by side, whichever of depth, normal, mask and alpha it holds, each as a picture:

- depth: grey, the nearest surface white, the farthest 25 % grey, no surface black;
- normal: the unit normal n as the colour n / 2 + 0.5 (+x red, +y green, +z blue),
  black where there is no surface;
- mask: one colour per object id (background black);
- alpha: grey coverage.

>>> import pyshade
>>> frame = pyshade.render_frame("scenes/spot.toml", size=(32, 24), outputs=("color", "mask"))
>>> frame._repr_png_()[:8]
b'\\x89PNG\\r\\n\\x1a\\n'
>>> frame._repr_html_().count("<img")
2
"""

from __future__ import annotations

import base64
import html
import importlib
import io
import sys
from typing import TYPE_CHECKING, Any, Literal, overload

import numpy as np
import numpy.typing as npt
from PIL import Image
from PIL.PngImagePlugin import PngInfo

from ..scene.model.camera import Camera
from ..scene.model.rules import default_of
from .encoding import Encoding, png_colour_chunks, quantize

DEFAULT_CAMERA: str = default_of(Camera, "name")

if TYPE_CHECKING:
    from ..render.renderer import Frame

# What show() renders besides the colour (the outputs a frame can show side by side).
SHOWN_OUTPUTS: tuple[str, ...] = ("color", "depth", "normal", "mask")
# Small frames are drawn enlarged (whole pixels) to at least this width.
MIN_SHOWN_WIDTH = 160


def depth_picture(depth: npt.ArrayLike) -> npt.NDArray[np.uint8]:
    """(H, W) depth along the viewing axis (0: no surface) as grey: 255 at the nearest
    surface down to 64 at the farthest, 0 where there is none."""
    d = np.asarray(depth, np.float64)
    covered = d > 0
    picture = np.zeros(d.shape, np.uint8)
    if covered.any():
        near, far = d[covered].min(), d[covered].max()
        share = (d - near) / (far - near) if far > near else np.zeros_like(d)
        picture[covered] = np.round(255.0 - 191.0 * share[covered]).astype(np.uint8)
    return picture


def normal_picture(normal: npt.ArrayLike) -> npt.NDArray[np.uint8]:
    """(H, W, 3) unit normals as round((n / 2 + 0.5) * 255); black where n = 0."""
    n = np.asarray(normal, np.float64)
    picture = np.round(np.clip(n * 0.5 + 0.5, 0.0, 1.0) * 255).astype(np.uint8)
    picture[(n == 0).all(axis=-1)] = 0
    return picture


def mask_picture(object_id: npt.ArrayLike) -> npt.NDArray[np.uint8]:
    """(H, W) object ids as (H, W, 3) colours: id k > 0 gets a hue k times the golden
    ratio's fraction around the colour wheel (neighbouring ids far apart), 0 is black."""
    ids = np.asarray(object_id, np.int64)
    hue = (ids * 0.6180339887498949) % 1.0
    # HSV (hue, 0.65, 0.95) to RGB: each channel from its distance to the hue's sector.
    k = (np.array([5.0, 3.0, 1.0]) + hue[..., None] * 6.0) % 6.0
    rgb = 0.95 - 0.95 * 0.65 * np.clip(np.minimum(k, 4.0 - k), 0.0, 1.0)
    picture: npt.NDArray[np.uint8] = np.round(rgb * 255).astype(np.uint8)
    picture[ids == 0] = 0
    return picture


def _png(picture: npt.NDArray[np.uint8], encoding: Encoding | None = None) -> bytes:
    info = PngInfo()
    for kind, data in png_colour_chunks(encoding) if encoding else ():
        info.add(kind, data)
    stream = io.BytesIO()
    Image.fromarray(picture).save(stream, format="PNG", pnginfo=info)
    return stream.getvalue()


def _colour(frame: Frame) -> npt.NDArray[np.uint8]:
    color = np.asarray(frame.color)
    if color.dtype == np.uint8:
        return color  # type: ignore[return-value]
    return quantize(color, frame.encoding, 8)  # type: ignore[return-value]


def frame_png(frame: Frame) -> bytes:
    """The frame's colour image as PNG bytes, in its output encoding (float colour is
    encoded as an 8-bit file of it would be) and carrying the matching colour chunk."""
    return _png(_colour(frame), frame.encoding)


def frame_pictures(frame: Frame) -> dict[str, tuple[npt.NDArray[np.uint8], Encoding | None]]:
    """Every output of ``frame`` that can be shown, as 8-bit pictures (and the encoding
    that tags a colour image; None for the false-colour ones), colour first."""
    outputs = frame.outputs
    pictures: dict[str, tuple[npt.NDArray[np.uint8], Encoding | None]] = {
        "color": (_colour(frame), frame.encoding)}
    if "depth" in outputs:
        pictures["depth"] = (depth_picture(outputs["depth"]), None)
    normal = outputs.get("normal")
    if normal is not None:
        pictures["normal"] = (normal_picture(normal), None)
    mask = outputs.get("mask", frame.object_id)
    if mask is not None:
        pictures["mask"] = (mask_picture(mask), None)
    if "alpha" in outputs:
        alpha = np.round(np.clip(np.asarray(outputs["alpha"], np.float64), 0, 1) * 255)
        pictures["alpha"] = (alpha.astype(np.uint8), None)
    return pictures


def frame_html(frame: Frame) -> str:
    """The frame's pictures side by side (inline PNGs), each captioned with its name."""
    height, width = frame.color.shape[:2]
    scale = max(1, -(-MIN_SHOWN_WIDTH // width))
    panels = []
    for name, (picture, encoding) in frame_pictures(frame).items():
        data = base64.b64encode(_png(picture, encoding)).decode("ascii")
        caption = name if name != "color" else f"color ({frame.encoding})"
        panels.append(
            f'<figure style="margin:0 8px 0 0;text-align:center">'
            f'<img src="data:image/png;base64,{data}" width="{width * scale}" '
            f'height="{height * scale}" style="image-rendering:pixelated" '
            f'alt="{html.escape(name)}"><figcaption>{html.escape(caption)}</figcaption>'
            "</figure>")
    # The default camera is named "camera": "camera camera" says nothing, so only a
    # camera the scene named is in the title, quoted as a name.
    named = "" if frame.camera in ("", DEFAULT_CAMERA) else f", camera {frame.camera!r}"
    title = html.escape(f"{width}x{height}, {frame.backend}{named}")
    return (f'<div title="{title}" style="display:flex;flex-wrap:wrap;align-items:flex-start">'
            + "".join(panels) + "</div>")


def _in_kernel() -> bool:
    """Whether this runs inside an IPython kernel (Jupyter, VS Code, ...), where display
    shows HTML; a terminal IPython or plain Python has none."""
    ipython = sys.modules.get("IPython")  # a kernel has imported it long before
    if ipython is None:
        return False
    shell = ipython.get_ipython()
    return shell is not None and getattr(shell, "kernel", None) is not None


@overload
def show(what: Any, *, size: tuple[int, int] | None = None,
         outputs: tuple[str, ...] = SHOWN_OUTPUTS, backend: str | None = None,
         encoding: Encoding | None = None, samples: int = 0,
         interactive: Literal[False] = False) -> Frame: ...


@overload
def show(what: Any, *, size: tuple[int, int] | None = None,
         outputs: tuple[str, ...] = SHOWN_OUTPUTS, backend: str | None = None,
         encoding: Encoding | None = None, samples: int = 0,
         interactive: Literal[True]) -> Any: ...


def show(what: Any, *, size: tuple[int, int] | None = None,
         outputs: tuple[str, ...] = SHOWN_OUTPUTS, backend: str | None = None,
         encoding: Encoding | None = None, samples: int = 0,
         interactive: bool = False) -> Any:
    """Render ``what`` (a Scene, a TOML file, a trimesh Scene/Trimesh; a Frame is shown
    as it is) with ``outputs`` and display it in the notebook: colour, depth, normal and
    mask side by side. Returns the Frame.

    ``interactive=True`` shows a Scene or TOML file live instead, in the web viewer
    (pyshade.web.widget, anywidget; WebGL2 in the browser): it returns the widget, whose
    ``camera`` follows the user's orbit and ``viewed_scene()`` is the scene from there.

    Inside a Jupyter (IPython kernel) cell it displays the frame at once, wherever the
    call stands in the cell. Outside a kernel (a script, the plain or terminal REPL) it
    displays nothing, opens no window and writes no file: it prints one line saying so
    and returns the Frame (save it with pyshade.save_png or pyshade.outputs.save_outputs).
    """
    from ..render.renderer import Frame, render_frame

    if interactive:
        return _show_interactive(what, size)
    if isinstance(what, Frame):
        frame = what
    else:
        frame = render_frame(what, size=size, backend=backend, outputs=outputs,
                             encoding=encoding, samples=samples)
    if _in_kernel():
        importlib.import_module("IPython.display").display(frame)
    else:
        height, width = frame.color.shape[:2]
        shown = ", ".join(frame_pictures(frame))
        print(f"pyshade.show: {width}x{height} frame ({frame.backend}; {shown}); not in a "
              "notebook, so nothing is displayed")
    return frame


def _show_interactive(what: Any, size: tuple[int, int] | None) -> Any:
    from ..scene import Scene, load_scene
    from ..web.widget import scene_widget

    scene = what if isinstance(what, Scene) else load_scene(what)
    widget = scene_widget(scene, size)
    if _in_kernel():
        importlib.import_module("IPython.display").display(widget)
    else:
        print("pyshade.show: interactive viewer made; not in a notebook, so nothing is "
              "displayed")
    return widget


__all__ = ["depth_picture", "frame_html", "frame_pictures", "frame_png", "mask_picture",
           "normal_picture", "show"]
