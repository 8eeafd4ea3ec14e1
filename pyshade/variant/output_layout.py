"""The fragment stage's outputs after colour: each data output's attachment, in order.

The switch table names each one's location in a ``PYSHADE_OUT_*`` define; an output plan
(:mod:`pyshade.plan.outputs`) picks which of them a frame draws.
"""

from __future__ import annotations

# Data outputs in attachment order: (components read back, components stored). Three-
# component float targets are not colour-renderable everywhere, so normal, position and
# albedo are stored RGBA and read as RGB. A new output goes last: the others keep their
# locations.
DATA_OUTPUTS: dict[str, tuple[int, int]] = {
    "depth": (1, 1),
    "normal": (3, 4),
    "position": (3, 4),
    "mask": (1, 1),
    "uv": (2, 2),
    "albedo": (3, 4),
}
RAW_SURFACE_PLANES: tuple[str, ...] = ("surface_position", "surface_normal", "surface_uv")
ATTACHMENTS = {**DATA_OUTPUTS, **{name: (4, 4) for name in RAW_SURFACE_PLANES}}
