"""What ``pyshade view`` opens: a scene file, or a mesh file made into a scene."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

from ..errors import MeshError, SceneError
from ..scene import Scene, load_scene

MESH_SUFFIXES = (".obj", ".glb", ".gltf", ".ply", ".stl", ".off")


def load_view_source(path: Path) -> Scene:
    """A TOML scene as ``load_scene`` reads it, or a mesh file as :func:`scene_of_mesh_file`
    makes it; any other suffix is a :class:`SceneError` naming the ones accepted."""
    suffix = path.suffix.lower()
    if suffix == ".toml":
        return load_scene(path)
    if suffix in MESH_SUFFIXES:
        return scene_of_mesh_file(path)
    raise SceneError(str(path), "file", f"cannot open a {suffix or 'suffix-less'} file",
                     ".toml, " + ", ".join(MESH_SUFFIXES))


def scene_of_mesh_file(path: Path) -> Scene:
    """The one place a mesh file becomes a scene (swap it for a richer importer here):
    trimesh reads the file with its node transforms and materials, and
    ``scene_from_trimesh`` frames it with a camera and lights."""
    if not path.is_file():
        raise MeshError(f"mesh file {str(path)!r} does not exist; check the path")
    import trimesh  # here, not at the top: its import costs 0.8 s

    from ..trimesh_scene import scene_from_trimesh

    try:
        loaded = trimesh.load(str(path))
    except Exception as exc:  # trimesh raises many kinds; each means "cannot read this file"
        raise MeshError(f"mesh file {str(path)!r} could not be read by trimesh: "
                        f"{type(exc).__name__}: {exc}") from None
    if not isinstance(loaded, trimesh.Scene | trimesh.Trimesh):
        raise MeshError(f"mesh file {str(path)!r} holds no triangles (trimesh read a "
                        f"{type(loaded).__name__}); export a triangle mesh")
    return replace(scene_from_trimesh(loaded), source=str(path))
