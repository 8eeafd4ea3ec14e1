"""Headless OpenGL contexts: EGL through moderngl first, OSMesa as the fallback.

The backend is chosen by the ``backend`` argument, else ``PYSHADE_BACKEND``, else
``auto``: EGL, then OSMesa. ``egl:N`` picks EGL device N (the order EGL's
``eglQueryDevicesEXT`` lists them in, as ``pyshade devices`` shows); plain ``egl`` is
glcontext's default device (``GLCONTEXT_DEVICE_INDEX``, else 0). Contexts are created once
per backend (and device) and process and reused by every render.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from typing import TYPE_CHECKING, Any, Literal

import moderngl

from ..errors import BackendError, did_you_mean

if TYPE_CHECKING:
    from .osmesa import OSMesaLoader

Backend = Literal["egl", "osmesa"]
BACKENDS: tuple[Backend, ...] = ("egl", "osmesa")
REQUIRED_GL = 330
# glcontext reads this variable and lets it override the device index it is passed.
_GLCONTEXT_DEVICE = "GLCONTEXT_DEVICE_INDEX"

_DEBIAN_HINT = (
    "install a headless Mesa driver: on Debian/Ubuntu `apt-get install libegl1 libegl-mesa0 "
    "libgl1-mesa-dri` for EGL, or `apt-get install libosmesa6` for OSMesa"
)

# Keyed by backend name as parse_backend returns it: "egl", "egl:1", "osmesa".
_contexts: dict[str, moderngl.Context] = {}
_osmesa_loader: OSMesaLoader | None = None


def _default_egl_device() -> int:
    value = os.environ.get(_GLCONTEXT_DEVICE, "").strip()
    if not value:
        return 0
    if not value.isdigit():
        raise BackendError(f"{_GLCONTEXT_DEVICE} is {value!r}; it must be a device index "
                           "(0, 1, ...), or unset it and use PYSHADE_BACKEND=egl:N")
    return int(value)


def egl_name(device: int) -> str:
    """The backend name of EGL device ``device``: ``egl`` for device 0, else ``egl:N``."""
    return "egl" if device == 0 else f"egl:{device}"


def egl_device(name: str) -> int:
    """The EGL device index of an EGL backend name (``egl`` is device 0)."""
    return int(name.partition(":")[2] or 0)


def _create_egl(device: int) -> moderngl.Context:
    override = os.environ.get(_GLCONTEXT_DEVICE, "").strip()
    if override and override != str(device):
        # glcontext would silently take the variable's device instead of the one asked for.
        raise BackendError(f"{_GLCONTEXT_DEVICE}={override} overrides the EGL device pyshade "
                           f"asks for (egl:{device}); unset it and choose the device with "
                           "PYSHADE_BACKEND=egl:N or backend='egl:N'")
    from .egl_devices import check_device_index, egl_devices

    try:
        egl_devices()
    except BackendError:
        if device != 0:
            raise
        # No device enumeration: glcontext's own default display still may work.
    else:
        check_device_index(device)
    # "backend" and "device_index" are glcontext's keywords: moderngl passes **settings
    # through to glcontext's EGL backend, which picks eglQueryDevicesEXT's entry N.
    settings: dict[str, Any] = {"backend": "egl", "device_index": device}
    return moderngl.create_standalone_context(require=REQUIRED_GL, **settings)


def _create_osmesa() -> moderngl.Context:
    global _osmesa_loader
    from .osmesa import OSMesaLoader

    loader = OSMesaLoader(major=REQUIRED_GL // 100, minor=(REQUIRED_GL // 10) % 10)
    _osmesa_loader = loader
    store = moderngl._store  # type: ignore[attr-defined]
    previous = store.default_context
    try:
        moderngl.init_context(loader=loader)
        ctx = moderngl.get_context()
    finally:
        # init_context registers the context as moderngl's process default; pyshade's
        # contexts are private, so leave whatever default the host app had.
        store.default_context = previous
    if ctx.version_code < REQUIRED_GL:
        ctx.release()
        raise BackendError(f"OSMesa gave OpenGL {ctx.version_code}, pyshade needs {REQUIRED_GL}")
    return ctx


def _create(name: str) -> moderngl.Context:
    if name in _CREATORS:
        return _CREATORS[name]()
    return _create_egl(egl_device(name))


def _create_egl_device_0() -> moderngl.Context:
    return _create_egl(0)


# One creator per plain backend name (tests replace them to simulate missing drivers);
# egl:N for N > 0 goes to _create_egl directly.
_CREATORS = {"egl": _create_egl_device_0, "osmesa": _create_osmesa}


def parse_backend(text: str, source: str = "backend argument") -> list[str]:
    """The backend names to try, in order, for one choice: ``auto``, ``egl``, ``egl:N``
    or ``osmesa``. ``source`` names where the text came from, for the error message."""
    choice = text.strip().lower()
    if choice in ("auto", ""):
        return [egl_name(_default_egl_device()), "osmesa"]
    if choice == "egl":
        return [egl_name(_default_egl_device())]
    if choice == "osmesa":
        return ["osmesa"]
    head, colon, index = choice.partition(":")
    if head == "egl" and colon:
        if not index.isdigit():
            raise BackendError(f"{source} is {text!r}; an EGL device is egl:N with N = 0, "
                               "1, ... (list them with `pyshade devices`)")
        return [egl_name(int(index))]
    raise BackendError(f"{source} is {text!r}; use one of 'egl', 'egl:N' (EGL device N), "
                       "'osmesa' or 'auto' (EGL, then OSMesa)"
                       + did_you_mean(choice, ("egl", "osmesa", "auto")))


def resolve_backend(backend: str | None) -> list[str]:
    """The backends to try, in order, for an argument or ``PYSHADE_BACKEND``."""
    if backend is not None:
        return parse_backend(backend)
    return parse_backend(os.environ.get("PYSHADE_BACKEND", "auto"), "PYSHADE_BACKEND")


def get_context(backend: str | None = None) -> tuple[moderngl.Context, str]:
    """Return the process's shared context for ``backend`` and the backend's name.

    Raises :class:`BackendError` naming every attempt and why it failed, plus the Debian
    packages that provide the drivers.
    """
    attempts = resolve_backend(backend)
    failures = []
    for name in attempts:
        if name in _contexts:
            return _contexts[name], name
        try:
            ctx = _create(name)
        except BackendError as exc:
            if len(attempts) == 1 and name.startswith("egl"):
                # pyshade's own check of a chosen EGL device (it does not exist, or an
                # environment variable contradicts it): the message says what to do.
                raise
            failures.append(f"{name}: BackendError: {exc}")
            continue
        except Exception as exc:  # every driver failure is reported, none is fatal alone
            failures.append(f"{name}: {type(exc).__name__}: {str(exc).strip() or 'no message'}")
            continue
        _contexts[name] = ctx
        return ctx, name
    raise BackendError(
        "no headless OpenGL context could be created. Tried "
        + "; ".join(failures)
        + f". Fix: {_DEBIAN_HINT}, or pick another backend with PYSHADE_BACKEND=egl|osmesa."
    )


def osmesa_loader() -> OSMesaLoader:
    """The loader of this process's OSMesa context (for GL calls moderngl does not wrap)."""
    if _osmesa_loader is None:
        get_context("osmesa")
    assert _osmesa_loader is not None
    return _osmesa_loader


