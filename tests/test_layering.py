"""Layering: production code does not import the NumPy twin (pyshade.reference).

The twin is the independent statement of what the shaders compute; production code that
used it would make the comparison lean on itself. Shared vector math lives in
pyshade.vectors, which both sides import.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pyshade

PACKAGE = Path(pyshade.__file__).parent

# Modules that use the twin on purpose, with the reason.
TWIN_USERS = {
    "pyshade.reference": "the twin itself",
    "pyshade.figures": "draws the GPU and the twin side by side",
    "pyshade.trade": "measures the GPU against the twin and the exact surfaces",
    "pyshade.cli": "`render --reference` renders with the twin on request",
    # Not by design: metric depth of the surface outputs is computed with the twin's
    # view_depth; the render-target code is to take its own.
    "pyshade.render": "view_depth of the surface outputs (to move out of the twin)",
    # Not by design: Environment.faces_texels decodes a cube map through the twin; texel
    # decoding is to get a module of its own.
    "pyshade.scene": "Environment.faces_texels (to move out of the twin)",
}


def _module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _imported(path: Path) -> set[str]:
    """Every module ``path`` imports, at the top or inside a function, made absolute."""
    module = _module_name(path)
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


def _allowed(module: str) -> bool:
    return any(module == user or module.startswith(user + ".") for user in TWIN_USERS)


def test_production_modules_do_not_import_the_twin() -> None:
    offenders = {}
    for path in sorted(PACKAGE.rglob("*.py")):
        module = _module_name(path)
        twin = sorted(name for name in _imported(path)
                      if name == "pyshade.reference" or name.startswith("pyshade.reference."))
        if twin and not _allowed(module):
            offenders[module] = twin
    assert not offenders, (
        f"production modules import the NumPy twin: {offenders}; move the shared math to "
        "pyshade.vectors (or another neutral module), or list the module in TWIN_USERS "
        "with the reason")


def test_the_scan_sees_relative_and_nested_imports() -> None:
    """The scanner resolves ``from .reference...`` and imports inside functions."""
    assert "pyshade.reference.image" in _imported(PACKAGE / "cli.py")  # inside a function
    assert "pyshade.vectors" in _imported(PACKAGE / "blocks.py")
    assert "pyshade.vectors" in _imported(PACKAGE / "reference" / "lighting.py")  # `..vectors`
    assert not _allowed("pyshade.blocks") and _allowed("pyshade.trade.measure")
