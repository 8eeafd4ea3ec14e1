"""The cache registry: limits, eviction order per policy, release and statistics; and the
renderer's registry: every GL object in a named cache, counted, measured and released
through it."""

from __future__ import annotations

from dataclasses import replace

import moderngl
import numpy as np
import pytest

from pyshade.compare import glsl_eval
from pyshade.gpu.plan_target import plan_target_bytes
from pyshade.gpu.registry import Cache, Registry
from pyshade.plan.outputs import PlanKey
from pyshade.render import Renderer
from pyshade.scene import load_scene

from ..conftest import SCENES


class _Object:
    """A stand-in GL object that records its release."""

    def __init__(self, name: str, released: list[str]) -> None:
        self.name, self._released = name, released

    def release(self) -> None:
        self._released.append(self.name)


def _cache(policy: str = "lru", limit: int | None = 2,
           released: list[str] | None = None) -> tuple[Cache[str, _Object], list[str]]:
    released = [] if released is None else released
    cache: Cache[str, _Object] = Cache("things", _Object.release, policy=policy,  # type: ignore[arg-type]
                                       limit=limit, objects=lambda _: 2,
                                       nbytes=lambda key, _: 10 * len(key), memory="buffers")
    return cache, released


def test_lru_evicts_the_least_recently_used_and_releases_it() -> None:
    cache, released = _cache("lru")
    cache.add("a", _Object("a", released))
    cache.add("b", _Object("b", released))
    assert cache.use("a") is not None  # a is now the most recent
    cache.add("c", _Object("c", released))
    assert list(cache) == ["a", "c"] and released == ["b"]
    stats = cache.stats()
    assert (stats.hits, stats.misses, stats.evictions, stats.entries) == (1, 0, 1, 2)
    assert (stats.objects, stats.bytes) == (4, 20)


def test_fifo_evicts_in_arrival_order_whatever_was_used() -> None:
    cache, released = _cache("fifo")
    cache.add("a", _Object("a", released))
    cache.add("b", _Object("b", released))
    cache.use("a")
    cache.add("c", _Object("c", released))
    assert list(cache) == ["b", "c"] and released == ["a"]


def test_keep_has_no_limit_and_limits_are_checked() -> None:
    cache, released = _cache("keep", limit=None)
    for name in "abcdefgh":
        cache.add(name, _Object(name, released))
    assert len(cache) == 8 and not released
    with pytest.raises(ValueError, match="takes no limit"):
        cache.limit = 3
    with pytest.raises(ValueError, match="needs a limit"):
        Cache("x", _Object.release, policy="lru")
    with pytest.raises(ValueError, match="policy must be one of lru, fifo, keep"):
        Cache("x", _Object.release, policy="random", limit=2)  # type: ignore[arg-type]
    lru, _ = _cache("lru")
    with pytest.raises(ValueError, match="at least 1"):
        lru.limit = 0


def test_a_lower_limit_evicts_at_the_next_add() -> None:
    cache, released = _cache("lru", limit=4)
    for name in "abcd":
        cache.add(name, _Object(name, released))
    cache.limit = 2
    assert len(cache) == 4 and not released  # nothing released behind a draw
    cache.add("e", _Object("e", released))
    assert list(cache) == ["d", "e"] and released == ["a", "b", "c"]
    assert cache.stats().evictions == 3


def test_use_or_add_counts_misses_then_hits_and_replacing_releases_the_old() -> None:
    cache, released = _cache("lru")
    made = cache.use_or_add("a", lambda: _Object("a", released))
    assert cache.use_or_add("a", lambda: _Object("other", released)) is made
    assert (cache.hits, cache.misses) == (1, 1)
    assert cache.stats().hit_rate == 0.5
    cache.add("a", _Object("a2", released))
    assert released == ["a"] and cache["a"].name == "a2"
    # Reading the mapping is no use: neither counted nor reordered.
    assert "a" in cache and cache.get("zz") is None and (cache.hits, cache.misses) == (1, 1)


def test_take_hands_over_discard_and_clear_release() -> None:
    cache, released = _cache("keep", limit=None)
    for name in "abc":
        cache.add(name, _Object(name, released))
    taken = cache.take("a")
    assert taken is not None and taken.name == "a" and "a" not in cache and not released
    cache.discard("b")
    cache.discard("missing")
    assert released == ["b"]
    cache.clear()
    assert released == ["b", "c"] and len(cache) == 0


