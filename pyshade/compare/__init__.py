"""The comparison step's tools: images compared with statistics and heat-maps
(:mod:`.images`), one GLSL function run over NumPy arrays (:mod:`.glsl_eval`), float32
errors in ULPs (:mod:`.precision`), the pytest plugin (:mod:`.plugin`) and the
documentation's figures (:mod:`.figures`). The NumPy twin
they compare against is :mod:`pyshade.reference`."""

from .images import (
    Comparison,
    EdgeTolerantComparison,
    compare_edge_tolerant,
    compare_images,
    diff_heatmap,
    dilate,
    edge_pixels,
    neighbourhood_mismatches,
    write_failure_images,
)

__all__ = [
    "Comparison", "EdgeTolerantComparison", "compare_edge_tolerant", "compare_images",
    "diff_heatmap", "dilate", "edge_pixels", "neighbourhood_mismatches",
    "write_failure_images",
]
