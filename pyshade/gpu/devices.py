"""What ``pyshade devices`` lists: every EGL device and the OSMesa backend, each with the
GL_VENDOR / GL_RENDERER / GL_VERSION of a context created on it.

A device's GL strings need a context on it, so listing creates one per device (and caches
it, as every pyshade context is); EGL's own description of the device (software or a DRM
node) comes from EGL_EXT_device_query without one.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..errors import BackendError
from .context import get_context
from .egl_devices import egl_devices


@dataclass(frozen=True)
class DeviceInfo:
    """One backend a context can be created on, or why it cannot."""

    backend: str               # what to pass as backend= / PYSHADE_BACKEND / --backend
    index: int | None          # the EGL device index; None for OSMesa
    kind: str                  # "software", a DRM node, or "OSMesa"
    vendor: str | None = None  # GL_VENDOR
    renderer: str | None = None
    version: str | None = None
    error: str | None = None   # why no context could be created on it

    def line(self) -> str:
        index = "-" if self.index is None else str(self.index)
        if self.error is not None:
            return f"{index:>5}  {self.backend:<8} {self.kind:<10} unusable: {self.error}"
        return (f"{index:>5}  {self.backend:<8} {self.kind:<10} {self.vendor} | "
                f"{self.renderer} | {self.version}")


def _probe(backend: str, index: int | None, kind: str) -> DeviceInfo:
    try:
        ctx, _ = get_context(backend)
    except BackendError as exc:
        return DeviceInfo(backend, index, kind, error=str(exc))
    with ctx:
        info = ctx.info
        return DeviceInfo(backend, index, kind, vendor=str(info["GL_VENDOR"]),
                          renderer=str(info["GL_RENDERER"]), version=str(info["GL_VERSION"]))


def list_devices() -> tuple[list[DeviceInfo], str | None]:
    """Every EGL device (in eglQueryDevicesEXT's order) then OSMesa, and, when EGL's
    devices cannot be enumerated, why not."""
    found = []
    problem = None
    try:
        devices = egl_devices()
    except BackendError as exc:
        devices = ()
        problem = str(exc)
    for device in devices:
        # egl:N by its index, so the name printed is the one that selects it.
        found.append(_probe(f"egl:{device.index}", device.index, device.kind))
    found.append(_probe("osmesa", None, "OSMesa"))
    return found, problem
