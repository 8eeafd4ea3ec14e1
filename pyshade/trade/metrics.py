"""How far a rendered image is from the exact reference, in measures a user recognises.

All on the displayed RGB, both images clipped to [0, 1] (8-bit images divided by 255):

- ``max_error``, ``mean_error``: the largest and the mean absolute channel difference;
- ``psnr_db``: 10 log10(1 / MSE);
- ``share_off``: the share of pixels with a channel off by more than 1/255;
- ``interior_max_error``: the largest difference on pixels away from silhouettes, so that
  shading error shows (a silhouette pixel is off by up to the full contrast wherever an
  edge moves by one pixel): pixels whose every reference ray hit one object, which the
  render covers with that same object, at least ``INTERIOR_MARGIN`` pixels from any pixel
  that is not;
- ``ssim``: the structural similarity index (scikit-image, RGB, 7 x 7 windows, data range 1);
  1 is identical, so its error is 1 - SSIM;
- ``flip_mean``: the mean of NVIDIA's FLIP perceptual difference map (the flip-evaluator
  package, LDR, the images taken as sRGB-encoded as they are displayed, 67 pixels per
  degree); 0 is identical.

scikit-image and flip-evaluator come with the ``metrics`` extra; without them ``ssim`` and
``flip_mean`` are NaN and asking for them by name is one clear error.
"""

from __future__ import annotations

import math
from collections.abc import Collection
from dataclasses import dataclass
from typing import Literal

import numpy as np
import numpy.typing as npt

from ..errors import PyshadeError

Metric = Literal["mean", "max", "interior_max", "ssim", "flip", "share", "psnr"]
METRICS: tuple[Metric, ...] = ("mean", "max", "interior_max", "ssim", "flip", "share", "psnr")
OPTIONAL: dict[Metric, str] = {"ssim": "scikit-image", "flip": "flip-evaluator"}
INTERIOR_MARGIN = 2  # pixels


@dataclass(frozen=True)
class Errors:
    """One image's error measures against the reference (NaN: not computed)."""

    max_error: float
    mean_error: float
    psnr_db: float
    share_off: float
    interior_max_error: float
    ssim: float
    flip_mean: float

    def error(self, metric: Metric) -> float:
        """The measure as an error, smaller is better: 1 - SSIM for SSIM, -PSNR for PSNR."""
        return {"max": self.max_error, "mean": self.mean_error, "share": self.share_off,
                "psnr": -self.psnr_db, "interior_max": self.interior_max_error,
                "ssim": 1.0 - self.ssim, "flip": self.flip_mean}[metric]


def available(metric: Metric) -> bool:
    """Whether the package behind ``metric`` (if any) is installed."""
    if metric == "ssim":
        try:
            import skimage.metrics  # noqa: F401
        except ImportError:
            return False
    if metric == "flip":
        try:
            import flip_evaluator  # noqa: F401
        except ImportError:
            return False
    return True


def require(metric: Metric) -> None:
    """One clear error when ``metric``'s package is missing."""
    if not available(metric):
        raise PyshadeError(f"the {metric} metric needs the {OPTIONAL[metric]} package: "
                           "pip install 'pyshade[metrics]'")


def displayed(image: npt.NDArray[np.generic]) -> npt.NDArray[np.float64]:
    """The RGB a viewer sees, in [0, 1]: 8-bit divided by 255, floats clipped."""
    shown = image[..., :3].astype(np.float64)
    if image.dtype == np.uint8:
        shown /= 255.0
    clipped: npt.NDArray[np.float64] = np.clip(shown, 0.0, 1.0)
    return clipped


def interior_mask(reference_index: npt.NDArray[np.int64],
                  rendered_index: npt.NDArray[np.int64] | None,
                  margin: int = INTERIOR_MARGIN) -> npt.NDArray[np.bool_]:
    """Pixels of one object in the reference (index >= 0) and the render (same index,
    where given), ``margin`` pixels (a square neighbourhood) from any pixel that is not."""
    good = reference_index >= 0
    if rendered_index is not None:
        good &= rendered_index == reference_index
    # A pixel is interior if its whole (2 margin + 1)^2 neighbourhood is good and one object.
    height, width = good.shape
    padded_good = np.pad(good, margin, constant_values=False)
    padded_index = np.pad(reference_index, margin, constant_values=-3)
    interior = good.copy()
    for dy in range(-margin, margin + 1):
        for dx in range(-margin, margin + 1):
            window = (slice(margin + dy, margin + dy + height),
                      slice(margin + dx, margin + dx + width))
            interior &= padded_good[window] & (padded_index[window] == reference_index)
    return interior


def ssim_index(a: npt.NDArray[np.float64], b: npt.NDArray[np.float64]) -> float:
    """Mean SSIM of two RGB images in [0, 1] (scikit-image, 7 x 7 windows, per channel)."""
    from skimage.metrics import structural_similarity

    return float(structural_similarity(a, b, channel_axis=-1, data_range=1.0))


def flip_mean(test: npt.NDArray[np.float64], reference: npt.NDArray[np.float64]) -> float:
    """Mean FLIP difference (flip-evaluator, LDR, sRGB-encoded inputs)."""
    import flip_evaluator

    _, mean, _ = flip_evaluator.evaluate(reference.astype(np.float32), test.astype(np.float32),
                                         "LDR", inputsRGB=True, applyMagma=False)
    return float(mean)


def image_errors(image: npt.NDArray[np.generic], reference: npt.NDArray[np.float64],
                 interior: npt.NDArray[np.bool_] | None = None,
                 metrics: Collection[Metric] = METRICS) -> Errors:
    """Every measure of ``image`` against ``reference`` ((H, W, 3|4), reference in float).

    ``interior``: where interior_max_error looks (default: nowhere, NaN). The SSIM and
    FLIP measures are computed only when in ``metrics`` and installed (else NaN).
    """
    a, b = displayed(image), np.clip(reference[..., :3], 0.0, 1.0)
    error = np.abs(a - b)
    mse = float((error ** 2).mean())
    psnr = math.inf if mse == 0 else 10 * math.log10(1.0 / mse)
    per_pixel = error.max(axis=-1)
    inside = math.nan
    if interior is not None:
        inside = float(per_pixel[interior].max()) if interior.any() else 0.0
    ssim = ssim_index(a, b) if "ssim" in metrics and available("ssim") else math.nan
    flip = flip_mean(a, b) if "flip" in metrics and available("flip") else math.nan
    return Errors(float(error.max()), float(error.mean()), psnr,
                  float((per_pixel > 1.0 / 255 + 1e-9).mean()), inside, ssim, flip)
