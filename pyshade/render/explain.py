"""Renderer.explain: the variant of every draw of a frame plan, compiled (or found in
the cache) and reported."""

from __future__ import annotations

from typing import TYPE_CHECKING

from ..plan import FramePlan
from ..variant.report import VariantReport
from ..variant.source import ShaderFeatures, variant_sources

if TYPE_CHECKING:
    from .renderer import Renderer


def explain_plan(renderer: Renderer, plan: FramePlan) -> list[VariantReport]:
    """One report per draw of the main pass (in scene order), then per draw of the
    mirror pass ("... (in the mirror)"), then one for the shadow maps (one program draws
    every shadow pass)."""
    drawn = [(draw.obj.name, draw.features)
             for draw in sorted(plan.main.draws, key=lambda d: d.index)]
    if plan.mirror is not None:
        drawn += [(f"{draw.obj.name} (in the mirror)", draw.features)
                  for draw in sorted(plan.mirror.draws, key=lambda d: d.index)]
    if plan.shadows:
        drawn.append(("shadow maps", plan.shadows[0].draws[0].features))
    return [_report(renderer, name, features) for name, features in drawn]


def _report(renderer: Renderer, name: str, features: ShaderFeatures) -> VariantReport:
    cached = features in renderer.programs.cache
    renderer.program(features)
    sources = variant_sources(features)
    return VariantReport(
        object_name=name, features=features, defines=features.defines(),
        program=features.program,
        source_bytes={stage: len(src.text) for stage, src in sources.items()},
        cached=cached, compile_seconds=renderer.programs.compile_seconds.get(features, 0.0))
