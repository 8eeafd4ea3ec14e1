"""pyshade: the classic illumination model in GLSL, headless, checked against NumPy.

>>> import pyshade
>>> scene = pyshade.load_scene("scenes/showcase.toml")
>>> pyshade.render(scene, size=(32, 32)).shape
(32, 32, 4)
"""

from .context import available_backends, get_context
from .embedding import shader_source
from .errors import (
    BackendError,
    MeshError,
    PyshadeError,
    RenderError,
    SceneError,
    ShaderCompileError,
)
from .meshes import Mesh, load_mesh
from .notebook import show
from .render import Frame, Renderer, get_renderer, render, render_frame, save_png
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
from .trade import choose_setting, render_within_error
from .trimesh_scene import scene_from_trimesh

__all__ = [
    "BackendError", "Camera", "Frame", "Light", "Material", "Mesh", "MeshError",
    "PyshadeError", "RenderError", "Renderer", "Scene", "SceneError", "SceneObject",
    "ShaderCompileError", "Transform", "available_backends", "choose_setting", "get_context",
    "get_renderer", "load_mesh", "load_scene", "render", "render_frame",
    "render_within_error", "save_png", "scene_from_dict", "scene_from_trimesh",
    "shader_source", "show",
]
__version__ = "0.1.0"
