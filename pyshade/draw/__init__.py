"""The GPU side of the frame plan: one small drawer per pass kind.

``execute_plan(renderer, plan, ...)`` runs a pyshade.frame.FramePlan on a Renderer's
context: shadow maps (pyshade.draw.shadow), the mirror's reflection (pyshade.draw.mirror),
then the main pass (pyshade.draw.surfaces, per object pyshade.draw.objects, blended
objects pyshade.draw.blend); ``Renderer.explain`` reports the plan's variants
(pyshade.draw.explain). The renderer keeps the resources; these only draw.
"""

from .execute import execute_plan

__all__ = ["execute_plan"]
