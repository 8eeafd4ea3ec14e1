"""The cache registry: limits, eviction order per policy, release and statistics."""

from __future__ import annotations

import pytest

from pyshade.gpu.registry import Cache, Registry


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
