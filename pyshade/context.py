"""Headless OpenGL contexts: EGL through moderngl first, OSMesa as the fallback.

The backend is chosen by the ``backend`` argument, else ``PYSHADE_BACKEND`` (``egl``,
``osmesa`` or ``auto``), else ``auto``: EGL, then OSMesa. Contexts are created once per
backend and process and reused by every render.
"""

from __future__ import annotations

import os
from typing import TYPE_CHECKING, Literal

import moderngl

from .errors import BackendError

if TYPE_CHECKING:
    from .osmesa import OSMesaLoader

Backend = Literal["egl", "osmesa"]
BACKENDS: tuple[Backend, ...] = ("egl", "osmesa")
REQUIRED_GL = 330

_DEBIAN_HINT = (
    "install a headless Mesa driver: on Debian/Ubuntu `apt-get install libegl1 libegl-mesa0 "
    "libgl1-mesa-dri` for EGL, or `apt-get install libosmesa6` for OSMesa"
)

_contexts: dict[Backend, moderngl.Context] = {}
_osmesa_loader: OSMesaLoader | None = None


def _create_egl() -> moderngl.Context:
    # moderngl's stub types **settings as a dict; "backend" is glcontext's keyword.
    return moderngl.create_standalone_context(backend="egl", require=REQUIRED_GL)  # type: ignore[arg-type]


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


_CREATORS = {"egl": _create_egl, "osmesa": _create_osmesa}


def resolve_backend(backend: str | None) -> list[Backend]:
    """The backends to try, in order, for an argument or ``PYSHADE_BACKEND``."""
    choice = backend if backend is not None else os.environ.get("PYSHADE_BACKEND", "auto")
    choice = choice.strip().lower()
    if choice == "auto" or choice == "":
        return list(BACKENDS)
    if choice not in BACKENDS:
        source = "backend argument" if backend is not None else "PYSHADE_BACKEND"
        raise BackendError(
            f"{source} is {choice!r}; use one of 'egl', 'osmesa' or 'auto' (EGL, then OSMesa)"
        )
    return [choice]  # type: ignore[list-item]


def get_context(backend: str | None = None) -> tuple[moderngl.Context, Backend]:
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
            ctx = _CREATORS[name]()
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


def gl_function_address(backend: Backend, name: str) -> int:
    """The address of GL function ``name`` for ``backend``'s context (for calls moderngl
    does not wrap, such as glGetActiveUniformsiv); 0 if the driver has none."""
    if backend == "osmesa":
        return osmesa_loader().load_opengl_function(name)
    import ctypes

    egl = ctypes.CDLL("libEGL.so.1")
    egl.eglGetProcAddress.restype = ctypes.c_void_p
    egl.eglGetProcAddress.argtypes = [ctypes.c_char_p]
    return int(egl.eglGetProcAddress(name.encode("ascii")) or 0)


def release_contexts() -> None:
    """Release every context this process created (they are re-created on next use)."""
    for ctx in _contexts.values():
        ctx.release()
    _contexts.clear()


def available_backends() -> list[Backend]:
    """The backends that can create a context here (creating and caching them)."""
    found = []
    for name in BACKENDS:
        try:
            get_context(name)
        except BackendError:
            continue
        found.append(name)
    return found
