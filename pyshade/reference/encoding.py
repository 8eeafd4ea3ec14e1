"""The twin of shaders/output/: how an image's linear intensities are encoded for display."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt


def srgb_encode(c: npt.ArrayLike) -> npt.NDArray[np.float64]:
    """A linear intensity c in [0, 1] to its sRGB encoding (IEC 61966-2-1's exact
    piecewise transfer function, not a 2.2 gamma):
        12.92 c                     for c <= 0.0031308
        1.055 c^(1 / 2.4) - 0.055   otherwise
    """
    c = np.asarray(c, np.float64)
    high = 1.055 * np.power(np.maximum(c, 0.0), 1.0 / 2.4) - 0.055
    encoded: npt.NDArray[np.float64] = np.where(c <= 0.0031308, 12.92 * c, high)
    return encoded
