"""Image files: a frame's colour as PNG or JPEG, written atomically."""

from __future__ import annotations

import io
from pathlib import Path
from typing import Any, cast

import numpy as np
import numpy.typing as npt
from PIL import Image
from PIL.PngImagePlugin import PngInfo

from ..errors import RenderError
from .atomic import write_atomically
from .encoding import Encoding, check_encoding, png_colour_chunks, quantize

IMAGE_FORMATS: dict[str, str] = {".png": "PNG", ".jpg": "JPEG", ".jpeg": "JPEG"}


def image_format(path: str | Path) -> str:
    """The Pillow format a file name's suffix asks for: PNG, or JPEG for .jpg/.jpeg."""
    suffix = Path(path).suffix.lower()
    if suffix not in IMAGE_FORMATS:
        raise RenderError(f"{path}: cannot write images as {suffix or 'a file without a suffix'!r}"
                          f"; name the file with one of {', '.join(IMAGE_FORMATS)}")
    return IMAGE_FORMATS[suffix]


def save_png(image: npt.NDArray[np.uint8] | npt.NDArray[np.floating[Any]],
             path: str | Path, *, encoding: Encoding | None = "linear") -> Path:
    """Write an (H, W, 4) image atomically (a temporary name, then a rename), as a PNG, or
    as a JPEG (quality 95, alpha dropped) where the name ends in .jpg or .jpeg.

    Float images are linear: clamped to [0, 1], encoded by ``encoding`` and rounded to 8
    bits; 8-bit images are written as they are, ``encoding`` naming what they hold. The
    PNG carries the matching chunk (gAMA 1.0 for linear, sRGB for srgb; None: neither,
    for pictures that are not light, such as heat-maps).
    """
    path = Path(path)
    file_format = image_format(path)
    array = np.asarray(image)
    if array.ndim != 3 or array.shape[2] not in (3, 4):
        raise RenderError(f"an image to save must be (H, W, 3|4), got shape {array.shape}")
    if array.dtype != np.uint8:
        array = quantize(array, check_encoding(encoding or "linear"), 8)
    picture = Image.fromarray(cast(npt.NDArray[np.uint8], array))
    info = PngInfo()
    for kind, data in png_colour_chunks(check_encoding(encoding)) if encoding else ():
        info.add(kind, data)

    def write(stream: io.BufferedWriter) -> None:
        if file_format == "JPEG":  # no alpha and no colour chunks in JPEG
            picture.convert("RGB").save(stream, format="JPEG", quality=95)
        else:
            picture.save(stream, format="PNG", pnginfo=info)

    write_atomically(path, write)
    return path

