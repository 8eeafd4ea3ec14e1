"""Layering: production code does not import the NumPy twin (pyshade.reference).

The twin is the independent statement of what the shaders compute; production code that
used it would make the comparison lean on itself. Shared vector math lives in
pyshade.scene.vectors, which both sides import.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pyshade

PACKAGE = Path(pyshade.__file__).parent

# Modules that use the twin on purpose, with the reason.
TWIN_USERS = {
    "pyshade.reference": "the twin itself",
    "pyshade.compare.figures": "draws the GPU and the twin side by side",
    "pyshade.trade": "measures the GPU against the twin and the exact surfaces",
    "pyshade.cli": "`render --reference` renders with the twin on request",
}
# Not by design: twin modules production code still imports, named by what it takes and
# where that is to go. Empty: production code computes its own.
STILL_IMPORTED: dict[str, str] = {}


def _module_name(path: Path, root: Path = PACKAGE.parent) -> str:
    parts = path.relative_to(root).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _imported(path: Path, root: Path = PACKAGE.parent) -> set[str]:
    """Every module ``path`` imports, at the top or inside a function, made absolute
    (a ``from X import name`` also as ``X.name``: the name may be a submodule)."""
    module = _module_name(path, root)
    package = module if path.name == "__init__.py" else module.rpartition(".")[0]
    names = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = package.split(".")
            if node.level:
                base = base[:len(base) - node.level + 1]
            prefix = ".".join(base) if node.level else ""
            target = ".".join(p for p in (prefix, node.module or "") if p)
            names.add(target)
            names.update(f"{target}.{alias.name}" for alias in node.names)
    return names


def _twin_imports(path: Path, root: Path = PACKAGE.parent) -> list[str]:
    """The twin modules ``path`` imports, less those STILL_IMPORTED names."""
    return sorted(name for name in _imported(path, root)
                  if (name == "pyshade.reference" or name.startswith("pyshade.reference."))
                  and not any(name == m or name.startswith(m + ".") for m in STILL_IMPORTED))


def _allowed(module: str) -> bool:
    return any(module == user or module.startswith(user + ".") for user in TWIN_USERS)


def test_production_modules_do_not_import_the_twin() -> None:
    offenders = {_module_name(path): twin for path in sorted(PACKAGE.rglob("*.py"))
                 if (twin := _twin_imports(path)) and not _allowed(_module_name(path))}
    assert not offenders, (
        f"production modules import the NumPy twin: {offenders}; move the shared math to "
        "pyshade.scene.vectors (or another neutral module), or list the module in TWIN_USERS "
        "with the reason")


def test_the_scan_sees_relative_nested_and_absolute_imports(tmp_path: Path) -> None:
    package = tmp_path / "pyshade" / "gpu"
    package.mkdir(parents=True)
    probe = package / "probe.py"
    probe.write_text("from ..vectors import normalized\n"
                     "import pyshade.reference.raster\n"
                     "def later():\n"
                     "    from ..reference import lighting\n"
                     "    from ..reference.outputs import view_depth\n")
    assert _module_name(probe, tmp_path) == "pyshade.gpu.probe"
    assert _twin_imports(probe, tmp_path) == [
        "pyshade.reference", "pyshade.reference.lighting", "pyshade.reference.outputs",
        "pyshade.reference.outputs.view_depth", "pyshade.reference.raster"]
    assert "pyshade.vectors.normalized" in _imported(probe, tmp_path)
    assert not _allowed("pyshade.gpu.probe") and _allowed("pyshade.trade.measure")
