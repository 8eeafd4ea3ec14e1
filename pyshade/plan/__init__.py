"""The plan step: everything a frame does, as objects (pure Python, no GL).

See docs/frame-plan.md: ``plan_frame(scene)`` lists the shadow, mirror, main and readback
passes of a frame with its target, programs, resolve, encoding and tiles (``plan_atlas``
for many views in one target); ``features_for(scene, obj, pass)`` decides every pass's
variant; the draw order (:mod:`.draw_order`), back-face culling (:mod:`.culling`), the
lights' views (:mod:`.light_views`) and the output plans (:mod:`.outputs`) live here too.
"""

from .features import SHADOW_FEATURES, features_for, surface_features
from .light_views import light_view_projection, point_light_faces, scene_bounds
from .outputs import OutputPlan, PlanKey
from .passes import (
    PASS_KINDS,
    Draw,
    MainPass,
    MirrorPass,
    Pass,
    PassKind,
    ReadbackPass,
    ShadowPass,
    reflection_matrix,
)
from .plan import FramePlan, mirror_pass, plan_atlas, plan_frame, shadow_passes

__all__ = [
    "PASS_KINDS",
    "SHADOW_FEATURES",
    "Draw",
    "FramePlan",
    "MainPass",
    "MirrorPass",
    "OutputPlan",
    "Pass",
    "PassKind",
    "PlanKey",
    "ReadbackPass",
    "ShadowPass",
    "features_for",
    "light_view_projection",
    "mirror_pass",
    "plan_atlas",
    "plan_frame",
    "point_light_faces",
    "reflection_matrix",
    "scene_bounds",
    "shadow_passes",
    "surface_features",
]
