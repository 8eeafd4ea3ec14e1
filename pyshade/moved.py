"""Import paths of modules that moved when the package was laid out by step.

Each old path is the same module object as its new home (not a copy), so
``import pyshade.shaders`` and ``from pyshade.model import Scene`` keep working, with
their submodules (``pyshade.model.catalogue``), and isinstance checks agree whichever
path a class was imported by. New code imports the new paths; this table is the only
place the old ones are written. ``pyshade/__init__`` installs the finder first.
"""

from __future__ import annotations

import importlib
import importlib.abc
import importlib.machinery
import sys
from collections.abc import Sequence
from types import ModuleType

# old path -> new path; a package's submodules follow it (pyshade.model.rules ->
# pyshade.scene.model.rules).
MOVED: dict[str, str] = {
    "pyshade.model": "pyshade.scene.model",
    "pyshade.scene_file": "pyshade.scene.toml",
    "pyshade.assets": "pyshade.scene.assets",
    "pyshade.assets.model": "pyshade.scene.assets.asset",
    "pyshade.assets.materials": "pyshade.scene.assets.file_materials",
    "pyshade.assets.command": "pyshade.cli.model_file",
    "pyshade.meshes": "pyshade.scene.meshes",
    "pyshade.texels": "pyshade.scene.texels",
    "pyshade.materials": "pyshade.scene.named_materials",
    "pyshade.compat": "pyshade.scene.fixed_function",
    "pyshade.trimesh_scene": "pyshade.scene.from_trimesh",
    "pyshade.vectors": "pyshade.scene.vectors",
    "pyshade.frame": "pyshade.plan",
    "pyshade.culling": "pyshade.plan.culling",
    "pyshade.transparency": "pyshade.plan.draw_order",
    "pyshade.shaders": "pyshade.variant.source",
    "pyshade.switch_table": "pyshade.variant.switch_table",
    "pyshade.switch_kinds": "pyshade.variant.switch_kinds",
    "pyshade.variants": "pyshade.variant.report",
    "pyshade.context": "pyshade.gpu.context",
    "pyshade.osmesa": "pyshade.gpu.osmesa",
    "pyshade.devices": "pyshade.gpu.devices",
    "pyshade.egl_devices": "pyshade.gpu.egl_devices",
    "pyshade.blocks": "pyshade.gpu.std140",
    "pyshade.embedding": "pyshade.gpu.embedding",
    "pyshade.draw": "pyshade.render.draw",
    "pyshade.draw.execute": "pyshade.render.executor",
    "pyshade.draw.explain": "pyshade.render.explain",
    "pyshade.readback": "pyshade.render.readback",
    "pyshade.encode_pass": "pyshade.render.srgb_pass",
    "pyshade.views": "pyshade.render.views",
    "pyshade.glsl_eval": "pyshade.compare.glsl_eval",
    "pyshade.testing": "pyshade.compare.plugin",
    "pyshade.figures": "pyshade.compare.figures",
    "pyshade.files": "pyshade.outputs.atomic",
    "pyshade.encoding": "pyshade.outputs.encoding",
    "pyshade.notebook": "pyshade.outputs.notebook",
    "pyshade.jobs": "pyshade.batch.jobs",
    "pyshade.worker_devices": "pyshade.batch.worker_devices",
    "pyshade.dask_workers": "pyshade.batch.dask_workers",
    "pyshade.bench": "pyshade.trade",
    "pyshade.view": "pyshade.viewer",
    "pyshade.view.model": "pyshade.viewer.opened",
}


def new_path(old: str) -> str | None:
    """Where the module once imported as ``old`` lives now (None: it did not move)."""
    parts = old.split(".")
    for cut in range(len(parts), 1, -1):
        head = ".".join(parts[:cut])
        if head in MOVED:
            return ".".join([MOVED[head], *parts[cut:]])
    return None


class MovedModules(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    """Answers an old path with the module at its new one."""

    def __init__(self) -> None:
        self.own_specs: dict[str, importlib.machinery.ModuleSpec | None] = {}

    def find_spec(self, fullname: str, path: Sequence[str] | None,
                  target: ModuleType | None = None) -> importlib.machinery.ModuleSpec | None:
        new = new_path(fullname)
        if new is None:
            return None
        return importlib.machinery.ModuleSpec(fullname, self)

    def create_module(self, spec: importlib.machinery.ModuleSpec) -> ModuleType:
        module = importlib.import_module(new_path(spec.name) or spec.name)
        # The import system stamps the old path's spec on the module after this; its
        # own is put back in exec_module (reloads and pickling go by the new path).
        self.own_specs[module.__name__] = module.__spec__
        return module

    def exec_module(self, module: ModuleType) -> None:
        module.__spec__ = self.own_specs[module.__name__]


def install() -> None:
    """Put the finder first on ``sys.meta_path`` (once): before the path finder, which
    would otherwise load a moved package's submodules a second time under old names."""
    if not any(isinstance(finder, MovedModules) for finder in sys.meta_path):
        sys.meta_path.insert(0, MovedModules())