def gl_function_address(backend: str, name: str) -> int:
    """The address of GL function ``name`` for ``backend``'s context (for calls moderngl
    does not wrap, such as glGetActiveUniformsiv); 0 if the driver has none."""
    if backend == "osmesa":
        return osmesa_loader().load_opengl_function(name)
    import ctypes

    egl = ctypes.CDLL("libEGL.so.1")
    egl.eglGetProcAddress.restype = ctypes.c_void_p
    egl.eglGetProcAddress.argtypes = [ctypes.c_char_p]
    return int(egl.eglGetProcAddress(name.encode("ascii")) or 0)


def gl_flush(backend: str) -> Callable[[], None] | None:
    """``glFlush`` of ``backend``'s context (moderngl wraps glFinish, not glFlush): it
    hands the commands queued so far to the driver without waiting for them (llvmpipe
    starts rasterising the binned frame on its threads). None where the address is
    unknown (a host's window context, whose loader pyshade does not hold)."""
    if backend not in BACKENDS:
        return None
    import ctypes

    address = gl_function_address(backend, "glFlush")
    return ctypes.CFUNCTYPE(None)(address) if address else None


GL_PACK_INVERT_MESA = 0x8758


def pack_invert(backend: str, extensions: set[str]) -> Callable[[bool], None] | None:
    """``glPixelStorei(GL_PACK_INVERT_MESA, on)`` for ``backend``'s context, where its
    driver has GL_MESA_pack_invert (Mesa's drivers, llvmpipe's too): glReadPixels then
    hands rows over top first, so a frame's planes are read straight into the arrays it
    hands out, with no flipped copy (pyshade.gpu.plan_target.PlanTarget.read_inverted).
    None where the extension or the address is missing (a GPU's own driver, a host's
    window context): planes are then read bottom row first and copied flipped."""
    if backend not in BACKENDS or "GL_MESA_pack_invert" not in extensions:
        return None
    import ctypes

    address = gl_function_address(backend, "glPixelStorei")
    if not address:
        return None
    store = ctypes.CFUNCTYPE(None, ctypes.c_uint, ctypes.c_int)(address)
    return lambda on: store(GL_PACK_INVERT_MESA, 1 if on else 0)


