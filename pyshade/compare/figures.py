"""Figures for people to look at: the classic shading comparison, GPU-vs-twin heat-maps."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace

import numpy as np
import numpy.typing as npt
from PIL import Image, ImageDraw

from ..reference.image import render_reference
from ..reference.lighting import to_unorm8
from ..render.renderer import Renderer
from ..scene import Scene, Shading
from .images import compare_images, diff_heatmap

Picture = npt.NDArray[np.uint8]
LABEL_HEIGHT = 18


def labelled(image: Picture, label: str) -> Picture:
    """The image with a caption strip above it."""
    height, width = image.shape[:2]
    canvas = Image.new("RGBA", (width, height + LABEL_HEIGHT), (255, 255, 255, 255))
    picture = Image.fromarray(image).convert("RGBA")
    backdrop = Image.new("RGBA", picture.size, (0, 0, 0, 255))
    canvas.paste(Image.alpha_composite(backdrop, picture), (0, LABEL_HEIGHT))
    ImageDraw.Draw(canvas).text((4, 3), label, fill=(0, 0, 0, 255))
    return np.asarray(canvas)


def grid(rows: Sequence[Sequence[Picture]]) -> Picture:
    """Tiles of equal size, row by row (short rows padded with white)."""
    tile_h, tile_w = rows[0][0].shape[:2]
    columns = max(len(row) for row in rows)
    out = np.full((tile_h * len(rows), tile_w * columns, 4), 255, np.uint8)
    for r, row in enumerate(rows):
        for c, tile in enumerate(row):
            out[r * tile_h:(r + 1) * tile_h, c * tile_w:(c + 1) * tile_w] = tile
    return out


def _with(scene: Scene, shading: Shading) -> Scene:
    return replace(scene, objects=tuple(replace(o, shading=shading) for o in scene.objects))


def _no_specular(scene: Scene) -> Scene:
    return replace(scene, objects=tuple(
        replace(o, material=replace(o.material, specular=(0.0, 0.0, 0.0))) for o in scene.objects))


def shading_comparison(renderer: Renderer, scene: Scene, size: tuple[int, int]) -> Picture:
    """The classic comparison: wireframe, flat, Gouraud and Phong; with and without specular.

    Row 1: the four shading models with specular highlights. Row 2: flat, Gouraud and
    Phong without the specular term, and the heat-map of |Gouraud - Phong| with
    specular (where per-vertex lighting misses highlights).
    """
    scene = scene.with_size(size)
    models: tuple[Shading, ...] = ("wireframe", "flat", "gouraud", "phong")
    with_spec = {model: renderer.render(_with(scene, model)).color for model in models}
    plain = _no_specular(scene)
    without = {model: renderer.render(_with(plain, model)).color for model in models[1:]}
    difference = compare_images(with_spec["gouraud"], with_spec["phong"])
    top = [labelled(with_spec[m].astype(np.uint8), f"{m}, specular") for m in with_spec]
    bottom = [labelled(without[m].astype(np.uint8), f"{m}, no specular") for m in without]
    bottom.append(labelled(diff_heatmap(difference),
                           f"|gouraud - phong| (max {difference.max_difference:.0f}/255)"))
    return grid([top, bottom])


def twin_heatmaps(renderer: Renderer, scene: Scene, size: tuple[int, int]) -> Picture:
    """Per shading model: the GPU image and the heat-map of |GPU - reference| (x50)."""
    scene = scene.with_size(size)
    tiles = []
    models: tuple[Shading, ...] = ("flat", "gouraud", "phong")
    for model in models:
        shaded = _with(scene, model)
        gpu = renderer.render(shaded).color.astype(np.uint8)
        expected = to_unorm8(render_reference(shaded).color, shaded.output_encoding)
        result = compare_images(gpu, expected, channels=4)
        tiles.append([labelled(gpu, f"{model}: GPU"),
                      labelled(diff_heatmap(result, scale=255 / 50),
                               f"|GPU - twin| x50, max {result.max_difference:.0f}/255")])
    return grid([[tile for pair in tiles for tile in pair]])
