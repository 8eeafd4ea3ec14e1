"""pyshade: the classic illumination model in GLSL, headless, checked against NumPy.

>>> import pyshade
>>> scene = pyshade.load_scene("scenes/showcase.toml")
>>> pyshade.render(scene, size=(32, 32)).shape
(32, 32, 4)

``pyshade.outputs``, ``pyshade.batch`` and ``pyshade.compat`` are there after ``import pyshade``
too, imported on first use so that ``import pyshade`` does not pay for them:

>>> pyshade.compat.GLLight().position
(0.0, 0.0, 1.0, 0.0)
"""

from importlib import import_module
from types import ModuleType

from . import moved
from .errors import (
    BackendError,
    MeshError,
    PyshadeError,
    RenderError,
    SceneError,
    ShaderCompileError,
)
from .gpu.context import available_backends, get_context
from .gpu.embedding import shader_source
from .outputs.notebook import show
from .render.renderer import Frame, Renderer, get_renderer, render, render_frame, save_png
from .scene import (
    Camera,
    Light,
    Material,
    Scene,
    SceneObject,
    Transform,
    load_scene,
    scene_from_dict,
)
from .scene.from_trimesh import scene_from_trimesh
from .scene.meshes import Mesh, load_mesh
from .trade import choose_setting, render_within_error

__all__ = [
    "BackendError", "Camera", "Frame", "Light", "Material", "Mesh", "MeshError",
    "PyshadeError", "RenderError", "Renderer", "Scene", "SceneError", "SceneObject",
    "ShaderCompileError", "Transform", "available_backends", "choose_setting", "get_context",
    "get_renderer", "load_mesh", "load_scene", "render", "render_frame",
    "render_within_error", "save_png", "scene_from_dict", "scene_from_trimesh",
    "shader_source", "show",
]
__version__ = "0.1.0"

moved.install()  # the old import paths of moved modules keep working (pyshade.moved)

# Submodules reachable as attributes of the package without importing them by name; each is
# imported on first use (PEP 562), which keeps `import pyshade` as fast as without them.
LAZY_SUBMODULES = ("batch", "compat", "outputs")


def __getattr__(name: str) -> ModuleType:
    if name in LAZY_SUBMODULES:
        return import_module(f".{name}", __name__)
    raise AttributeError(f"module 'pyshade' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted({*globals(), *LAZY_SUBMODULES})
