"""OFF (Object File Format) and its COFF / NOFF / CNOFF forms: positions, optional vertex
normals and colours, polygons fanned. Colours written as integers are 0-255, as decimals
0-1 (the format's two declared forms); face colours are reported as skipped."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ...errors import MeshError
from .asset import Asset, AssetPart
from .build import fan, indexed_mesh
from .file_materials import default_material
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
        if all(len(r) >= first_colour + 3 for r in rows):
            colours = np.clip(np.array([_colour(r[first_colour:first_colour + 4])
                                        for r in rows]), 0.0, 1.0)
        elif any(len(r) > first_colour for r in rows):
            asset.skip("colours given for some vertices only: all ignored")
        faces = body[1 + vertex_count:1 + vertex_count + face_count]
        sizes = np.array([int(f[0]) for f in faces], np.int64)
        if any(int(f[0]) > len(f) - 1 or int(f[0]) < 0 for f in faces):
            raise ValueError  # a face counting more corners than its line holds
        flat = np.array([int(t) for f in faces for t in f[1:1 + int(f[0])]], np.int64)
        tails = [f[1 + int(f[0]):] for f in faces]
        face_colours = (np.clip(np.array([_colour(t[:4]) for t in tails]), 0.0, 1.0)
                        if all(len(t) >= 3 for t in tails) else None)
    except (ValueError, IndexError):
        raise MeshError(f"{path}: the OFF body does not match its counts") from None
    if any(tails) and (face_colours is None or colours is not None):
        asset.skip(f"{sum(1 for t in tails if t)} face colour(s) skipped (drawn only where "
                   "every face has one and the vertices have none)")
        face_colours = None
    corners, polygon = fan(sizes)
    if not len(corners):
        raise MeshError(f"mesh file {str(path)!r} holds no triangles")
    if face_colours is not None:  # each face its own colour: one vertex per corner
        corner = flat[corners].reshape(-1)
        mesh, how = indexed_mesh(path.name, positions[corner],
                                 np.arange(len(corner)).reshape(-1, 3),
                                 None if normals is None else normals[corner], None,
                                 np.repeat(face_colours[polygon], 3, axis=0), crease_angle)
    else:
        mesh, how = indexed_mesh(path.name, positions, flat[corners], normals, None, colours,
                                 crease_angle)
    material = default_material(mesh.colors is not None)
    asset.parts.append(AssetPart(mesh, material, np.eye(4), path.stem, how))
    return asset