def test_registry_iterates_every_cache() -> None:
    released: list[str] = []
    registry = Registry()
    first, _ = _cache("lru", released=released)
    second: Cache[str, _Object] = Cache("others", _Object.release, policy="keep")
    registry.add(first)
    registry.add(second)
    with pytest.raises(ValueError, match="registered already"):
        registry.add(_cache()[0])
    first.add("ab", _Object("ab", released))
    second.add("c", _Object("c", released))
    assert registry.live_objects() == 2 + 1
    assert registry.memory() == {"buffers": 20}  # "others" does not measure its bytes
    assert set(registry.stats()) == {"things", "others"}
    assert registry.ensure("things", lambda: _cache()[0]) is first
    with pytest.raises(KeyError, match="caches are things, others"):
        registry["nothing"]
    registry.release(memory="buffers")  # only the caches measured as buffers
    assert released == ["ab"] and len(second) == 1
    registry.release()
    assert sorted(released) == ["ab", "c"] and registry.live_objects() == 0


CACHES = {"programs", "meshes", "targets", "lent_targets", "textures", "environment_cubes",
          "blank_texture", "uniform_blocks", "shadow_maps", "mirror_targets", "encode_passes"}


def test_every_gl_object_is_in_a_registry_cache(renderer: Renderer) -> None:
    scene = load_scene(SCENES / "mirror.toml").with_size((40, 30))
    renderer.render(scene)
    stats = renderer.cache_stats()
    assert CACHES <= set(stats)
    assert sum(s.objects for s in stats.values()) == renderer.live_objects()
    assert stats["programs"].entries == len(renderer.programs.cache) > 0
    assert stats["mirror_targets"].entries >= 1 and stats["mirror_targets"].policy == "fifo"
    memory = renderer.gpu_memory()
    assert memory["render_targets"] == sum(s.bytes or 0 for name, s in stats.items()
                                           if renderer.caches[name].memory == "render_targets")
    assert memory["buffers"] >= stats["meshes"].bytes > 0  # type: ignore[operator]


def test_a_rerender_hits_every_cache_it_uses(renderer: Renderer) -> None:
    scene = load_scene(SCENES / "textured.toml").with_size((40, 30))
    renderer.render(scene)
    # Another background: the main pass is recorded again (a render of the very same
    # scene, or of it seen by another camera, replays the last recording instead and asks
    # no cache), from the programs, meshes and textures the first render made.
    other = replace(scene, background=(0.2, 0.1, 0.0, 1.0))
    before = renderer.cache_stats()
    renderer.render(other)
    after = renderer.cache_stats()
    for name in ("programs", "meshes", "targets", "textures"):
        assert after[name].misses == before[name].misses, name
        assert after[name].hits > before[name].hits, name
        assert after[name].evictions == before[name].evictions, name
    assert after["programs"].hit_rate > 0
    renderer.render(other)
    again = renderer.cache_stats()
    for name in ("programs", "meshes", "textures"):
        assert again[name].misses == after[name].misses, name


def test_limits_evict_and_count(renderer: Renderer) -> None:
    scene = load_scene(SCENES / "spot.toml")
    limit = renderer.max_targets
    evictions = renderer.cache_stats()["targets"].evictions
    try:
        renderer.max_targets = 2
        for width in (20, 21, 22, 23):
            renderer.render(scene.with_size((width, 16)))
        stats = renderer.cache_stats()["targets"]
        assert stats.entries <= 2 and stats.evictions >= evictions + 2
        assert PlanKey(23, 16, "uint8", 0, ()) in renderer.targets.cache
        assert PlanKey(20, 16, "uint8", 0, ()) not in renderer.targets.cache
    finally:
        renderer.max_targets = limit
    with pytest.raises(ValueError, match="at least 1"):
        renderer.max_meshes = 0


