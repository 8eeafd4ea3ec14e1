"""Named caches of GPU objects, each with its limit, eviction policy and statistics.

A renderer's long-lived GL objects (programs, mesh buffers, render targets, textures,
shadow maps, ...) each live in one :class:`Cache` of its :class:`Registry`, so counting,
measuring and releasing them is one loop over the registry instead of a list of caches
that has to be kept in step with the code that fills them.

A cache is a read-only mapping (``in``, ``[key]``, ``len``, iteration: none of them
counts as a use); :meth:`Cache.use` is the lookup that counts a hit or a miss and, for
the ``"lru"`` policy, makes the entry the most recently used. :meth:`Cache.add` stores
and then evicts (releasing) the oldest entries while the cache holds more than its limit.
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Callable, Hashable, Iterator, Mapping
from dataclasses import dataclass
from typing import Any, Generic, Literal, TypeVar

K = TypeVar("K", bound=Hashable)
V = TypeVar("V")
C = TypeVar("C", bound="Cache[Any, Any]")

# "lru": a use moves the entry to the back; "fifo": entries leave in the order they came;
# "keep": no limit (one entry per value a frame can need, such as one per variant).
Policy = Literal["lru", "fifo", "keep"]
POLICIES: tuple[str, ...] = ("lru", "fifo", "keep")


@dataclass(frozen=True)
class CacheStats:
    """One cache's counters since it was made (or since :meth:`Cache.reset_stats`).

    ``entries``: values held now; ``objects``: GL objects those hold; ``bytes``: GPU
    bytes they hold where known (None where the cache does not measure them).
    """

    name: str
    policy: str
    limit: int | None
    hits: int
    misses: int
    evictions: int
    entries: int
    objects: int
    bytes: int | None

    @property
    def hit_rate(self) -> float:
        """hits / (hits + misses), 0 before the first lookup."""
        lookups = self.hits + self.misses
        return self.hits / lookups if lookups else 0.0


def _one(_: object) -> int:
    return 1


class Cache(Mapping[K, V], Generic[K, V]):
    """Values by key, released by ``release`` when evicted, discarded or cleared.

    ``objects(value)``: how many GL objects a value holds (for ``live_objects``);
    ``nbytes(key, value)``: its GPU bytes, where known; ``memory``: the
    ``Renderer.gpu_memory`` entry those bytes count under.
    """

    def __init__(self, name: str, release: Callable[[V], None], *, policy: Policy = "lru",
                 limit: int | None = None, objects: Callable[[V], int] = _one,
                 nbytes: Callable[[K, V], int] | None = None,
                 memory: str | None = None, minimum: int = 1,
                 why_minimum: str = "") -> None:
        if policy not in POLICIES:
            raise ValueError(f"cache {name!r}: policy must be one of {', '.join(POLICIES)}, "
                             f"got {policy!r}")
        if (limit is None) != (policy == "keep"):
            raise ValueError(f"cache {name!r}: an {policy!r} cache needs "
                             + ("no limit" if policy == "keep" else "a limit"))
        self.name = name
        self.policy: Policy = policy
        # The fewest entries one draw may need at once: a lower limit would release, while
        # binding, an entry the same draw has just bound.
        self.minimum, self._why_minimum = minimum, why_minimum
        self._limit = limit
        self._release = release
        self._objects = objects
        self._nbytes = nbytes
        self.memory = memory
        self._entries: OrderedDict[K, V] = OrderedDict()
        self.hits = self.misses = self.evictions = 0
        self.releases = 0  # values released so far, for Registry.releases

    # -------------------------------------------------------------- the mapping
    def __getitem__(self, key: K) -> V:
        return self._entries[key]

    def __iter__(self) -> Iterator[K]:
        return iter(self._entries)

    def __reversed__(self) -> Iterator[K]:
        return reversed(self._entries)

    def __len__(self) -> int:
        return len(self._entries)

    def __setitem__(self, key: K, value: V) -> None:
        self.add(key, value)

    # -------------------------------------------------------------- the policy
    @property
    def limit(self) -> int | None:
        """The most entries the cache keeps (None: no limit)."""
        return self._limit

    @limit.setter
    def limit(self, value: int | None) -> None:
        # A lower limit takes effect at the next add: nothing is released behind a draw.
        if self.policy == "keep" and value is not None:
            raise ValueError(f"cache {self.name!r} keeps every entry; it takes no limit")
        if self.policy != "keep" and (value is None or value < self.minimum):
            why = f" ({self._why_minimum})" if self._why_minimum else ""
            raise ValueError(f"cache {self.name!r}: the limit must be at least "
                             f"{self.minimum}{why}, got {value!r}")
        self._limit = value

    def use(self, key: K) -> V | None:
        """The value for ``key`` (a hit; with "lru" now the most recent) or None (a miss)."""
        value = self._entries.get(key)
        if value is None:
            self.misses += 1
            return None
        self.hits += 1
        if self.policy == "lru":
            self._entries.move_to_end(key)
        return value

    def use_or_add(self, key: K, create: Callable[[], V]) -> V:
        """The value for ``key``, made by ``create()`` and added on a miss."""
        value = self.use(key)
        if value is None:
            value = create()
            self.add(key, value)
        return value

    def add(self, key: K, value: V) -> None:
        """Store ``value`` (releasing one it replaces), then evict past the limit, oldest
        first."""
        old = self._entries.pop(key, None)
        if old is not None and old is not value:
            self._let_go(old)
        self._entries[key] = value
        while self._limit is not None and len(self._entries) > self._limit:
            _, evicted = self._entries.popitem(last=False)
            self.evictions += 1
            self._let_go(evicted)

    def take(self, key: K) -> V | None:
        """Remove ``key``'s value without releasing it: the caller owns it now."""
        return self._entries.pop(key, None)

    def discard(self, key: K) -> None:
        """Remove and release ``key``'s value, if held."""
        value = self._entries.pop(key, None)
        if value is not None:
            self._let_go(value)

    def clear(self) -> None:
        """Release every value (the statistics stay)."""
        entries, self._entries = self._entries, OrderedDict()
        for value in entries.values():
            self._let_go(value)

    def _let_go(self, value: V) -> None:
        self.releases += 1
        self._release(value)

    # -------------------------------------------------------------- statistics
    def live_objects(self) -> int:
        return sum(self._objects(value) for value in self._entries.values())

    def nbytes(self) -> int | None:
        if self._nbytes is None:
            return None
        return sum(self._nbytes(key, value) for key, value in self._entries.items())

    def stats(self) -> CacheStats:
        return CacheStats(self.name, self.policy, self._limit, self.hits, self.misses,
                          self.evictions, len(self._entries), self.live_objects(),
                          self.nbytes())

    def reset_stats(self) -> None:
        self.hits = self.misses = self.evictions = 0


