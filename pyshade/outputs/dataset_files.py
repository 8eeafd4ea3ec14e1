"""Writing render outputs in the conventions datasets and vision tools use.

- colour: ``STEM.png``, 8-bit RGBA; ``color_bits=16`` writes 16-bit RGBA from a float
  target (Pillow writes 16-bit PNGs only for one channel, so RGBA16 goes through the small
  writer below, on the standard library's zlib); either in the frame's output encoding
  (pyshade.outputs.encoding), tagged with its colour chunk (gAMA 1.0 for linear, sRGB for srgb);
- depth: ``STEM.depth.png``, 16-bit millimetres (scene units taken as metres; 0 where
  there is no surface or the depth passes 65.535 m, the usual "no depth" value), and
  ``STEM.depth.npy``, float32 scene units;
- normal: ``STEM.normal.npy`` (float32) and ``STEM.normal.png`` (8-bit, n / 2 + 0.5);
- position, window_depth, uv, albedo: ``STEM.OUTPUT.npy`` (albedo linear, float32);
- mask: ``STEM.mask.png``, 8-bit, or 16-bit past 255 objects;
- alpha: ``STEM.alpha.png``, 8-bit;
- every output but colour also in one ``STEM.npz``.

Each file is written to a temporary name and renamed when complete.
"""

from __future__ import annotations

import io
import struct
import zlib
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np
import numpy.typing as npt
from PIL import Image

from ..errors import RenderError
from ..render.renderer import Frame, save_png
from .atomic import write_atomically
from .encoding import png_colour_chunks, quantize


def png16_bytes(array: npt.NDArray[np.uint16],
                chunks: Sequence[tuple[bytes, bytes]] = ()) -> bytes:
    """A 16-bit PNG (grey, grey+alpha, RGB or RGBA by the channel count) of (H, W[, C]);
    ``chunks`` (type, data) go between IHDR and IDAT, where colour-space chunks belong."""
    if array.ndim == 2:
        array = array[..., None]
    height, width, channels = array.shape
    colour_type = {1: 0, 2: 4, 3: 2, 4: 6}[channels]
    rows = np.ascontiguousarray(array.astype(">u2")).view(np.uint8).reshape(
        height, width * channels * 2)
    raw = b"".join(b"\x00" + row.tobytes() for row in rows)  # filter type 0 per row

    def chunk(kind: bytes, data: bytes) -> bytes:
        return (struct.pack(">I", len(data)) + kind + data
                + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    header = struct.pack(">IIBBBBB", width, height, 16, colour_type, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header)
            + b"".join(chunk(kind, data) for kind, data in chunks)
            + chunk(b"IDAT", zlib.compress(raw, 6)) + chunk(b"IEND", b""))


def depth_millimetres(depth: npt.NDArray[np.floating], scale: float = 1000.0
                      ) -> npt.NDArray[np.uint16]:
    """Depth in scene units -> uint16 millimetres; 0 for no surface or out of range."""
    mm = np.round(np.asarray(depth, np.float64) * scale)
    return np.where((mm > 0) & (mm <= 65535), mm, 0).astype(np.uint16)


Writer = Callable[[io.BufferedWriter], None]


def _png(image: Image.Image) -> Writer:
    def write(stream: io.BufferedWriter) -> None:
        image.save(stream, format="PNG")
    return write


def _raw(data: bytes) -> Writer:
    def write(stream: io.BufferedWriter) -> None:
        stream.write(data)
    return write


def _npy(array: npt.NDArray[np.generic]) -> Writer:
    def write(stream: io.BufferedWriter) -> None:
        np.save(stream, np.asarray(array, np.float32))
    return write


def _npz(arrays: dict[str, npt.NDArray[np.generic]]) -> Writer:
    def write(stream: io.BufferedWriter) -> None:
        np.savez_compressed(stream, **arrays)  # type: ignore[arg-type]
    return write


# The files of each output besides the .npz, by suffix after the stem (what save_outputs
# writes); any other output is one STEM.OUTPUT.npy.
OUTPUT_SUFFIXES: dict[str, tuple[str, ...]] = {
    "color": (".png",), "depth": (".depth.png", ".depth.npy"),
    "normal": (".normal.npy", ".normal.png"), "mask": (".mask.png",), "alpha": (".alpha.png",),
}


def output_suffixes(name: str) -> tuple[str, ...]:
    """The suffixes after the stem of the files ``save_outputs`` writes for output ``name``
    (the .npz that holds every data output aside)."""
    return OUTPUT_SUFFIXES.get(name, (f".{name}.npy",))


def save_outputs(frame: Frame, stem: str | Path, *, color_bits: int = 8,
                 depth_scale: float = 1000.0) -> list[Path]:
    """Write every output of ``frame`` next to ``stem`` (a path without suffix)."""
    stem = Path(stem)
    if color_bits not in (8, 16):
        raise RenderError(f"color_bits must be 8 or 16, got {color_bits}")
    written: list[Path] = []

    def target(suffix: str) -> Path:
        return stem.with_name(stem.name + suffix)

    outputs = frame.outputs or {"color": frame.color}
    for name, array in outputs.items():
        if name == "color":
            if color_bits == 16:
                if array.dtype == np.uint8:
                    raise RenderError("a 16-bit colour PNG needs a float target; render with "
                                      "dtype='float16' or 'float32'")
                data = png16_bytes(quantize(array, frame.encoding, 16),  # type: ignore[arg-type]
                                   png_colour_chunks(frame.encoding))
                written.append(write_atomically(target(".png"), _raw(data)))
            else:
                written.append(save_png(array, target(".png"),  # type: ignore[arg-type]
                                        encoding=frame.encoding))
        elif name == "depth":
            mm = depth_millimetres(array, depth_scale)  # type: ignore[arg-type]
            written.append(write_atomically(target(".depth.png"), _png(Image.fromarray(mm))))
            written.append(write_atomically(target(".depth.npy"), _npy(array)))
        elif name == "normal":
            written.append(write_atomically(target(".normal.npy"), _npy(array)))
            shown = np.round((np.asarray(array) * 0.5 + 0.5) * 255).astype(np.uint8)
            shown[(np.asarray(array) == 0).all(axis=-1)] = 0
            written.append(write_atomically(target(".normal.png"), _png(Image.fromarray(shown))))
        elif name == "mask":
            ids = np.asarray(array)
            dtype = np.uint8 if ids.max(initial=0) <= 255 else np.uint16
            mask = Image.fromarray(ids.astype(dtype))
            written.append(write_atomically(target(".mask.png"), _png(mask)))
        elif name == "alpha":
            shown = np.round(np.clip(array, 0, 1) * 255).astype(np.uint8)
            written.append(write_atomically(target(".alpha.png"), _png(Image.fromarray(shown))))
        else:
            written.append(write_atomically(target(f".{name}.npy"), _npy(array)))
    data_outputs = {k: v for k, v in outputs.items() if k != "color"}
    if data_outputs:
        written.append(write_atomically(target(".npz"), _npz(data_outputs)))
    return written
