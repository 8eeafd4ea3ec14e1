"""A moderngl loader for Mesa's off-screen renderer, libOSMesa.

moderngl has no OSMesa backend of its own. ``moderngl.init_context(loader=...)`` accepts
any object that answers ``load_opengl_function(name)`` with a function address and has
``release()``; this module is that object. It creates a core-profile context with
``OSMesaCreateContextAttribs``, binds it to a tiny client-side buffer (pyshade always
renders into its own framebuffer objects, so the window-system buffer only has to exist)
and hands out ``OSMesaGetProcAddress`` pointers.
"""

from __future__ import annotations

import ctypes
import ctypes.util
from typing import Any

from ..errors import BackendError

# From GL/osmesa.h (Mesa 22).
_OSMESA_FORMAT = 0x22
_OSMESA_RGBA = 0x1908
_OSMESA_DEPTH_BITS = 0x30
_OSMESA_STENCIL_BITS = 0x31
_OSMESA_PROFILE = 0x33
_OSMESA_CORE_PROFILE = 0x34
_OSMESA_CONTEXT_MAJOR_VERSION = 0x36
_OSMESA_CONTEXT_MINOR_VERSION = 0x37
_GL_UNSIGNED_BYTE = 0x1401

_LIBRARY_NAMES = ("libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so")


def _load_library() -> ctypes.CDLL:
    errors = []
    candidates = list(_LIBRARY_NAMES)
    found = ctypes.util.find_library("OSMesa")
    if found:
        candidates.insert(0, found)
    for name in candidates:
        try:
            lib = ctypes.CDLL(name)
        except OSError as exc:
            errors.append(f"{name}: {exc}")
            continue
        if not hasattr(lib, "OSMesaCreateContextAttribs"):
            errors.append(f"{name}: has no OSMesaCreateContextAttribs (Mesa older than 11.2)")
            continue
        lib.OSMesaCreateContextAttribs.restype = ctypes.c_void_p
        lib.OSMesaCreateContextAttribs.argtypes = [ctypes.POINTER(ctypes.c_int), ctypes.c_void_p]
        lib.OSMesaMakeCurrent.restype = ctypes.c_ubyte
        lib.OSMesaMakeCurrent.argtypes = [
            ctypes.c_void_p,
            ctypes.c_void_p,
            ctypes.c_uint,
            ctypes.c_int,
            ctypes.c_int,
        ]
        lib.OSMesaGetProcAddress.restype = ctypes.c_void_p
        lib.OSMesaGetProcAddress.argtypes = [ctypes.c_char_p]
        lib.OSMesaDestroyContext.restype = None
        lib.OSMesaDestroyContext.argtypes = [ctypes.c_void_p]
        return lib
    raise BackendError("libOSMesa could not be loaded: " + "; ".join(errors))


class OSMesaLoader:
    """An OSMesa core-profile context, usable as a moderngl loader.

    moderngl calls ``__enter__``/``__exit__`` when the context is entered with ``with ctx:``,
    which makes this context current again after another (EGL) context was used.
    """

    def __init__(self, major: int = 3, minor: int = 3) -> None:
        self._lib = _load_library()
        attributes = [
            _OSMESA_FORMAT, _OSMESA_RGBA,
            _OSMESA_DEPTH_BITS, 24,
            _OSMESA_STENCIL_BITS, 8,
            _OSMESA_PROFILE, _OSMESA_CORE_PROFILE,
            _OSMESA_CONTEXT_MAJOR_VERSION, major,
            _OSMESA_CONTEXT_MINOR_VERSION, minor,
            0,
        ]  # fmt: skip
        array = (ctypes.c_int * len(attributes))(*attributes)
        handle = self._lib.OSMesaCreateContextAttribs(array, None)
        if not handle:
            raise BackendError(
                f"OSMesaCreateContextAttribs returned NULL for an OpenGL {major}.{minor} "
                "core profile (Mesa built without core-profile OSMesa support?)"
            )
        self._handle: int | None = handle
        # A 1x1 RGBA buffer: OSMesaMakeCurrent needs one; pyshade draws into FBOs.
        self._buffer = (ctypes.c_ubyte * 4)()
        self.make_current()

    def make_current(self) -> None:
        if self._handle is None:
            raise BackendError("the OSMesa context was already released")
        if not self._lib.OSMesaMakeCurrent(self._handle, self._buffer, _GL_UNSIGNED_BYTE, 1, 1):
            raise BackendError("OSMesaMakeCurrent failed")

    def load_opengl_function(self, name: str) -> int:
        return self._lib.OSMesaGetProcAddress(name.encode("ascii")) or 0

    def release(self) -> None:
        if self._handle is not None:
            self._lib.OSMesaDestroyContext(self._handle)
            self._handle = None

    def __enter__(self) -> None:
        self.make_current()

    def __exit__(self, *exc: Any) -> None:
        return None
