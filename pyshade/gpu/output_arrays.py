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
handing it out (:meth:`OutputArrays.copy`). Small planes (under 8 KiB) are left to the
allocator, and a target holds at most :data:`MOST_BYTES` of arrays, so one large render leaves
no large buffers behind it.
"""

from __future__ import annotations

import sys

import numpy as np
import numpy.typing as npt

# Arrays kept per shape and type: a frame and the one after it, with one to spare for a
# caller that keeps the last two.
KEPT = 3
# Bytes: smaller planes go into new arrays, which the allocator's free lists serve. Not
# 64 KiB ones (128 x 128, 4-byte texels): a dropped frame's two of them, freed at the top
# of the heap, could go back to the kernel (glibc trims past 128 KiB) and be faulted in
# again by the next view, 53 pages a view in a Phong render() loop (0.3 ms of its main
# thread), though a new array alone measured faster (3.5 us against the pool's 5).
# Planes under 8 KiB stay well below the trim threshold, all of a view's together.
SMALLEST = 8 * 1024
MOST_BYTES = 64 * 1024 * 1024  # bytes of arrays one target keeps


class OutputArrays:
    """Arrays by (shape, dtype), handed out again once no one else refers to them."""

    def __init__(self) -> None:
        # Per (shape, dtype): a sentinel first, which nothing else refers to, then the
        # arrays handed out. The sentinel's count, taken in the same loop, is what a free
        # array's reads: whatever the interpreter or a tracer adds, it adds to both.
        self.held: dict[tuple[tuple[int, ...], np.dtype[np.generic]],
                        list[npt.NDArray[np.generic]]] = {}
        self.nbytes = 0

    def take(self, shape: tuple[int, ...], dtype: npt.DTypeLike) -> npt.NDArray[np.generic]:
        """An array of ``shape`` and ``dtype`` whose contents the caller overwrites: one
        this pool handed out before and nothing refers to now, or a new one. An array its
        holder changed (made read-only, reshaped or retyped in place) is let go instead."""
        kind = np.dtype(dtype)
        key = (shape, kind)
        held = self.held.get(key)
        if held is not None:
            free = -1
            for index, array in enumerate(held):
                count = sys.getrefcount(array)
                if free < 0:  # the sentinel
                    free = count
                elif count == free:
                    if _as_handed(array, shape, kind):
                        return array
                    del held[index]  # by place: arrays compare by element
                    self.nbytes -= array.nbytes
                    break
        made: npt.NDArray[np.generic] = np.empty(shape, kind)
        if _COUNTED and made.nbytes >= SMALLEST and self.nbytes + made.nbytes <= MOST_BYTES \
                and (held is None or len(held) <= KEPT):
            if held is None:
                held = self.held[key] = [np.empty(0, kind)]
            held.append(made)
            self.nbytes += made.nbytes
        return made

    def copy(self, plane: npt.NDArray[np.generic], dtype: np.dtype[np.generic] | None = None
             ) -> npt.NDArray[np.generic]:
        """``plane`` (a view, flipped say) as a new C-contiguous array of ``dtype`` (default:
        its own), as ``plane.astype(dtype)`` makes it: one taken back, where the plane is
        large enough to be worth it."""
        kind = plane.dtype if dtype is None else dtype
        if plane.size * kind.itemsize < SMALLEST:
            return plane.astype(kind, order="C")
        owned = self.take(plane.shape, kind)
        np.copyto(owned, plane, casting="unsafe")  # as astype: mask ids are whole floats
        return owned

    def release(self) -> None:
        """Forget every array (frames still holding one keep it)."""
        self.held.clear()
        self.nbytes = 0


def _as_handed(array: npt.NDArray[np.generic], shape: tuple[int, ...],
               kind: np.dtype[np.generic]) -> bool:
    """Whether ``array`` is still as it was made: writeable, of its shape and type, one
    C-contiguous block (its last holder may have changed any of these in place)."""
    flags = array.flags
    return bool(flags.writeable and flags.c_contiguous and array.shape == shape
                and array.dtype == kind)


# Where the interpreter counts no references (PyPy), nothing is kept: no array could be
# known free.
_COUNTED = hasattr(sys, "getrefcount")
