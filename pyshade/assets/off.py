"""OFF (Object File Format) and its COFF / NOFF / CNOFF forms: positions, optional vertex
normals and colours, polygons fanned. Colours written as integers are 0-255, as decimals
0-1 (the format's two declared forms); face colours are reported as skipped."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..errors import MeshError
from ..scene import Material
from .build import fan, indexed_mesh
from .model import Asset, AssetPart
from .normals import DEFAULT_CREASE_ANGLE
from .text import read_text


def _colour(tokens: list[str]) -> list[float]:
    integers = all("." not in t and "e" not in t.lower() for t in tokens)
    values = [float(t) / (255.0 if integers else 1.0) for t in tokens]
    return ([*values, 1.0])[:4] if len(values) == 3 else values[:4]


def read_off(path: Path, crease_angle: float = DEFAULT_CREASE_ANGLE) -> Asset:
    asset = Asset(str(path), "OFF")
    lines = [line.split("#", 1)[0].split() for line in read_text(path).splitlines()]
    lines = [line for line in lines if line]
    if not lines or not lines[0][0].endswith("OFF"):
        raise MeshError(f"{path}: not an OFF file (the first word must be OFF, COFF, NOFF...)")
    kind = lines[0][0]
    rest = lines[0][1:]
    body = lines[1:] if not rest else [rest, *lines[1:]]
    try:
        vertex_count, face_count = int(body[0][0]), int(body[0][1])
        rows = body[1:1 + vertex_count]
        positions = np.array([[float(t) for t in r[:3]] for r in rows])
        has_normals = "N" in kind[:-3]
        normals = (np.array([[float(t) for t in r[3:6]] for r in rows]) if has_normals
                   else None)
        first_colour = 6 if has_normals else 3
        colours = None
        if "C" in kind[:-3] or any(len(r) > first_colour for r in rows):
            colours = np.clip(np.array([_colour(r[first_colour:first_colour + 4])
                                        for r in rows]), 0.0, 1.0)
        faces = body[1 + vertex_count:1 + vertex_count + face_count]
        sizes = np.array([int(f[0]) for f in faces], np.int64)
        flat = np.array([int(t) for f in faces for t in f[1:1 + int(f[0])]], np.int64)
        face_colours = sum(len(f) > 1 + int(f[0]) for f in faces)
    except (ValueError, IndexError):
        raise MeshError(f"{path}: the OFF body does not match its counts") from None
    if face_colours:
        asset.skip(f"{face_colours} face colour(s) skipped (per-face values are not drawn)")
    corners, _ = fan(sizes)
    if not len(corners):
        raise MeshError(f"mesh file {str(path)!r} holds no triangles")
    mesh, how = indexed_mesh(path.name, positions, flat[corners], normals, None, colours,
                             crease_angle)
    asset.parts.append(AssetPart(mesh, Material(), np.eye(4), path.stem, how))
    return asset
