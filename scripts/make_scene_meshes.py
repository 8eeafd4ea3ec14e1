"""Writes the mesh files the scenes in scenes/ read (run from the repository's top):
scenes/meshes/painted_torus.ply, a torus whose vertices carry 8-bit RGBA colours (a
"scan" with colour per vertex: hue around the ring, lighter on the outside)."""

from __future__ import annotations

import colorsys
from pathlib import Path

import numpy as np

from pyshade.scene import meshes


def painted_torus(path: Path) -> None:
    torus = meshes.torus(0.55, 0.22, (48, 20))
    p = torus.positions.astype(np.float64)
    hue = (np.arctan2(p[:, 0], p[:, 2]) / (2 * np.pi)) % 1.0
    outward = (np.hypot(p[:, 0], p[:, 2]) - 0.55) / 0.22  # -1 inside .. 1 outside
    rgb = np.array([colorsys.hsv_to_rgb(h, 0.85, 0.55 + 0.4 * (o + 1) / 2)
                    for h, o in zip(hue, outward, strict=True)])
    colours = np.round(rgb * 255).astype(int)
    lines = ["ply", "format ascii 1.0", f"element vertex {len(p)}",
             "property float x", "property float y", "property float z",
             "property float nx", "property float ny", "property float nz",
             "property uchar red", "property uchar green", "property uchar blue",
             "property uchar alpha", f"element face {len(torus.faces)}",
             "property list uchar int vertex_indices", "end_header"]
    lines += [" ".join([*(f"{v:.6f}" for v in (*pos, *n)), *(str(c) for c in col), "255"])
              for pos, n, col in zip(p, torus.normals, colours, strict=True)]
    lines += [f"3 {a} {b} {c}" for a, b, c in torus.faces]
    path.write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    painted_torus(Path("scenes/meshes/painted_torus.ply"))
