"""Count the GL objects alive in a context by asking the driver (glIsBuffer and friends).

pyshade's own bookkeeping could be wrong in the same way as the code it checks, so the
leak test asks the driver: every name up to the highest handed out so far is tested.
"""

from __future__ import annotations

import ctypes

from pyshade.gpu import context
from pyshade.render import Renderer

_KINDS = ("Buffer", "Renderbuffer", "Framebuffer", "VertexArray", "Program", "Texture")


def _function(renderer: Renderer, name: str) -> ctypes._CFuncPtr:
    address = context.gl_function_address(renderer.backend, name)  # type: ignore[arg-type]
    assert address, f"no address for {name}"
    return ctypes.CFUNCTYPE(ctypes.c_ubyte, ctypes.c_uint)(address)


def highest_name(renderer: Renderer) -> int:
    """The highest name among a new buffer and the vertex arrays the renderer holds (names
    are small integers handed out upward, per kind; vertex arrays, one per program and
    mesh, can run ahead of buffers)."""
    with renderer.current():
        probe = renderer.ctx.buffer(reserve=4)
        held = [probe.glo] + [vao.glo for gpu in renderer.meshes.cache.values()
                              for vao in gpu.vertex_arrays.values()]
        probe.release()
    return max(held)


def live_gl_objects(renderer: Renderer, top: int) -> dict[str, int]:
    """How many names of each kind below ``top`` the driver says are live objects. Two
    censuses compared must probe the same names: with a window that grew between them,
    objects other renderers of the context made long before (the suite's earlier tests)
    would be counted in one and not the other."""
    with renderer.current():
        counts = {}
        for kind in _KINDS:
            is_object = _function(renderer, f"glIs{kind}")
            counts[kind] = sum(1 for name in range(1, top) if is_object(name))
    return counts
