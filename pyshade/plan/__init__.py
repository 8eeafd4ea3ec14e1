"""The frame plan: passes as objects with their draw lists (pure Python, no GL).

See docs/frame-plan.md: ``plan_frame(scene)`` lists the shadow, mirror, main and readback
passes of a frame; ``features_for(scene, obj, pass)`` decides every pass's variant.
"""

from .features import SHADOW_FEATURES, features_for, surface_features
from .light_views import light_view_projection, point_light_faces, scene_bounds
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
from .plan import FramePlan, mirror_pass, plan_frame, shadow_passes

__all__ = [
    "PASS_KINDS",
    "SHADOW_FEATURES",
    "Draw",
    "FramePlan",
    "MainPass",
    "MirrorPass",
    "Pass",
    "PassKind",
    "ReadbackPass",
    "ShadowPass",
    "features_for",
    "light_view_projection",
    "mirror_pass",
    "plan_frame",
    "point_light_faces",
    "reflection_matrix",
    "scene_bounds",
    "shadow_passes",
    "surface_features",
]
