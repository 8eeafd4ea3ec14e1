"""The mirror's reflection pass held to the twin's: cut at the mirror plane, not uncut."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from pyshade.reference.image import ReferenceFrame


def check_reflection_pass_is_cut(image: npt.NDArray[np.floating], cut: ReferenceFrame,
                                 uncut: ReferenceFrame) -> None:
    """``image`` (float RGBA, row 0 at the top) equals the twin's pass ``cut`` at the plane
    within 1e-3 on interior pixels (float colour: the GPU interpolates in float32; 7.3e-4
    at most measured on EGL), and where cutting changes the twin's image it differs from
    ``uncut``, so a pass drawn without the clip plane fails."""
    differs = np.abs(cut.color - uncut.color).max(axis=-1) > 0.02
    assert differs.sum() > 20
    interior = (cut.object_id == np.roll(cut.object_id, 1, 0)) \
        & (cut.object_id == np.roll(cut.object_id, 1, 1)) \
        & (cut.object_id == np.roll(cut.object_id, -1, 0)) \
        & (cut.object_id == np.roll(cut.object_id, -1, 1))
    np.testing.assert_allclose(image[interior][:, :3], cut.color[interior][:, :3], atol=1e-3)
    assert np.abs(image[differs & interior][:, :3]
                  - uncut.color[differs & interior][:, :3]).max() > 0.02
