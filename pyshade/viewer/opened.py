"""What ``pyshade view`` opens: a scene file, or a mesh file made into a scene."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

from ..scene import Scene, load_scene
from ..scene.files import is_model_file

MESH_SUFFIXES = (".obj", ".glb", ".gltf", ".ply", ".stl", ".off")  # the built-in ones


def load_view_source(path: Path) -> Scene:
    """A TOML scene as ``load_scene`` reads it, or a mesh file as :func:`scene_of_mesh_file`
    makes it; any other suffix is a :class:`SceneError` naming the ones accepted."""
    if is_model_file(path):
        return scene_of_mesh_file(path)
    return load_scene(path)  # a scene file, or the error listing what is read


def scene_of_mesh_file(path: Path) -> Scene:
    """The one place a mesh file becomes a scene: read by :mod:`pyshade.scene.assets` as the file
    says (normals, materials, textures, vertex colours, node placement, one object per
    part), with the file's camera and lights, else a camera framing it and the key, fill
    and back light, as ``pyshade render MODEL`` draws it (docs/mesh-files.md)."""
    from ..scene.assets import load_asset
    from ..scene.assets.compose import asset_scene

    return replace(asset_scene(load_asset(path)), source=str(path))
