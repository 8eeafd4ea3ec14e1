"""The errors pyshade raises: one class per kind of mistake, each message naming the fix."""

from __future__ import annotations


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