class Registry:
    """Every cache of one GL context's owner, by name, in the order they were added."""

    def __init__(self) -> None:
        self._caches: dict[str, Cache[Any, Any]] = {}

    def add(self, cache: C) -> C:
        """Register ``cache`` under its name (names are unique) and return it."""
        if cache.name in self._caches:
            raise ValueError(f"a cache named {cache.name!r} is registered already")
        self._caches[cache.name] = cache
        return cache

    def ensure(self, name: str, make: Callable[[], C]) -> C:
        """The cache named ``name``, registered from ``make()`` on first use (for modules
        that keep GL objects on a renderer they do not define, such as glsl_eval)."""
        cache = self._caches.get(name)
        if cache is None:
            cache = self.add(make())
        return cache  # type: ignore[return-value]

    def __getitem__(self, name: str) -> Cache[Any, Any]:
        try:
            return self._caches[name]
        except KeyError:
            raise KeyError(f"no cache named {name!r}; caches are "
                           f"{', '.join(self._caches)}") from None

    def __iter__(self) -> Iterator[Cache[Any, Any]]:
        return iter(list(self._caches.values()))

    def __contains__(self, name: object) -> bool:
        return name in self._caches

    def names(self) -> tuple[str, ...]:
        return tuple(self._caches)

    def releases(self) -> int:
        """Values every cache has released so far: a recording of GL objects taken from
        them is stale once this changes (pyshade.render.draw.surfaces.RecordedPass)."""
        return sum(cache.releases for cache in self._caches.values())

    def live_objects(self) -> int:
        """GL objects held by every cache."""
        return sum(cache.live_objects() for cache in self)

    def memory(self) -> dict[str, int]:
        """GPU bytes by ``memory`` entry, over the caches that measure theirs."""
        totals: dict[str, int] = {}
        for cache in self:
            held = cache.nbytes()
            if cache.memory is not None and held is not None:
                totals[cache.memory] = totals.get(cache.memory, 0) + held
        return totals

    def stats(self) -> dict[str, CacheStats]:
        return {cache.name: cache.stats() for cache in self}

    def release(self, memory: str | None = None) -> None:
        """Release every cache's values, in the order the caches were added (with
        ``memory``: only those of the caches whose bytes count under that entry)."""
        for cache in self:
            if memory is None or cache.memory == memory:
                cache.clear()


class CacheLimit:
    """A settable attribute of a registry's owner that is one cache's limit:
    ``max_meshes = CacheLimit("meshes")`` reads and sets ``owner.caches["meshes"].limit``."""

    def __init__(self, name: str) -> None:
        self.name = name

    def __get__(self, owner: object, kind: type | None = None) -> int:
        if owner is None:
            raise AttributeError(f"the {self.name} cache's limit is per instance")
        limit = _caches_of(owner)[self.name].limit
        assert limit is not None  # a limited cache's
        return limit

    def __set__(self, owner: object, value: int) -> None:
        _caches_of(owner)[self.name].limit = value


def _caches_of(owner: object) -> Registry:
    caches = getattr(owner, "caches", None)
    if not isinstance(caches, Registry):
        raise TypeError(f"{type(owner).__name__} has no cache registry (.caches)")
    return caches
