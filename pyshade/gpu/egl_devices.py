"""The EGL devices this machine has, read through EGL_EXT_device_enumeration (ctypes).

glcontext's EGL backend takes a device index into the list ``eglQueryDevicesEXT``
returns; this module reads the same list from the same ``libEGL.so.1`` (glvnd's
dispatcher, which glcontext loads too), so index N here is device N there. Nothing here
creates a GL context: counting devices is cheap enough to check an index before trying it.
"""

from __future__ import annotations

import ctypes
from dataclasses import dataclass
from functools import lru_cache

from ..errors import BackendError

_LIBEGL = "libEGL.so.1"
# From EGL/egl.h and EGL/eglext.h.
_EGL_EXTENSIONS = 0x3055
_EGL_VENDOR = 0x3053
_EGL_DRM_DEVICE_FILE_EXT = 0x3233
_EGL_DRM_RENDER_NODE_FILE_EXT = 0x3377
_EGL_RENDERER_EXT = 0x335F

_QueryDevices = ctypes.CFUNCTYPE(ctypes.c_uint, ctypes.c_int,
                                 ctypes.POINTER(ctypes.c_void_p), ctypes.POINTER(ctypes.c_int))
_QueryDeviceString = ctypes.CFUNCTYPE(ctypes.c_char_p, ctypes.c_void_p, ctypes.c_int)


@dataclass(frozen=True)
class EglDevice:
    """One EGL device as EGL describes it (GL_VENDOR/GL_RENDERER need a context)."""

    index: int
    extensions: tuple[str, ...]
    drm_file: str | None           # /dev/dri/cardN for a DRM device
    render_node: str | None        # /dev/dri/renderDN
    egl_vendor: str | None         # EGL_EXT_device_query_name, where the driver has it
    egl_renderer: str | None

    @property
    def software(self) -> bool:
        """Mesa's software device (llvmpipe/softpipe with no DRM node)."""
        return "EGL_MESA_device_software" in self.extensions

    @property
    def kind(self) -> str:
        if self.software:
            return "software"
        return self.render_node or self.drm_file or "device"


def _text(value: bytes | None) -> str | None:
    return value.decode("utf-8", "replace") if value else None


@lru_cache(maxsize=1)
def egl_devices() -> tuple[EglDevice, ...]:
    """Every device ``eglQueryDevicesEXT`` lists, in its order (glcontext's indices).

    Raises :class:`BackendError` when libEGL cannot be loaded or has no
    EGL_EXT_device_enumeration (then only the default device, ``egl``, can be used).
    """
    try:
        egl = ctypes.CDLL(_LIBEGL)
    except OSError as exc:
        raise BackendError(f"{_LIBEGL} could not be loaded ({exc}); install libegl1 "
                           "libegl-mesa0 (Debian/Ubuntu) for EGL") from None
    egl.eglGetProcAddress.restype = ctypes.c_void_p
    egl.eglGetProcAddress.argtypes = [ctypes.c_char_p]
    egl.eglQueryString.restype = ctypes.c_char_p
    egl.eglQueryString.argtypes = [ctypes.c_void_p, ctypes.c_int]
    client = (_text(egl.eglQueryString(None, _EGL_EXTENSIONS)) or "").split()
    query_address = egl.eglGetProcAddress(b"eglQueryDevicesEXT")
    if "EGL_EXT_device_enumeration" not in client or not query_address:
        raise BackendError("this EGL has no EGL_EXT_device_enumeration, so its devices "
                           "cannot be listed or chosen; use backend 'egl' (its default "
                           "device) or 'osmesa'")
    query = _QueryDevices(query_address)
    count = ctypes.c_int(0)
    if not query(0, None, ctypes.byref(count)):
        raise BackendError("eglQueryDevicesEXT failed to count the EGL devices")
    handles = (ctypes.c_void_p * max(count.value, 1))()
    if count.value and not query(count.value, handles, ctypes.byref(count)):
        raise BackendError("eglQueryDevicesEXT failed to list the EGL devices")
    string_address = egl.eglGetProcAddress(b"eglQueryDeviceStringEXT")
    describe = _QueryDeviceString(string_address) if string_address else None
    devices = []
    for index in range(count.value):
        def read(name: int, handle: int | None = handles[index]) -> str | None:
            return _text(describe(handle, name)) if describe is not None else None

        extensions = tuple((read(_EGL_EXTENSIONS) or "").split())
        named = "EGL_EXT_device_query_name" in extensions
        devices.append(EglDevice(
            index=index, extensions=extensions,
            drm_file=read(_EGL_DRM_DEVICE_FILE_EXT) if "EGL_EXT_device_drm" in extensions
            else None,
            render_node=read(_EGL_DRM_RENDER_NODE_FILE_EXT)
            if "EGL_EXT_device_drm_render_node" in extensions else None,
            egl_vendor=read(_EGL_VENDOR) if named else None,
            egl_renderer=read(_EGL_RENDERER_EXT) if named else None))
    return tuple(devices)


def device_count() -> int:
    """How many EGL devices this machine enumerates (see :func:`egl_devices`)."""
    return len(egl_devices())


def check_device_index(index: int) -> None:
    """Raise one clear :class:`BackendError` unless EGL device ``index`` exists."""
    count = device_count()
    if 0 <= index < count:
        return
    if count == 0:
        raise BackendError("EGL lists no devices on this machine; install a driver "
                           "(Debian/Ubuntu: apt-get install libegl1 libegl-mesa0 "
                           "libgl1-mesa-dri) or use backend 'osmesa'")
    have = ", ".join(f"egl:{i}" for i in range(count)) or "none"
    plural = "device" if count == 1 else "devices"
    raise BackendError(f"EGL device {index} does not exist: this machine has {count} EGL "
                       f"{plural} ({have}); list them with `pyshade devices`")
