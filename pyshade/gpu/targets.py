"""Render targets: the output plans' (pyshade.gpu.plan_target.PlanTarget), one per key with the
least recently used evicted, those lent to a caller for as long as it needs them (the
double buffers of pyshade.render.views), and the passes' own: the planar mirror's float image
and the shadow maps.

Every target lives in a registry cache, so ``live_objects``, ``gpu_memory`` and
``release`` see the lent ones too.
"""

from __future__ import annotations

from dataclasses import dataclass

import moderngl

from ..errors import RenderError
from ..plan.outputs import PlanKey
from .plan_target import PlanTarget, plan_target_bytes
from .registry import Cache, Registry


@dataclass(eq=False)
class ShadowTarget:
    """One light's depth map and its framebuffer, with what was last drawn into it."""

    texture: moderngl.Texture
    framebuffer: moderngl.Framebuffer
    # The light and casters of the last draw that finished (None: none did). Kept with
    # the map, so a map released and made again is drawn again.
    holds: object = None

    def release(self) -> None:
        self.framebuffer.release()  # first: it references the texture
        self.texture.release()
MirrorTarget = tuple[moderngl.Texture, moderngl.Renderbuffer, moderngl.Framebuffer]


def _release_target(target: PlanTarget) -> None:
    target.release()


def _release_all(objects: tuple[moderngl.Framebuffer | moderngl.Texture
                                | moderngl.Renderbuffer, ...]) -> None:
    # Framebuffers first: they reference the attachments.
    for item in sorted(objects, key=lambda o: not isinstance(o, moderngl.Framebuffer)):
        item.release()


def shadow_map_cache() -> Cache[tuple[int, tuple[int, int]], ShadowTarget]:
    """Depth maps by (light index, size): one per shadow-casting light of the largest
    scene drawn, a new size replacing a light's old map (24-bit depth, stored in 4
    bytes)."""
    return Cache("shadow_maps", ShadowTarget.release, policy="keep", objects=lambda _: 2,
                 nbytes=lambda key, _: 4 * key[1][0] * key[1][1], memory="render_targets")


def mirror_target_cache() -> Cache[tuple[tuple[int, int], str], MirrorTarget]:
    """The mirror pass's RGBA32F image, its depth and framebuffer, by size (two kept)."""
    return Cache("mirror_targets", _release_all, policy="fifo", limit=2, objects=lambda _: 3,
                 nbytes=lambda key, _: (16 + 4) * key[0][0] * key[0][1],
                 memory="render_targets")


def new_shadow_map(ctx: moderngl.Context, size: tuple[int, int], max_texture: int
                   ) -> ShadowTarget:
    """A depth texture read as a sampler2DShadow (1 where ref <= the stored depth, texels
    unfiltered, not repeated) and its framebuffer."""
    if max(size) > max_texture:
        raise RenderError(f"a {size[0]} x {size[1]} shadow map exceeds this driver's "
                          f"largest texture ({max_texture}); lower "
                          "shadow_map_size (a point light's map is 3 x 2 faces)")
    texture = ctx.depth_texture(size)
    texture.compare_func = "<="
    texture.filter = (moderngl.NEAREST, moderngl.NEAREST)
    texture.repeat_x = texture.repeat_y = False
    return ShadowTarget(texture, ctx.framebuffer(depth_attachment=texture))


def new_mirror_target(ctx: moderngl.Context, size: tuple[int, int]) -> MirrorTarget:
    """The mirror pass's linear RGBA32F image (sampled by the mirror), depth and
    framebuffer."""
    texture = ctx.texture(size, 4, dtype="f4")
    depth = ctx.depth_renderbuffer(size)
    return texture, depth, ctx.framebuffer(color_attachments=[texture], depth_attachment=depth)


