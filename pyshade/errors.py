"""The errors pyshade raises: one class per kind of mistake, each message naming the fix."""

from __future__ import annotations

import difflib
from collections.abc import Iterable


def did_you_mean(name: str, allowed: Iterable[str]) -> str:
    """``"; did you mean 'x'?"`` for the allowed name closest to ``name`` (difflib's ratio of
    at least 0.6, case ignored), else ``""``: the hint every unknown-name error ends with."""
    choices = {choice.lower(): choice for choice in allowed}
    close = difflib.get_close_matches(name.lower(), sorted(choices), n=1)
    return f"; did you mean {choices[close[0]]!r}?" if close else ""


class PyshadeError(Exception):
    """Base class of every error pyshade raises on purpose."""


class SceneError(PyshadeError, ValueError):
    """A scene breaks a scene rule, whether it was read from a file or a dict or built in
    code (:func:`pyshade.scene.model.validate`): the message names the source, the scene file's
    key path and the fix."""

    def __init__(self, source: str, key: str, problem: str, allowed: str | None = None) -> None:
        self.source = source
        self.key = key
        self.problem = problem
        self.allowed = allowed
        text = f"{source}: {key}: {problem}"
        if allowed:
            text += f" (allowed: {allowed})"
        super().__init__(text)

    def __reduce__(self) -> tuple[type, tuple[str, str, str, str | None]]:
        # Rebuilt from its fields, so it crosses process boundaries (batch workers).
        return (type(self), (self.source, self.key, self.problem, self.allowed))


class MeshError(PyshadeError, ValueError):
    """A mesh cannot be used: missing file, unreadable, empty, or NaN/Inf coordinates."""


class BackendError(PyshadeError, RuntimeError):
    """No headless OpenGL context could be created; the message lists each attempt."""


class RenderError(PyshadeError, ValueError):
    """A render request the GL driver cannot honour (for example an impossible image size)."""


class ShaderCompileError(PyshadeError, RuntimeError):
    """GLSL failed to compile; lines are reported in the original shader files."""


class UnknownNameError(PyshadeError, KeyError, ValueError):
    """A public function was given a name it does not know (a material, a shading model):
    the message names the argument, lists the allowed values and suggests the closest.
    A KeyError too, as a lookup by name raised before."""

    def __init__(self, what: str, name: object, allowed: Iterable[str]) -> None:
        self.what = what
        self.name = name
        self.allowed = tuple(allowed)
        hint = did_you_mean(name, self.allowed) if isinstance(name, str) else ""
        self.text = (f"unknown {what} {name!r}{hint} (allowed: "
                     f"{', '.join(map(repr, self.allowed))})")
        super().__init__(self.text)

    def __str__(self) -> str:
        # KeyError's own str() would print the message quoted, as a repr.
        return self.text

    def __reduce__(self) -> tuple[type, tuple[str, object, tuple[str, ...]]]:
        return (type(self), (self.what, self.name, self.allowed))
