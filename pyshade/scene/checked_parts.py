"""Parts already held to their rules: a scene's lights and objects checked once each.

The renderer hands :data:`RENDERED_PARTS` to ``validate(scene, parts=...)``. A dataset
renders one scene from hundreds of cameras, and ``render`` in a loop checks
``scene.seen_by(camera)`` every time: the same frozen Light and SceneObject values each
time, only the camera new. A part's checks depend on nothing but the part, the scene's
name (``source``) and its key path (``prefix``), so their passing is remembered per part
*identity*, for that (source, prefix): a part built anew (in code, by ``replace``, by a
scene file) is a new object and is checked; a part that failed is not remembered, so it
fails again. The entry goes when the part does (a weak reference), so a recycled ``id``
never finds an older part's entry.
"""

from __future__ import annotations

import weakref
from collections.abc import Callable
from functools import partial
from typing import TypeVar

Part = TypeVar("Part")
Passed = dict[int, tuple["weakref.ref[object]", set[tuple[str, str]]]]


class CheckedParts:
    """Which parts passed under which (source, prefix): pyshade.scene.model.validate's
    PartChecks. ``passed`` maps id(part) to a weak reference to the part and its pairs."""

    def __init__(self) -> None:
        self.passed: Passed = {}

    def check_once(self, check: Callable[[Part, str, str], None], part: Part, source: str,
                   prefix: str) -> None:
        """``check(part, source, prefix)``, unless this very part already passed it under
        this source and prefix."""
        passed, key = self.passed, id(part)
        entry = passed.get(key)
        if entry is not None and entry[0]() is part and (source, prefix) in entry[1]:
            return
        check(part, source, prefix)
        if entry is None or entry[0]() is not part:
            try:
                # partial holds _forget itself: a lambda would look the name up in the
                # module's globals, which interpreter shutdown has already set to None
                # when the last parts die ("'NoneType' object is not callable").
                reference: weakref.ref[object] = weakref.ref(
                    part, partial(_forget, passed, key))  # type: ignore[arg-type]
            except TypeError:  # not weakly referable (a subclass with __slots__): not kept
                return
            entry = (reference, set())
            passed[key] = entry
        entry[1].add((source, prefix))

    def forget(self) -> None:
        """Drop every entry (the next check of each part runs again)."""
        self.passed.clear()


def _forget(passed: Passed, key: int, _dead: object = None) -> None:
    entry = passed.get(key)
    if entry is not None and entry[0]() is None:
        del passed[key]


# The memo of this process's renderers (Renderer.check and the views' checks).
RENDERED_PARTS = CheckedParts()
