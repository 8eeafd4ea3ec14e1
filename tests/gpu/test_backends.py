"""Backend choice, the OSMesa loader, and EGL vs OSMesa giving the same pixels."""

from __future__ import annotations

import numpy as np
import pytest

from pyshade.errors import BackendError
from pyshade.gpu import context, osmesa
from pyshade.render import Renderer, get_renderer
from pyshade.scene import load_scene

from ..conftest import REQUIRED, SCENES


def _both() -> tuple[Renderer, Renderer]:
    renderers = []
    for name in ("egl", "osmesa"):
        try:
            renderers.append(get_renderer(name))
        except BackendError as exc:
            if name in REQUIRED:
                raise
            pytest.skip(f"{name} unavailable: {exc}")
    return renderers[0], renderers[1]


@pytest.mark.parametrize("name", ["showcase", "mixed_lights", "spot"])
def test_egl_and_osmesa_render_identical_pixels(name: str) -> None:
    egl, osm = _both()
    scene = load_scene(SCENES / f"{name}.toml").with_size((128, 96))
    a = egl.render(scene).color
    b = osm.render(scene).color
    # Both are Mesa's llvmpipe with the same compiler: the images are bit-identical.
    np.testing.assert_array_equal(a, b)
    fa = egl.render(scene, dtype="float32").color
    fb = osm.render(scene, dtype="float32").color
    np.testing.assert_array_equal(fa, fb)


def test_backend_reports_its_name(renderer: Renderer, backend: str) -> None:
    assert renderer.backend == backend
    with renderer.current():
        assert renderer.ctx.version_code >= 330
        assert renderer.ctx.info["GL_VERSION"].split(".")[0] in ("3", "4")


def test_environment_variable_picks_the_backend(monkeypatch: pytest.MonkeyPatch,
                                                backend: str) -> None:
    monkeypatch.setenv("PYSHADE_BACKEND", backend)
    assert get_renderer().backend == backend
    assert context.resolve_backend(None) == [backend]
    monkeypatch.setenv("PYSHADE_BACKEND", "auto")
    assert context.resolve_backend(None) == ["egl", "osmesa"]


@pytest.mark.parametrize("source", ["argument", "environment"])
def test_unknown_backend_name_is_one_clear_error(monkeypatch: pytest.MonkeyPatch,
                                                 source: str) -> None:
    if source == "argument":
        with pytest.raises(BackendError,
                           match=r"backend argument is 'vulkan'.*'egl', 'egl:N'.*'osmesa'"):
            context.get_context("vulkan")
    else:
        monkeypatch.setenv("PYSHADE_BACKEND", "glx")
        with pytest.raises(BackendError,
                           match=r"PYSHADE_BACKEND is 'glx'.*'egl', 'egl:N'.*'osmesa'"):
            context.get_context()


def test_no_backend_at_all_names_both_attempts_and_packages(
        monkeypatch: pytest.MonkeyPatch) -> None:
    def no_egl() -> None:
        raise RuntimeError("eglGetDisplay failed")

    def no_osmesa() -> None:
        raise BackendError("libOSMesa could not be loaded: libOSMesa.so.8: cannot open")

    monkeypatch.setattr(context, "_contexts", {})
    monkeypatch.setattr(context, "_CREATORS", {"egl": no_egl, "osmesa": no_osmesa})
    with pytest.raises(BackendError) as info:
        context.get_context()
    message = str(info.value)
    assert "egl: RuntimeError: eglGetDisplay failed" in message
    assert "osmesa: BackendError: libOSMesa could not be loaded" in message
    assert "apt-get install" in message and "libosmesa6" in message and "libegl1" in message


def test_explicit_unavailable_backend_does_not_fall_back(monkeypatch: pytest.MonkeyPatch) -> None:
    def broken() -> None:
        raise RuntimeError("no device")

    monkeypatch.setattr(context, "_contexts", {})
    monkeypatch.setattr(context, "_CREATORS", {"egl": broken, "osmesa": broken})
    with pytest.raises(BackendError, match=r"Tried osmesa: RuntimeError: no device\."):
        context.get_context("osmesa")


def test_osmesa_loader_reports_a_missing_library(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(osmesa, "_LIBRARY_NAMES", ("libOSMesa-not-here.so.99",))
    monkeypatch.setattr(osmesa.ctypes.util, "find_library", lambda name: None)
    with pytest.raises(BackendError, match=r"libOSMesa could not be loaded: libOSMesa-not-here"):
        osmesa.OSMesaLoader()


def test_auto_falls_back_to_osmesa_when_egl_fails(monkeypatch: pytest.MonkeyPatch) -> None:
    _both()

    def no_egl() -> None:
        raise RuntimeError("eglInitialize failed")

    cached = dict(context._contexts)
    monkeypatch.setattr(context, "_contexts", {"osmesa": cached["osmesa"]})
    monkeypatch.setattr(context, "_CREATORS", {**context._CREATORS, "egl": no_egl})
    ctx, name = context.get_context()
    assert name == "osmesa" and ctx is cached["osmesa"]