class Targets:
    """The registry's ``targets`` (by plan key, least recently used evicted past
    ``limit``) and ``lent_targets`` caches."""

    def __init__(self, ctx: moderngl.Context, caches: Registry, max_side: int, backend: str,
                 limit: int = 4) -> None:
        self.ctx = ctx
        self.max_side = max_side  # the driver's largest renderbuffer and viewport side
        self.backend = backend
        self.cache: Cache[PlanKey, PlanTarget] = caches.add(Cache(
            "targets", _release_target, policy="lru", limit=limit,
            objects=lambda target: target.objects,
            nbytes=lambda key, _: plan_target_bytes(key), memory="render_targets"))
        self.lent: Cache[int, PlanTarget] = caches.add(Cache(
            "lent_targets", _release_target, policy="keep",
            objects=lambda target: target.objects,
            nbytes=lambda _, target: plan_target_bytes(target.key), memory="render_targets"))
        # The lent targets that came from ``cache`` (borrow), to go back there.
        self.borrowed: dict[int, PlanTarget] = {}

    def get(self, key: PlanKey) -> PlanTarget:
        """The renderer's own target for ``key`` (made on first use)."""
        return self.cache.use_or_add(key, lambda: self.create(key))

    def lend(self, key: PlanKey) -> PlanTarget:
        """A target for ``key`` that no render but the borrower's draws into, until it is
        handed back with :meth:`give_back` (or the renderer is released)."""
        target = self.create(key)
        self.lent.add(id(target), target)
        return target

    def borrow(self, key: PlanKey) -> PlanTarget:
        """The renderer's own target for ``key`` (made if it has none), taken out of the
        cache until :meth:`give_back`: a render meanwhile draws into a target of its own,
        not into the view the borrower has drawn and not read yet. Unlike :meth:`lend`,
        nothing is made when the cache holds one."""
        target = self.cache.take(key)
        if target is None:
            target = self.create(key)
        self.lent.add(id(target), target)
        self.borrowed[id(target)] = target
        return target

    def give_back(self, target: PlanTarget) -> None:
        """Release a lent target; a borrowed one goes back to the cache instead, unless a
        render made another for its key meanwhile."""
        if self.borrowed.pop(id(target), None) is target and target.key not in self.cache \
                and self.lent.take(id(target)) is not None:
            self.cache.add(target.key, target)
            return
        self.lent.discard(id(target))

    def create(self, key: PlanKey) -> PlanTarget:
        if not (0 < key.width <= self.max_side and 0 < key.height <= self.max_side):
            raise RenderError(
                f"image size {key.width}x{key.height} is impossible on this GL driver "
                f"({self.backend}: at most {self.max_side} pixels a side); choose a smaller "
                "size")
        return PlanTarget.create(self.ctx, key)


class ShadowMaps:
    """The registry's ``shadow_maps`` cache: one depth map per shadow-casting light."""

    def __init__(self, ctx: moderngl.Context, caches: Registry, max_texture: int) -> None:
        self.ctx = ctx
        self.max_texture = max_texture  # the driver's largest texture side
        self.cache = caches.add(shadow_map_cache())

    def for_light(self, index: int, size: tuple[int, int]) -> ShadowTarget:
        """Shadow-casting light ``index``'s map of ``size`` (made on first use). One map
        per light: a new size replaces the light's old map, so the maps of every size a
        light ever had do not pile up on the GPU."""
        if (index, size) not in self.cache:
            for stale in [key for key in self.cache if key[0] == index]:
                self.cache.discard(stale)
        return self.cache.use_or_add(
            (index, size), lambda: new_shadow_map(self.ctx, size, self.max_texture))

    def forget_contents(self) -> None:
        """Mark every map as holding nothing known (drawn by programs now replaced)."""
        for shadow_map in self.cache.values():
            shadow_map.holds = None


class MirrorTargets:
    """The registry's ``mirror_targets`` cache: the mirror pass's float image by size."""

    def __init__(self, ctx: moderngl.Context, caches: Registry) -> None:
        self.ctx = ctx
        self.cache = caches.add(mirror_target_cache())

    def get(self, size: tuple[int, int]) -> tuple[moderngl.Texture, moderngl.Framebuffer]:
        """The float colour texture the mirror samples and its framebuffer, for ``size``."""
        texture, _, framebuffer = self.cache.use_or_add(
            (size, "mirror"), lambda: new_mirror_target(self.ctx, size))
        return texture, framebuffer
