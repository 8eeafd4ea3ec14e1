"""The web viewer live in Jupyter: an anywidget whose JavaScript is the page's viewer.

``pyshade.show(scene, interactive=True)`` displays a :class:`SceneWidget`. The user
orbits, pans and zooms with the mouse and switches shading and lights with `pyshade
view`'s keys (click the canvas first, so it has the keyboard); ``widget.camera`` follows
the view in Python, and :meth:`SceneWidget.viewed_scene` is the scene from that camera,
for ``pyshade.render`` at full size.
"""

from __future__ import annotations

from dataclasses import replace
from functools import cache
from typing import Any

from ..errors import PyshadeError
from ..scene import Scene
from .payload import scene_payload
from .viewer_source import viewer_script

# The widget's module: the viewer's function, then anywidget's render hook around it.
_WIDGET_ESM = """
export default {
  render({ model, el }) {
    const data = model.get("scene");
    const canvas = document.createElement("canvas");
    canvas.tabIndex = 0;  // the canvas takes the keyboard once clicked
    canvas.style.width = data.size[0] + "px";
    canvas.style.height = data.size[1] + "px";
    const overlay = document.createElement("div");
    overlay.hidden = true;
    overlay.textContent = model.get("key_help");
    overlay.style.cssText = "font: 12px sans-serif; max-width: 40em";
    el.append(canvas, overlay);
    const api = pyshadeViewer(data, canvas, overlay, canvas);
    if (api.error !== null) {
      overlay.hidden = false;
      overlay.textContent = api.error;
      return;
    }
    api.onCamera = (camera) => { model.set("camera", camera); model.save_changes(); };
    el.pyshade = api;  // for tests and the curious
  }
};
"""


def _anywidget() -> Any:
    try:
        import anywidget
        import traitlets
    except ImportError as exc:
        raise PyshadeError(f"pyshade.show(..., interactive=True) needs anywidget ({exc}); "
                           "install it with `pip install 'pyshade[notebook]'`") from None
    return anywidget, traitlets


@cache
def _widget_class() -> Any:
    anywidget, traitlets = _anywidget()
    from .page import HELP

    class SceneWidget(anywidget.AnyWidget):  # type: ignore[misc,name-defined]
        """The viewer in a notebook cell; ``camera`` is the view the user has reached
        (eye, target, up), kept in step by the viewer's JavaScript."""

        _esm = viewer_script() + _WIDGET_ESM
        scene = traitlets.Dict().tag(sync=True)
        camera = traitlets.Dict().tag(sync=True)
        key_help = traitlets.Unicode(HELP).tag(sync=True)

        def __init__(self, source: Scene, size: tuple[int, int] | None) -> None:
            payload = scene_payload(source, size)
            super().__init__(scene=payload, camera={
                key: payload["camera"][key] for key in ("eye", "target", "up")})
            self.source = source

        def viewed_scene(self) -> Scene:
            """The scene seen from ``camera``, at the scene's own size."""
            view = self.camera
            return replace(self.source, camera=replace(
                self.source.camera, eye=tuple(view["eye"]), target=tuple(view["target"]),
                up=tuple(view["up"])))

    return SceneWidget


def scene_widget(scene: Scene, size: tuple[int, int] | None = None) -> Any:
    """A ``SceneWidget`` showing ``scene`` at ``size`` (default: the camera's)."""
    return _widget_class()(scene, size)
