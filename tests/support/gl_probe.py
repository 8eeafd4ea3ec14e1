"""The GL state a context holds now, asked of the driver (glIsEnabled, glGetIntegerv).

pyshade records the state moderngl cannot read back; tests of that record ask the driver
instead, so a record that drifted from the truth cannot pass.
"""

from __future__ import annotations

import ctypes

from pyshade.gpu import context
from pyshade.render import Renderer

_ENABLES = {"depth_test": 0x0B71, "blend": 0x0BE2, "cull_face": 0x0B44,
            "clip_distance0": 0x3000, "polygon_offset_fill": 0x8037}
# name: (GL enum, values)
_INTEGERS = {"depth_func": (0x0B74, 1), "blend_src_rgb": (0x80C9, 1),
             "blend_dst_rgb": (0x80C8, 1), "cull_face_mode": (0x0B45, 1),
             "polygon_mode": (0x0B40, 2), "depth_writemask": (0x0B72, 1),
             "color_writemask": (0x0C23, 4), "draw_framebuffer": (0x8CA6, 1),
             "viewport": (0x0BA2, 4)}
_FLOATS = {"polygon_offset_factor": 0x8038, "polygon_offset_units": 0x2A00}


def gl_state(renderer: Renderer) -> dict[str, object]:
    """Every switch the renderer's passes touch, as the driver reports it."""
    def function(name: str, *argtypes: object) -> ctypes._CFuncPtr:
        address = context.gl_function_address(renderer.backend, name)  # type: ignore[arg-type]
        assert address, f"no address for {name}"
        return ctypes.CFUNCTYPE(*argtypes)(address)  # type: ignore[arg-type]

    is_enabled = function("glIsEnabled", ctypes.c_ubyte, ctypes.c_uint)
    get_integers = function("glGetIntegerv", None, ctypes.c_uint, ctypes.POINTER(ctypes.c_int))
    get_floats = function("glGetFloatv", None, ctypes.c_uint, ctypes.POINTER(ctypes.c_float))
    state: dict[str, object] = {}
    with renderer.current():
        for name, enum in _ENABLES.items():
            state[name] = bool(is_enabled(enum))
        for name, (enum, count) in _INTEGERS.items():
            values = (ctypes.c_int * 4)()
            get_integers(enum, values)
            state[name] = tuple(values[:count])
        for name, enum in _FLOATS.items():
            value = (ctypes.c_float * 1)()
            get_floats(enum, value)
            state[name] = value[0]
    return state
