"""The arrays a target hands out as frames' planes, taken back once nothing refers to them.

Every frame owns its planes: they are copies of the target's staging arrays, made top row
first. A dataset loop drops frame k - 1 while frame k is read, so each view's copies used
to land in memory freshly mapped from the kernel: at 512 x 512 a view's colour, depth, mask
and normal are 6 MiB, 1,500 pages faulted in (and zeroed) a view, measured at 1.5 to 4.5 ms
of the main thread's time in this machine's VM, more than the copies themselves.

:class:`OutputArrays` keeps the last few arrays of each shape and type it handed out, and
hands one out again only when nothing but it refers to it any more (``sys.getrefcount``):
a frame, a plane taken from it, any view of it (NumPy views hold their base) or any buffer
taken through the buffer protocol (a ``memoryview``, ``torch.from_numpy``, Pillow's
``frombuffer``) keeps its array out of reuse. The caller overwrites the whole array before
handing it out. Small planes (under 64 KiB) are left to the allocator, which reuses them
well, and a target holds at most :data:`MOST_BYTES` of arrays, so one large render leaves
no large buffers behind it.
"""

from __future__ import annotations

import sys

import numpy as np
import numpy.typing as npt

# Arrays kept per shape and type: a frame and the one after it, with one to spare for a
# caller that keeps the last two.
KEPT = 3
SMALLEST = 64 * 1024  # bytes: smaller planes come from the allocator's own free lists
MOST_BYTES = 64 * 1024 * 1024  # bytes of arrays one target keeps


def _free_count() -> int | None:
    """What ``sys.getrefcount`` reports, in :meth:`OutputArrays.take`'s loop, for an array
    that only the pool's list refers to; None where the interpreter has no refcounts."""
    if not hasattr(sys, "getrefcount"):
        return None
    held = [np.empty(1)]
    for array in held:
        return int(sys.getrefcount(array))
    return None


_FREE = _free_count()


class OutputArrays:
    """Arrays by (shape, dtype), handed out again once no one else refers to them."""

    def __init__(self) -> None:
        self.held: dict[tuple[tuple[int, ...], np.dtype[np.generic]],
                        list[npt.NDArray[np.generic]]] = {}
        self.nbytes = 0

    def take(self, shape: tuple[int, ...], dtype: npt.DTypeLike) -> npt.NDArray[np.generic]:
        """An array of ``shape`` and ``dtype`` whose contents the caller overwrites: one
        this pool handed out before and nothing refers to now, or a new one."""
        kind = np.dtype(dtype)
        held = self.held.get((shape, kind))
        if held is not None and _FREE is not None:
            for array in held:
                if sys.getrefcount(array) == _FREE:
                    return array
        made: npt.NDArray[np.generic] = np.empty(shape, kind)
        if made.nbytes >= SMALLEST and self.nbytes + made.nbytes <= MOST_BYTES \
                and (held is None or len(held) < KEPT):
            self.held.setdefault((shape, kind), []).append(made)
            self.nbytes += made.nbytes
        return made

    def release(self) -> None:
        """Forget every array (frames still holding one keep it)."""
        self.held.clear()
        self.nbytes = 0
