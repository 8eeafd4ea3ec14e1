"""Which scenes the trade can measure: its exact reference draws the classic equation on
local surfaces only, so a scene that holds more than that has nothing true to be measured
against, and is refused by name rather than scored against a picture that lacks it."""

from __future__ import annotations

from ..errors import PyshadeError
from ..scene import Scene


def unmeasurable_reason(scene: Scene) -> str | None:
    """Why the trade's reference cannot draw ``scene`` (and where it is checked instead),
    or None when it can: gl21 lighting (fixed-function GL) and reflections (environment
    or planar mirror) are not in the exact ray-cast reference."""
    if scene.lighting == "gl21":
        return ("lighting = gl21 reproduces fixed-function GL, held to Mesa's own by "
                "tests/features/test_compat_against_mesa.py")
    reflecting = [f"objects[{index}] {obj.name!r}" for index, obj in enumerate(scene.objects)
                  if obj.material.reflectivity > 0]
    if reflecting:
        # The exact ray-cast reference has no environment map and no mirror pass.
        return (f"reflections ({', '.join(reflecting)}) are checked by "
                "tests/features/test_reflections.py and tests/features/test_mirror.py")
    return None


def require_measurable(scene: Scene, what: str = "max_error") -> None:
    """Raise, naming the scene and why, when the trade cannot measure ``scene``."""
    reason = unmeasurable_reason(scene)
    if reason is not None:
        raise PyshadeError(f"{scene.source or 'scene'}: {what} cannot measure this scene "
                           f"(the exact reference cannot draw it): {reason}; render it "
                           f"without {what}")
