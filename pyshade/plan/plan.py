"""The frame plan: everything one frame does, decided once, without GL.

``plan_frame(scene)`` gives the passes in the order they run: the shadow maps (one per
shadow-casting light, drawn once per frame and read by the mirror pass and the main pass
alike), the planar mirror's reflection, the main pass (or, for an atlas of views, one main
pass per tile), the readback. The plan also says what it is drawn into (the target's
size, format, MSAA samples and planes), whether each draw uses its specialised program or
the uber program, whether MSAA is resolved and colour encoded to sRGB on the GPU, and
which planes and tiles are read back. The GPU renderer executes the plan
(pyshade.render.executor), ``Renderer.explain`` reports it and the NumPy twin rasterises
it.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, fields
from typing import Literal

import numpy as np

from ..errors import RenderError
from ..scene import Scene, SceneObject
from ..variant.source import ShaderFeatures
from .culling import back_faces_hidden
from .draw_order import draw_order
from .features import SHADOW_FEATURES, features_for
from .light_views import bounding_sphere, light_view_projection, point_light_faces, scene_bounds
from .outputs import OutputPlan, PlanKey
from .passes import (
    Draw,
    MainPass,
    MirrorPass,
    Pass,
    ReadbackPass,
    ShadowPass,
    reflection_matrix,
)
from .render_origin import relative_origin

_DTYPE_NAMES = {"uint8": "RGBA8", "float16": "RGBA16F", "float32": "RGBA32F"}


@dataclass(frozen=True, eq=False)
class FramePlan:
    """The passes of one frame of ``scene`` (as ``prepared()``): the main pass (an
    atlas's first tile), and an atlas's other tiles in ``more_views``."""

    scene: Scene
    shadows: tuple[ShadowPass, ...]
    mirror: MirrorPass | None
    main: MainPass
    readback: ReadbackPass
    more_views: tuple[MainPass, ...] = ()

    @property
    def views(self) -> tuple[MainPass, ...]:
        """Every main pass: one, or one per tile of an atlas."""
        return (self.main, *self.more_views)

    @property
    def target(self) -> PlanKey:
        """What the main passes draw into and the readback reads."""
        return self.readback.target

    @property
    def passes(self) -> tuple[Pass, ...]:
        """Every pass in the order it runs."""
        mirror: tuple[Pass, ...] = () if self.mirror is None else (self.mirror,)
        return (*self.shadows, *mirror, *self.views, self.readback)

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
        for view in self.views:
            tile = "" if len(self.views) == 1 else f" (tile at {view.corner[0]}, " \
                f"{view.corner[1]})"
            lines.append(f"main{tile}: {_names(view.draws, view.scene)}")
        lines.append("readback: " + ", ".join(self.readback.planes())
                     + self.readback.details())
        return lines

    def target_line(self) -> str:
        """The target and programs in words: size, format, samples, uber or specialised."""
        key = self.target
        planes = f" + {', '.join(key.data)}" if key.data else ""
        samples = f", {key.samples} samples resolved" if key.samples else ""
        programs = "the uber program" if any(d.uber_program for v in self.views
                                             for d in v.draws) else "specialised programs"
        return (f"target: {key.width} x {key.height} {_DTYPE_NAMES[key.dtype]}{planes}"
                f"{samples}, drawn with {programs}")


def _names(draws: tuple[Draw, ...], scene: Scene) -> str:
    return ", ".join(scene.objects[d.index].name for d in draws) or "nothing"


def plan_frame(scene: Scene, *, surface: bool = False, outputs: tuple[str, ...] = (),
               readback: OutputPlan | None = None, cull_hidden_back_faces: bool = True,
               size: tuple[int, int] | None = None, dtype: str = "uint8", samples: int = 0,
               uber: bool = False, encoding: Literal["linear", "srgb"] = "linear",
               again: FramePlan | None = None) -> FramePlan:
    """The passes that draw ``scene`` (checked and prepared) at ``size`` (default: the
    camera's): ``surface`` / ``outputs`` as the main pass writes them, ``readback`` the
    output plan read back (None: colour and ``outputs``, with ``surface`` the raw surface
    planes); back faces are culled where hidden (pyshade.plan.culling) unless
    ``cull_hidden_back_faces`` is False. The target is ``dtype`` colour with ``samples``
    MSAA samples (resolved before readback); ``uber`` draws every object with the uber
    program; ``encoding`` "srgb" with ``dtype`` "uint8" draws into a float32 target and
    reads 8-bit sRGB colour encoded on the GPU (a float ``dtype`` stays linear).
    ``again``: the plan of the same scene seen by another camera (every field but the
    cameras the same objects): its camera-independent parts, the shadow passes and each
    object's features (when drawn with the same outputs), are taken over instead of
    decided again, and its draws as they are when the new camera culls alike."""
    size = size or scene.camera.size
    same = again is not None and same_but_cameras(again.scene, scene)
    if readback is None:
        readback = OutputPlan.of({"color", *outputs}, surface=surface)
    _check_samples(readback, samples)
    # Features follow the output layout: a plan drawn with other outputs lends none.
    alike = same and again is not None and again.main.surface == surface \
        and again.main.outputs == outputs
    draws = _same_draws(scene, again.main, uber, cull_hidden_back_faces) \
        if alike and again else None
    encode_srgb = encoding == "srgb" and dtype == "uint8"
    target = PlanKey(size[0], size[1], "float32" if encode_srgb else dtype, samples,
                     readback.attachments)
    read = ReadbackPass(readback, target, encode_srgb, ((0, 0),), size, encoding)
    if draws is not None:
        main = MainPass(scene, draws, surface, outputs, (0, 0), size)
        if again is not None and again.mirror is None and not again.more_views \
                and again.readback == read:
            # Only the camera differs, and it draws alike: the last plan's shadows and
            # readback, and no mirror (the objects are the same ones), as decided then.
            return FramePlan(scene, again.shadows, None, main, again.readback)
    else:
        known = {id(d.obj): d.features for d in again.main.draws} if alike and again else {}
        main = _main_pass(scene, surface, outputs, uber, cull_hidden_back_faces, (0, 0), size,
                          known)
    shadows = again.shadows if same and again else shadow_passes(scene)
    return FramePlan(scene, shadows, mirror_pass(scene, uber), main, read)


def same_but_cameras(a: Scene, b: Scene) -> bool:
    """Whether ``a`` and ``b`` hold the very same objects in every field but their
    cameras (``b`` is ``a`` seen by another camera: what a plan decided without the camera
    holds for both)."""
    held, other = vars(a), vars(b)  # asked once per view: no getattr per field
    for name in _BUT_CAMERAS:
        if held[name] is not other[name]:
            return False
    return True


# Scene's fields less the cameras, listed once (dataclasses.fields builds its tuple anew on
# every call, and this is asked once per view).
_BUT_CAMERAS = tuple(f.name for f in fields(Scene) if f.name not in ("camera", "cameras"))


def plan_atlas(views: Sequence[Scene], sizes: Sequence[tuple[int, int]], *,
               outputs: OutputPlan, dtype: str = "uint8", samples: int = 0,
               uber: bool = False, cull_hidden_back_faces: bool = True) -> FramePlan:
    """Views of one scene (each ``seen_by`` its camera, checked and prepared) of one size
    (``sizes``: each view's), drawn into the tiles of one target (columns x rows, row 0
    at the bottom as GL counts) and read back together, each tile cut out. The shadow
    maps do not depend on the camera: drawn once for all. A scene with a planar mirror
    cannot be an atlas (its reflection is looked up by window position)."""
    first = views[0]
    if first.mirror_index() is not None:
        raise RenderError("a scene with a planar mirror cannot be drawn into an atlas "
                          "(its reflection is looked up by window position); use atlas=0")
    if len(set(sizes)) > 1:
        raise RenderError("an atlas holds views of one size; give size= or cameras of one "
                          "size")
    size = sizes[0]
    _check_samples(outputs, samples)
    columns = int(np.ceil(np.sqrt(len(views))))
    rows = -(-len(views) // columns)
    width, height = size
    corners = tuple((width * (i % columns), height * (i // columns))
                    for i in range(len(views)))
    mains = tuple(_main_pass(view, False, outputs.data, uber, cull_hidden_back_faces, corner,
                             size) for view, corner in zip(views, corners, strict=True))
    target = PlanKey(width * columns, height * rows, dtype, samples, outputs.attachments)
    return FramePlan(first, shadow_passes(first), None, mains[0],
                     ReadbackPass(outputs, target, False, corners, size), mains[1:])


def _check_samples(readback: OutputPlan, samples: int) -> None:
    if readback.attachments and samples:
        raise RenderError("depth, normal, position, mask and uv are per-sample values "
                          "that cannot be resolved; render them with samples=0")


def _main_pass(scene: Scene, surface: bool, outputs: tuple[str, ...], uber: bool,
               cull: bool, corner: tuple[int, int], size: tuple[int, int],
               known: dict[int, ShaderFeatures] | None = None) -> MainPass:
    """The main pass; ``known``: features already decided for these objects, by id."""
    program = _uber_program(surface, outputs) if uber else None
    known = known or {}

    def features(obj: SceneObject) -> ShaderFeatures:
        decided = known.get(id(obj))
        return decided if decided is not None else features_for(
            scene, obj, "main", surface_outputs=surface, outputs=outputs)

    draws = _draws(scene, features, cull, program)
    return MainPass(scene, draws, surface, outputs, corner, size)


def _same_draws(scene: Scene, again: MainPass, uber: bool, cull: bool
                ) -> tuple[Draw, ...] | None:
    """``again``'s draws (of the same objects and output layout), when seen from
    ``scene``'s camera they are drawn alike: the same programs, no blended object (their
    order follows the eye), every back-face decision the same. Then the view's plan keeps
    them (Draw holds no camera) instead of building each again; None otherwise."""
    program = _uber_program(again.surface, again.outputs) if uber else None
    camera = scene.camera
    for draw in again.draws:
        if draw.blended or draw.uber_program != program:
            return None
        if (cull and back_faces_hidden(draw.obj, camera)) != draw.cull_back_faces:
            return None
    return again.draws


def _uber_program(surface: bool, outputs: tuple[str, ...]) -> ShaderFeatures:
    """The one program that holds every feature behind uniforms, for this output layout."""
    uber = ShaderFeatures.uber_program(surface)
    return uber.with_outputs(outputs) if outputs else uber


def _draws(scene: Scene, features: Callable[[SceneObject], ShaderFeatures], cull: bool,
           uber_program: ShaderFeatures | None = None) -> tuple[Draw, ...]:
    """Every object of a pass's scene in draw order (pyshade.plan.draw_order), with its
    ``features``; ``cull``: back faces may be culled where hidden (pyshade.plan.culling);
    ``uber_program``: the program every draw is switched on instead of its own."""
    camera = scene.camera
    return tuple(Draw(index, obj, features(obj), cull and back_faces_hidden(obj, camera),
                      uber_program)
                 for index, obj in ((i, scene.objects[i]) for i in draw_order(scene)))


def mirror_pass(scene: Scene, uber: bool = False) -> MirrorPass | None:
    """The reflection of the scene's planar mirror, or None without one."""
    index = scene.mirror_index()
    if index is None:
        return None
    mirrored, plane = scene.mirrored()
    # Clipped at the mirror's plane, no back faces culled (the reflection turns them).
    draws = _draws(mirrored, lambda obj: features_for(mirrored, obj, "mirror"), False,
                   _uber_program(False, ()) if uber else None)
    return MirrorPass(mirrored, plane, reflection_matrix(plane), index, draws)


def shadow_passes(scene: Scene) -> tuple[ShadowPass, ...]:
    """One pass per shadow-casting light, every object a caster (in scene order)."""
    casting = [(j, light) for j, light in enumerate(scene.directed_lights())
               if light.casts_shadows]
    if not casting or not scene.objects:
        return ()  # nothing casts, nothing is shadowed: an empty scene has no bounds to fit
    bounds = scene_bounds(scene)
    origin = relative_origin(*bounding_sphere(bounds))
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
                                     (near, far), draws, origin=origin))
        else:
            lookup = light_view_projection(light, bounds)
            passes.append(ShadowPass(k, j, light, (size, size), size, ((lookup, (0, 0)),),
                                     lookup, (0.0, 0.0), draws, origin=origin))
    return tuple(passes)
