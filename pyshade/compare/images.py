"""Comparing GPU images with the NumPy twin: statistics, and a diff heat-map on failure.

Differences are measured in 8-bit levels (for uint8 images) or in the images' own units
(float images), per pixel as the largest difference over the colour channels.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import numpy.typing as npt

from ..render.renderer import save_png

Image = npt.NDArray[np.uint8] | npt.NDArray[np.float32] | npt.NDArray[np.float64]


@dataclass(frozen=True)
class Comparison:
    """How two images differ: per-pixel differences and counts over the threshold."""

    difference: npt.NDArray[np.float64]  # (H, W): max over channels of |actual - expected|
    threshold: float
    compared: npt.NDArray[np.bool_]      # (H, W): the pixels that were compared

    @property
    def max_difference(self) -> float:
        values = self.difference[self.compared]
        return float(values.max()) if values.size else 0.0

    @property
    def mean_difference(self) -> float:
        values = self.difference[self.compared]
        return float(values.mean()) if values.size else 0.0

    @property
    def mismatched(self) -> npt.NDArray[np.bool_]:
        return self.compared & (self.difference > self.threshold)

    @property
    def mismatch_count(self) -> int:
        return int(self.mismatched.sum())

    @property
    def ok(self) -> bool:
        return self.mismatch_count == 0

    def summary(self) -> str:
        total = int(self.compared.sum())
        return (f"{self.mismatch_count} of {total} pixels differ by more than {self.threshold:g} "
                f"(max {self.max_difference:.4g}, mean {self.mean_difference:.4g})")


def compare_images(actual: Image, expected: Image, threshold: float = 1.0,
                   mask: npt.NDArray[np.bool_] | None = None, channels: int = 3) -> Comparison:
    """Compare the first ``channels`` channels of two (H, W, C) images of the same shape."""
    a = np.asarray(actual)[..., :channels].astype(np.float64)
    e = np.asarray(expected)[..., :channels].astype(np.float64)
    if a.shape[:2] != e.shape[:2]:
        raise ValueError(f"images differ in size: {a.shape[:2]} vs {e.shape[:2]}")
    difference = np.abs(a - e).max(axis=-1)
    compared = np.ones(difference.shape, bool) if mask is None else np.asarray(mask, bool)
    return Comparison(difference, threshold, compared)


def diff_heatmap(comparison: Comparison, scale: float | None = None) -> npt.NDArray[np.uint8]:
    """An RGB heat-map of the differences: black (equal) through red and yellow to white.

    ``scale`` is the difference shown as white (default: the largest difference).
    Pixels that were not compared are dark blue.
    """
    top = scale if scale is not None else max(comparison.max_difference, 1e-12)
    t = np.clip(comparison.difference / top, 0.0, 1.0)
    red = np.clip(3.0 * t, 0.0, 1.0)
    green = np.clip(3.0 * t - 1.0, 0.0, 1.0)
    blue = np.clip(3.0 * t - 2.0, 0.0, 1.0)
    image = np.stack([red, green, blue, np.ones_like(t)], axis=-1)
    image[~comparison.compared] = (0.0, 0.0, 0.25, 1.0)
    return np.round(image * 255).astype(np.uint8)


def _displayable(image: Image) -> npt.NDArray[np.uint8] | npt.NDArray[np.float32]:
    array = np.asarray(image)
    if array.dtype == np.uint8:
        return array.astype(np.uint8)
    return array.astype(np.float32)


def write_failure_images(directory: str | Path, name: str, actual: Image, expected: Image,
                         comparison: Comparison) -> list[Path]:
    """Write ``name``-actual.png, -expected.png and -diff.png for a person to look at."""
    directory = Path(directory)
    return [
        save_png(_displayable(actual), directory / f"{name}-actual.png"),
        save_png(_displayable(expected), directory / f"{name}-expected.png"),
        save_png(diff_heatmap(comparison), directory / f"{name}-diff.png"),
    ]


def dilate(mask: npt.NDArray[np.bool_], radius: int = 1) -> npt.NDArray[np.bool_]:
    """Dilate a mask by ``radius`` pixels (8-connected)."""
    grown = mask.copy()
    height, width = mask.shape
    for dy in range(-radius, radius + 1):
        for dx in range(-radius, radius + 1):
            if dx == 0 and dy == 0:
                continue
            src = mask[max(0, -dy):height - max(0, dy), max(0, -dx):width - max(0, dx)]
            grown[max(0, dy):height - max(0, -dy), max(0, dx):width - max(0, -dx)] |= src
    return grown


def _differs_from_a_neighbour(values: npt.NDArray[np.generic]) -> npt.NDArray[np.bool_]:
    height, width = values.shape
    edge = np.zeros((height, width), bool)
    horizontal = values[:, 1:] != values[:, :-1]
    vertical = values[1:, :] != values[:-1, :]
    edge[:, 1:] |= horizontal
    edge[:, :-1] |= horizontal
    edge[1:, :] |= vertical
    edge[:-1, :] |= vertical
    return edge


def edge_pixels(object_id: npt.NDArray[np.integer], depth: npt.NDArray[np.floating], *,
                near: float, far: float, primitive_id: npt.NDArray[np.integer] | None = None,
                relative_depth_step: float = 0.05, radius: int = 1) -> npt.NDArray[np.bool_]:
    """Pixels within ``radius`` of a silhouette, a depth edge or (optionally) a face edge.

    A silhouette is a change of object id (background included); a depth edge is a step
    in eye-space distance larger than ``relative_depth_step`` of the distance; with
    ``primitive_id``, a change of triangle counts too (flat shading's colour edges).
    """
    window = np.asarray(depth, np.float64)
    distance = near * far / (far - window * (far - near))
    edge = _differs_from_a_neighbour(np.asarray(object_id))
    if primitive_id is not None:
        edge |= _differs_from_a_neighbour(np.asarray(primitive_id))
    step_x = np.abs(np.diff(distance, axis=1)) > relative_depth_step * distance[:, 1:]
    step_y = np.abs(np.diff(distance, axis=0)) > relative_depth_step * distance[1:, :]
    edge[:, 1:] |= step_x
    edge[:, :-1] |= step_x
    edge[1:, :] |= step_y
    edge[:-1, :] |= step_y
    return dilate(edge, radius - 1) if radius > 1 else edge


@dataclass(frozen=True)
class EdgeTolerantComparison:
    """A comparison that counts mismatches on edge pixels apart from interior ones."""

    comparison: Comparison
    edges: npt.NDArray[np.bool_]
    covered: npt.NDArray[np.bool_]

    @property
    def interior_mismatches(self) -> int:
        return int((self.comparison.mismatched & ~self.edges).sum())

    @property
    def edge_mismatches(self) -> int:
        return int((self.comparison.mismatched & self.edges).sum())

    @property
    def edge_mismatch_fraction(self) -> float:
        """Edge mismatches as a share of the covered (non-background) pixels."""
        return self.edge_mismatches / max(int(self.covered.sum()), 1)

    def ok(self, max_edge_fraction: float) -> bool:
        return self.interior_mismatches == 0 and self.edge_mismatch_fraction <= max_edge_fraction

    def summary(self) -> str:
        interior = int((~self.edges & self.comparison.compared).sum())
        return (f"interior: {self.interior_mismatches} of {interior} pixels off by more than "
                f"{self.comparison.threshold:g}; edges: {self.edge_mismatches} of "
                f"{int(self.edges.sum())} edge pixels off "
                f"({100 * self.edge_mismatch_fraction:.3f} % of {int(self.covered.sum())} "
                f"covered pixels); max {self.comparison.max_difference:.4g}")


def compare_edge_tolerant(actual: Image, expected: Image, edges: npt.NDArray[np.bool_],
                          covered: npt.NDArray[np.bool_], threshold: float = 1.0,
                          channels: int = 4,
                          mask: npt.NDArray[np.bool_] | None = None) -> EdgeTolerantComparison:
    """Compare two images; mismatches on ``edges`` are counted, not failed.

    ``covered`` (the non-background pixels) is what the edge share is measured against;
    ``mask`` limits the comparison to some pixels (default: all).
    """
    comparison = compare_images(actual, expected, threshold, mask=mask, channels=channels)
    return EdgeTolerantComparison(comparison, np.asarray(edges, bool), np.asarray(covered, bool))


def neighbourhood_mismatches(actual: Image, expected: Image, threshold: float = 1.0,
                             radius: int = 1, channels: int = 4) -> npt.NDArray[np.bool_]:
    """Pixels that differ and have no match within ``radius`` in the other image.

    The position-deviation tolerance of the Khronos conformance tests: a pixel passes if
    the other image has a pixel within ``threshold`` at most ``radius`` pixels away.
    Used for lines (wireframes) and for comparing two PNGs without depth buffers.
    """
    a = np.asarray(actual)[..., :channels].astype(np.float64)
    e = np.asarray(expected)[..., :channels].astype(np.float64)
    if a.shape != e.shape:
        raise ValueError(f"images differ in shape: {a.shape} vs {e.shape}")
    height, width = a.shape[:2]

    def unmatched(x: npt.NDArray[np.float64], y: npt.NDArray[np.float64]) -> npt.NDArray[np.bool_]:
        matched = np.zeros((height, width), bool)
        padded = np.pad(y, ((radius, radius), (radius, radius), (0, 0)), mode="edge")
        for dy in range(2 * radius + 1):
            for dx in range(2 * radius + 1):
                shifted = padded[dy:dy + height, dx:dx + width]
                matched |= np.abs(x - shifted).max(axis=-1) <= threshold
        return ~matched

    return unmatched(a, e) | unmatched(e, a)
