"""The package's layout holds: every old import path answers with its module's new home,
the public paths import, and no module reaches into the Renderer's private members."""

from __future__ import annotations

import ast
import importlib
import re
import sys
import tomllib
from pathlib import Path

import pytest

from pyshade.moved import MOVED, new_path

ROOT = Path(__file__).resolve().parents[2]
PACKAGE = ROOT / "pyshade"

# What users import by name (README, docs/): each must import and hold these names.
PUBLIC = {
    "pyshade": ("render", "render_frame", "load_scene", "Renderer", "Frame", "show",
                "scene_from_trimesh", "shader_source", "save_png"),
    "pyshade.render": ("Renderer", "Frame", "OUTPUTS", "render", "render_frame",
                       "get_renderer", "save_png"),
    "pyshade.scene": ("Scene", "Camera", "Light", "Material", "SceneObject", "load_scene",
                      "scene_from_dict", "validate", "SceneError", "Mesh"),
    "pyshade.testing": ("assert_images_close", "glsl_function", "pyshade_renderer",
                        "assert_glsl_close", "ulp_error", "GlslTexture"),
    "pyshade.testing.strategies": ("vec3", "unit_vec3", "matrix", "colour", "batch",
                                   "check_against_twin"),
    "pyshade.outputs": ("save_outputs", "depth_millimetres"),
    "pyshade.batch": ("turntable", "render_batch"),
    "pyshade.compare": ("compare_images", "diff_heatmap"),
    "pyshade.compat": ("GLLight", "GLMaterial", "fixed_function_scene"),
    "pyshade.reference": (),
    "pyshade.errors": ("SceneError", "RenderError", "BackendError"),
}


@pytest.mark.parametrize("old", sorted(MOVED))
def test_an_old_path_is_the_same_module_as_its_new_home(old: str) -> None:
    moved = importlib.import_module(old)
    home = importlib.import_module(MOVED[old])
    assert moved is home
    assert home.__spec__ is not None and home.__spec__.name == MOVED[old]  # its own spec


def test_a_moved_package_brings_its_submodules_along() -> None:
    from pyshade.model.rules import Ranged
    from pyshade.scene.model.rules import Ranged as at_home

    assert Ranged is at_home
    catalogue = importlib.import_module("pyshade.model.catalogue")
    assert catalogue is sys.modules["pyshade.scene.model.catalogue"]
    assert new_path("pyshade.assets.gltf") == "pyshade.scene.assets.gltf"
    assert new_path("pyshade.render") is None  # not moved: a package of its own


def test_no_old_path_is_a_module_file_too() -> None:
    # An old path that were a file or package as well would load a second copy.
    for old in MOVED:
        relative = Path(*old.split("."))
        assert not (ROOT / relative.with_suffix(".py")).exists(), old
        assert not (ROOT / relative / "__init__.py").exists(), old


@pytest.mark.parametrize("module", sorted(PUBLIC))
def test_public_paths_import_with_their_names(module: str) -> None:
    imported = importlib.import_module(module)
    missing = [name for name in PUBLIC[module] if not hasattr(imported, name)]
    assert not missing, f"{module} lacks {missing}"


def test_the_pytest_plugin_entry_point_names_the_plugin() -> None:
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    plugin = project["entry-points"]["pytest11"]["pyshade"]
    assert importlib.import_module(plugin) is importlib.import_module("pyshade.testing")


def test_ls_pyshade_is_the_architecture_map() -> None:
    packages = sorted(p.name for p in PACKAGE.iterdir() if (p / "__init__.py").is_file())
    modules = sorted(p.name for p in PACKAGE.glob("*.py"))
    assert modules == ["__init__.py", "__main__.py", "errors.py", "moved.py"]
    page = (ROOT / "docs" / "architecture.md").read_text()
    mapped = set(re.findall(r"`pyshade/([a-z_]+)/`", page))
    assert sorted(mapped) == packages


def _private_renderer_uses(path: Path) -> list[str]:
    """``renderer._x`` / ``self.renderer._x`` / ``Renderer._x`` reads and writes."""
    found = []
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if not (isinstance(node, ast.Attribute) and node.attr.startswith("_")
                and not node.attr.startswith("__")):
            continue
        owner = node.value
        name = owner.attr if isinstance(owner, ast.Attribute) else getattr(owner, "id", "")
        if name.lower().endswith("renderer"):
            found.append(f"{path.relative_to(ROOT)}:{node.lineno}: {name}.{node.attr}")
    return found


def test_nothing_outside_the_renderer_touches_its_private_members() -> None:
    own = PACKAGE / "render" / "renderer.py"
    files = [p for top in ("pyshade", "tests", "benchmarks", "examples")
             for p in (ROOT / top).rglob("*.py") if p != own and ".venv" not in p.parts]
    found = [use for path in files for use in _private_renderer_uses(path)]
    assert not found, "\n".join(found)


def test_the_scan_sees_private_uses(tmp_path: Path) -> None:
    probe = tmp_path / "probe.py"
    probe.write_text("renderer._shadow_maps\nself.renderer._draw()\nRenderer._check(x)\n"
                     "renderer.caches\nrenderer.__class__\n")
    global ROOT
    saved, ROOT = ROOT, tmp_path
    try:
        assert [use.split(": ")[1] for use in _private_renderer_uses(probe)] == [
            "renderer._shadow_maps", "renderer._draw", "Renderer._check"]
    finally:
        ROOT = saved


def test_the_package_imports_none_of_its_old_paths() -> None:
    # New code imports new paths; the old ones are for code written before the move.
    for path in PACKAGE.rglob("*.py"):
        if path.name == "moved.py":
            continue
        for old in MOVED:
            assert not re.search(rf"(from|import) {re.escape(old)}\b", path.read_text()), \
                f"{path.relative_to(ROOT)} imports {old}"
