"""The frame plan: every pass of one frame and its draw list, decided once, without GL.

``plan_frame(scene)`` gives the passes in the order they run: the shadow maps (one per
shadow-casting light, drawn once per frame and read by the mirror pass and the main pass
alike), the planar mirror's reflection, the main pass, the readback. The GPU renderer
executes the plan, ``Renderer.explain`` reports it and the NumPy twin rasterises it.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..scene import Scene, SceneObject
from ..variant.source import ShaderFeatures
from .culling import back_faces_hidden
from .draw_order import draw_order
from .features import SHADOW_FEATURES, features_for
from .light_views import light_view_projection, point_light_faces, scene_bounds
from .outputs import OutputPlan
from .passes import (
    Draw,
    MainPass,
    MirrorPass,
    Pass,
    ReadbackPass,
    ShadowPass,
    reflection_matrix,
)


@dataclass(frozen=True, eq=False)
class FramePlan:
    """The passes of one frame of ``scene`` (as ``prepared()``)."""

    scene: Scene
    shadows: tuple[ShadowPass, ...]
    mirror: MirrorPass | None
    main: MainPass
    readback: ReadbackPass

    @property
    def passes(self) -> tuple[Pass, ...]:
        """Every pass in the order it runs."""
        mirror: tuple[Pass, ...] = () if self.mirror is None else (self.mirror,)
        return (*self.shadows, *mirror, self.main, self.readback)

    def describe(self) -> list[str]:
        """One line per pass: its kind, what it draws and into what."""
        lines = []
        for shadow in self.shadows:
            lines.append(f"shadow: light {shadow.light_index} ({shadow.light.type}) into a "
                         f"{shadow.map_size[0]} x {shadow.map_size[1]} depth map, "
                         f"{len(shadow.draws)} casters")
        if self.mirror is not None:
            lines.append(f"mirror: {_names(self.mirror.draws, self.mirror.scene)} reflected "
                         f"in {self.scene.objects[self.mirror.mirror_index].name}, clipped "
                         "at its plane")
        lines.append(f"main: {_names(self.main.draws, self.main.scene)}")
        lines.append("readback: " + ", ".join(self.readback.planes()))
        return lines


def _names(draws: tuple[Draw, ...], scene: Scene) -> str:
    return ", ".join(scene.objects[d.index].name for d in draws) or "nothing"


def plan_frame(scene: Scene, *, surface: bool = False, outputs: tuple[str, ...] = (),
               readback: OutputPlan | None = None,
               cull_hidden_back_faces: bool = True) -> FramePlan:
    """The passes that draw ``scene`` (checked and prepared): ``surface`` / ``outputs``
    as the main pass writes them, ``readback`` the output plan read back (None: colour
    and ``outputs``, with ``surface`` the raw surface planes); back faces are culled where hidden
    (pyshade.plan.culling) unless ``cull_hidden_back_faces`` is False."""
    draws = _draws(scene, lambda obj: features_for(scene, obj, "main", surface_outputs=surface,
                                                   outputs=outputs), cull_hidden_back_faces)
    main = MainPass(scene, draws, surface, outputs)
    if readback is None:
        readback = OutputPlan.of({"color", *outputs}, surface=surface)
    return FramePlan(scene, shadow_passes(scene), mirror_pass(scene), main,
                     ReadbackPass(readback))


def _draws(scene: Scene, features: Callable[[SceneObject], ShaderFeatures], cull: bool
           ) -> tuple[Draw, ...]:
    """Every object of a pass's scene in draw order (pyshade.plan.draw_order), with its
    ``features``; ``cull``: back faces may be culled where hidden (pyshade.plan.culling)."""
    camera = scene.camera
    return tuple(Draw(index, obj, features(obj), cull and back_faces_hidden(obj, camera))
                 for index, obj in ((i, scene.objects[i]) for i in draw_order(scene)))


def mirror_pass(scene: Scene) -> MirrorPass | None:
    """The reflection of the scene's planar mirror, or None without one."""
    index = scene.mirror_index()
    if index is None:
        return None
    mirrored, plane = scene.mirrored()
    # Clipped at the mirror's plane, no back faces culled (the reflection turns them).
    draws = _draws(mirrored, lambda obj: features_for(mirrored, obj, "mirror"), False)
    return MirrorPass(mirrored, plane, reflection_matrix(plane), index, draws)


def shadow_passes(scene: Scene) -> tuple[ShadowPass, ...]:
    """One pass per shadow-casting light, every object a caster (in scene order)."""
    casting = [(j, light) for j, light in enumerate(scene.directed_lights())
               if light.casts_shadows]
    if not casting or not scene.objects:
        return ()  # nothing casts, nothing is shadowed: an empty scene has no bounds to fit
    bounds = scene_bounds(scene)
    draws = tuple(Draw(i, obj, SHADOW_FEATURES) for i, obj in enumerate(scene.objects))
    passes = []
    for k, (j, light) in enumerate(casting):
        size = light.shadow_map_size
        if light.type == "point":
            faces, near, far = point_light_faces(light, bounds)
            views = tuple((matrix, (size * (f % 3), size * (f // 3)))
                          for f, matrix in enumerate(faces))
            # The main pass takes points to light space: their offset from the light.
            lookup = np.eye(4)
            lookup[:3, 3] = -np.asarray(light.position, np.float64)
            passes.append(ShadowPass(k, j, light, (3 * size, 2 * size), size, views, lookup,
                                     (near, far), draws))
        else:
            lookup = light_view_projection(light, bounds)
            passes.append(ShadowPass(k, j, light, (size, size), size, ((lookup, (0, 0)),),
                                     lookup, (0.0, 0.0), draws))
    return tuple(passes)