def test_glsl_eval_programs_are_counted_and_released_with_their_renderer(
        backend: str, monkeypatch: pytest.MonkeyPatch) -> None:
    own = Renderer(backend)  # on the shared context, with a registry of its own
    monkeypatch.setattr(glsl_eval, "get_renderer", lambda _=None: own)
    values = glsl_eval.run_glsl_function("lighting/lambert.glsl", "lambert", "float",
                                         {"s": ("vec3", [[0.0, 1, 0]]),
                                          "m": ("vec3", [[0.0, 2, 0]])}, backend=backend)
    np.testing.assert_array_equal(values, [1.0])
    programs = own.caches["glsl_eval_programs"]
    assert len(programs) == 1 and own.live_objects() == 1  # the temporaries are gone
    glsl_eval.run_glsl_function("lighting/lambert.glsl", "lambert", "float",
                                {"s": ("vec3", [[0.0, 1, 0]]), "m": ("vec3", [[1.0, 0, 0]])},
                                backend=backend)
    assert (programs.hits, programs.misses) == (1, 1)
    program = programs[next(iter(programs))]
    own.release()
    assert own.live_objects() == 0 and len(programs) == 0
    assert isinstance(program.mglo, moderngl.InvalidObject)  # released, not just dropped


def test_lent_targets_count_until_given_back(renderer: Renderer) -> None:
    scene = load_scene(SCENES / "spot.toml").with_size((30, 20))
    held, memory = renderer.live_objects(), renderer.gpu_memory()["render_targets"]
    key = PlanKey(30, 20, "uint8", 0, ("depth",))
    with renderer.current():  # the registry's caches expect the context current
        target = renderer.targets.lend(key)
    assert renderer.live_objects() == held + target.objects
    assert renderer.gpu_memory()["render_targets"] == memory + plan_target_bytes(key)
    with renderer.current():
        renderer.targets.give_back(target)
    assert renderer.live_objects() == held
    assert isinstance(target.framebuffer.mglo, moderngl.InvalidObject)
    # A pipelined iter_views holds two targets while it runs, and gpu_memory says so.
    single = renderer.gpu_memory(scene)["render_targets"]
    assert renderer.gpu_memory(scene, pipelined=True)["render_targets"] == 2 * single
    cameras = [replace(scene.camera, name=f"c{i}") for i in range(3)]
    views = renderer.iter_views(scene, cameras, pipelined=True)
    next(views)
    assert len(renderer.targets.lent) == 2
    views.close()  # type: ignore[attr-defined]
    assert len(renderer.targets.lent) == 0


def test_a_borrowed_target_is_the_cached_one_and_goes_back(renderer: Renderer) -> None:
    key = PlanKey(30, 20, "uint8", 0, ("depth",))
    with renderer.current():
        cached = renderer.targets.get(key)
        held = renderer.live_objects()
        borrowed = renderer.targets.borrow(key)
        assert borrowed is cached and key not in renderer.targets.cache
        assert renderer.live_objects() == held  # nothing made, nothing released
        renderer.targets.give_back(borrowed)
        assert renderer.targets.cache[key] is cached and len(renderer.targets.lent) == 0
        # A render meanwhile made a target for the key: the borrowed one is released.
        borrowed = renderer.targets.borrow(key)
        made = renderer.targets.get(key)
        assert made is not borrowed
        renderer.targets.give_back(borrowed)
        assert renderer.targets.cache[key] is made
    assert isinstance(borrowed.framebuffer.mglo, moderngl.InvalidObject)
    assert renderer.live_objects() == held
    # One view at a time, iter_views borrows the renderer's own target while it runs.
    scene = load_scene(SCENES / "spot.toml").with_size((30, 20))
    cameras = [replace(scene.camera, name=f"c{i}") for i in range(3)]
    renderer.render(scene)
    own = renderer.targets.cache[PlanKey(30, 20, "uint8", 0, ())]
    views = renderer.iter_views(scene, cameras, pipelined=False)
    next(views)
    assert list(renderer.targets.lent.values()) == [own]
    views.close()  # type: ignore[attr-defined]
    assert len(renderer.targets.lent) == 0
    assert renderer.targets.cache[PlanKey(30, 20, "uint8", 0, ())] is own


def test_forget_images_releases_the_texture_caches_only(renderer: Renderer) -> None:
    scene = load_scene(SCENES / "reflections.toml").with_size((32, 24))
    renderer.render(scene)
    before = renderer.cache_stats()
    assert before["environment_cubes"].entries >= 1
    renderer.forget_images()
    after = renderer.cache_stats()
    for name, stats in after.items():
        if renderer.caches[name].memory == "textures":
            assert stats.entries == 0, name
        else:
            assert stats.entries == before[name].entries, name