# Triangles per draw call of a large object on llvmpipe (pyshade.render.draw.context
# .DrawChunks): a bare loop over an 80k-triangle sphere at 128 x 128 took 12.2 ms a view in
# one call and 6.8 to 6.9 ms in parts of 2.5k to 5k, a 10k one 1.98 ms and 1.35 to 1.46 ms
# in 2 or 3 parts; a 4k one gained nothing from 2 parts (benchmarks/draw_chunks.py times
# pyshade and the floor both ways).
DRAW_CHUNK = 4096


def draw_chunk(gl_renderer: str) -> int:
    """Triangles per draw call a surface pass splits a large object into on this driver
    (GL_RENDERER), flushing between the parts: 4096 on llvmpipe, which rasterises a
    flushed part on its threads while the calling thread bins the next; 0 (one call)
    elsewhere: a GPU's driver overlaps a whole draw with the caller by itself, and
    softpipe rasterises on the calling thread."""
    return DRAW_CHUNK if "llvmpipe" in gl_renderer.lower() else 0


def pipelines_readback(gl_renderer: str) -> bool:
    """Whether reading one frame back can overlap drawing the next on this driver
    (GL_RENDERER): not on Mesa's CPU rasterisers (llvmpipe, softpipe). There
    ``glReadPixels`` of view k - 1 waits for every frame queued, view k's too, so a second
    target buys no overlap and costs its memory and a flush a view: one view drawn and read
    at a time took 0.78x the double-buffered loop's time a view on llvmpipe at 512 x 512
    and the same within noise at 128 x 128 (benchmarks/datasets.py --variants;
    docs/performance.md)."""
    name = gl_renderer.lower()
    return not any(cpu in name for cpu in ("llvmpipe", "softpipe"))


def release_contexts() -> None:
    """Release every context this process created (they are re-created on next use)."""
    for ctx in _contexts.values():
        ctx.release()
    _contexts.clear()


def available_backends() -> list[str]:
    """The backends that can create a context here (creating and caching them); EGL's
    default device only (``pyshade devices`` lists every EGL device)."""
    found = []
    for name in BACKENDS:
        try:
            _, got = get_context(name)
        except BackendError:
            continue
        found.append(got)
    return found
