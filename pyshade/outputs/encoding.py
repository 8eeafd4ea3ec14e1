"""Output encoding: how 8-bit and 16-bit images store the linear intensities.

The illumination model computes linear intensities I. An image file stores them as

- ``linear``: ``round(clamp(I, 0, 1) * (2^bits - 1))``, the PNG tagged ``gAMA`` 1.0
  (100000): the samples are proportional to light;
- ``srgb``: ``round(encode_srgb(clamp(I, 0, 1)) * (2^bits - 1))`` with IEC 61966-2-1's
  transfer function (not a 2.2 power), the PNG tagged ``sRGB`` (and ``gAMA`` 0.45455,
  which the PNG specification asks an sRGB writer to add for readers without sRGB).

Alpha is coverage, not light: it is never encoded. Float images stay linear whatever the
encoding; the encoding applies when they are quantised to 8 or 16 bits.

``encode_srgb`` is the twin of ``shaders/outputs/encode_srgb.glsl``, which the renderer
runs on the GPU for 8-bit sRGB images (pyshade.render.srgb_pass).

>>> from pyshade.outputs.encoding import encode_srgb, quantize
>>> round(float(encode_srgb(0.5)), 6)
0.735357
>>> quantize([[[0.5, 0.5, 0.5, 1.0]]], "srgb")[0, 0].tolist()
[188, 188, 188, 255]
"""

from __future__ import annotations

import struct
from typing import cast

import numpy as np
import numpy.typing as npt

from ..errors import RenderError, did_you_mean
from ..scene.model.types import ENCODINGS as ENCODINGS
from ..scene.model.types import Encoding as Encoding

# IEC 61966-2-1's breakpoint and segments.
SRGB_THRESHOLD = 0.0031308
SRGB_LINEAR_SLOPE = 12.92
SRGB_EXPONENT = 1.0 / 2.4
# PNG gAMA values (gamma times 100000): linear samples, and the sRGB chunk's companion.
PNG_GAMMA_LINEAR = 100000
PNG_GAMMA_SRGB = 45455


def encode_srgb(linear: npt.ArrayLike) -> npt.NDArray[np.float64]:
    """IEC 61966-2-1's encoding of linear values already clamped to [0, 1]:

    encode(x) = 12.92 x                      for x <  0.0031308
              = 1.055 x^(1 / 2.4) - 0.055    otherwise
    """
    x = np.asarray(linear, np.float64)
    high = 1.055 * np.power(np.maximum(x, 0.0), SRGB_EXPONENT) - 0.055
    result: npt.NDArray[np.float64] = np.where(x < SRGB_THRESHOLD, SRGB_LINEAR_SLOPE * x, high)
    return result


def check_encoding(encoding: object) -> Encoding:
    """``encoding`` if it is one of ENCODINGS, else a RenderError (a ValueError) naming
    the choices."""
    if not isinstance(encoding, str) or encoding not in ENCODINGS:
        raise RenderError(f"unknown output encoding {encoding!r}; use one of "
                         + ", ".join(repr(e) for e in ENCODINGS)
                         + did_you_mean(str(encoding), ENCODINGS))
    return cast(Encoding, encoding)


def quantize(color: npt.ArrayLike, encoding: Encoding = "linear",
             bits: int = 8) -> npt.NDArray[np.uint8] | npt.NDArray[np.uint16]:
    """Linear float colour (..., 3 or 4) to 8 or 16 bits: round(encode(clamp(I)) * max);
    the fourth channel (alpha) is clamped and rounded, never encoded."""
    if bits not in (8, 16):
        raise ValueError(f"bits must be 8 or 16, got {bits}")
    values = np.asarray(color)
    if not np.issubdtype(values.dtype, np.floating):
        values = values.astype(np.float64)
    # Linear keeps the array's own float type (float32 rounds as it always has).
    values = np.clip(values, 0.0, 1.0)
    if check_encoding(encoding) == "srgb":
        values = values.astype(np.float64)
        values[..., :3] = encode_srgb(values[..., :3])
    top = (1 << bits) - 1
    dtype = np.uint8 if bits == 8 else np.uint16
    return np.round(values * top).astype(dtype)  # type: ignore[no-any-return]


def png_colour_chunks(encoding: Encoding) -> list[tuple[bytes, bytes]]:
    """The PNG chunks (type, data) that say how a colour image's samples are encoded."""
    if check_encoding(encoding) == "srgb":
        # sRGB rendering intent 0 (perceptual), then gAMA for readers without sRGB.
        return [(b"sRGB", b"\x00"), (b"gAMA", struct.pack(">I", PNG_GAMMA_SRGB))]
    return [(b"gAMA", struct.pack(">I", PNG_GAMMA_LINEAR))]


def png_chunks(data: bytes) -> list[tuple[bytes, bytes]]:
    """Every chunk (type, data) of a PNG file's bytes, in file order (CRCs not checked)."""
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("not a PNG file (bad signature)")
    chunks, offset = [], 8
    while offset + 8 <= len(data):
        length, kind = struct.unpack(">I4s", data[offset:offset + 8])
        chunks.append((kind, data[offset + 8:offset + 8 + length]))
        offset += 12 + length
        if kind == b"IEND":
            break
    return chunks


__all__ = ["ENCODINGS", "Encoding", "check_encoding", "encode_srgb",
           "png_chunks", "png_colour_chunks", "quantize"]
