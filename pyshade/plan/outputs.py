"""Which attachments a frame draws and reads back: only the outputs asked for.

An :class:`OutputPlan` turns a set of requested outputs (see ``pyshade.render.OUTPUTS``)
into render-target attachments: colour at attachment 0, then one float attachment per
data output in :data:`DATA_OUTPUTS` order (metric depth and the mask as one float plane
each, normal and position as RGBA32F, uv as RG32F), with the fragment stage's
``PYSHADE_OUT_*`` defines naming each one's location.

A plan with ``surface`` draws the three raw surface planes instead of data outputs (the
twin tests' route, ``render(..., surface_outputs=True)``): world position and object id,
the interpolated normal and primitive id, texture coordinates and the first shadow's
visibility, RGBA32F each.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..variant.output_layout import DATA_OUTPUTS, RAW_SURFACE_PLANES


@dataclass(frozen=True)
class OutputPlan:
    """The attachments and readbacks one set of requested outputs needs.

    ``color``: read the colour plane (asked for as ``color`` or ``alpha``, or nothing
    asked for at all: then ``Frame.color`` alone comes back); ``data``: the data
    attachments 1, 2, ... in this order; ``window_depth``: read the depth buffer;
    ``surface``: the raw surface planes are attachments 1, 2, 3 instead, colour is
    always read, and ``derived`` names the data outputs computed from those planes.
    """

    color: bool
    data: tuple[str, ...]
    window_depth: bool
    alpha: bool
    color_output: bool
    surface: bool = False
    derived: tuple[str, ...] = ()

    @classmethod
    def of(cls, wanted: set[str] | frozenset[str], surface: bool = False) -> OutputPlan:
        data = tuple(name for name in DATA_OUTPUTS if name in wanted)
        return cls(color=surface or not wanted or "color" in wanted or "alpha" in wanted,
                   data=() if surface else data,
                   window_depth="window_depth" in wanted, alpha="alpha" in wanted,
                   color_output="color" in wanted, surface=surface,
                   derived=data if surface else ())

    @property
    def attachments(self) -> tuple[str, ...]:
        """The planes drawn after colour, in attachment order."""
        return RAW_SURFACE_PLANES if self.surface else self.data

    def location(self, name: str) -> int:
        """The colour attachment (and fragment output location) of a data output or raw
        surface plane: the order ShaderFeatures.with_outputs(plan.data) numbers them in."""
        return 1 + self.attachments.index(name)


@dataclass(frozen=True)
class PlanKey:
    """A render target's size, colour format, MSAA samples and planes after colour
    (``OutputPlan.attachments``)."""

    width: int
    height: int
    dtype: str
    samples: int
    data: tuple[str, ...]
