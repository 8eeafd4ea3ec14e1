"""Renderer.explain: the variant of every draw of a frame plan, compiled (or found in
the cache) and reported."""

from __future__ import annotations

from ..gpu.programs import Programs
from ..plan import FramePlan
from ..variant.report import VariantReport
from ..variant.source import ShaderFeatures, variant_sources


def explain_plan(programs: Programs, plan: FramePlan) -> list[VariantReport]:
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
    return [_report(programs, name, features) for name, features in drawn]


def _report(programs: Programs, name: str, features: ShaderFeatures) -> VariantReport:
    cached = features in programs.cache
    programs.get(features)
    sources = variant_sources(features)
    return VariantReport(
        object_name=name, features=features, defines=features.defines(),
        program=features.program,
        source_bytes={stage: len(src.text) for stage, src in sources.items()},
        cached=cached, compile_seconds=programs.compile_seconds.get(features, 0.0))
