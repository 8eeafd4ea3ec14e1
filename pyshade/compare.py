"""Comparing GPU images with the NumPy twin: statistics, and a diff heat-map on failure.

Differences are measured in 8-bit levels (for uint8 images) or in the images' own units
(float images), per pixel as the largest difference over the colour channels.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import numpy.typing as npt

from .render import save_png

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
