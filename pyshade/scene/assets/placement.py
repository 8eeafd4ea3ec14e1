"""Every part's placement checked by the scene's rule for model matrices (finite, within
float32's reach, not flattening), so a file's zero scale or NaN translation is one error
naming the file and the part rather than a failure when the scene is built."""

from __future__ import annotations

from ...errors import MeshError
from ..model.objects import checked_model
from .asset import Asset


def check_placements(asset: Asset) -> Asset:
    """``asset`` unchanged, or MeshError naming the first part whose matrix breaks the
    rule."""
    for part in asset.parts:
        try:
            checked_model(part.matrix)
        except ValueError as exc:
            raise MeshError(f"{asset.path}: part {part.name!r} is placed by a transform "
                            f"pyshade cannot draw: {exc}; repair the file's node transforms "
                            "(a scale of 0, NaN or a huge translation)") from None
    return asset
