"""The default light rig's goal, held on the public model files committed under
tests/assets: where a file brings no lights, at most 5 % of a model's pixels whose
albedo is above 20 % are lit below 5 % luminance (scripts/light_rig_dark_share.py runs
the same measure over the whole corpus)."""

from __future__ import annotations

import numpy as np
import pytest

from pyshade.render import Renderer

from ..support.scripts import ROOT, load_script

dark_shares = load_script("scripts/light_rig_dark_share.py", "light_rig_dark_share")
ASSETS = ROOT / "tests" / "assets"


def test_the_measure_counts_dark_pixels_inside_the_outline_where_the_albedo_is_bright(
        ) -> None:
    mask = np.zeros((12, 12), np.int32)
    mask[1:11, 1:11] = 1                      # a 10 x 10 model: 8 x 8 inside its outline
    albedo = np.zeros((12, 12, 4), np.float32)
    albedo[..., :3] = 0.5
    albedo[1:3, 1:11, :3] = 0.1               # two dim rows: not counted (one inside)
    colour = np.full((12, 12, 4), 0.5, np.float32)
    colour[5, 3:6, :3] = 0.01                 # three dark pixels where it is bright
    colour[2, 4, :3] = 0.0                    # dark, but the albedo is dim there
    share, counted = dark_shares.dark_share(colour, albedo, mask)
    assert counted == 8 * 8 - 8 and share == pytest.approx(3 / 56)
    assert dark_shares.dark_share(colour, albedo * 0.1, mask) == (None, 0)


def test_the_rig_leaves_at_most_5_percent_dark_on_the_committed_files(
        renderer: Renderer) -> None:
    files = dark_shares.corpus_files([ASSETS])
    shares = [dark_shares.measure(path, path.name, renderer) for path in files]
    rig = [s for s in shares if not s.own_lights and s.dark is not None]
    assert len(rig) >= 20
    over = {s.name: round(s.dark, 4) for s in rig if s.dark > dark_shares.GOAL}
    assert not over, over
