"""One check for a whole scene, however it was made: :func:`validate`.

It holds each camera, light, object, material, texture and the render settings to the
rules declared beside their fields (:mod:`.rules`), then the rules that span the scene:
reflections need Phong shading and an environment, one flat planar mirror, at most four
shadow-casting lights, unique camera names, and OpenGL 2.1's limits in compatibility mode.
Key paths are a scene file's (``objects[2].material.shininess``, ``lights[0].cutoff``,
``render.background``), indexed by position in the scene's tuples.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, Protocol

from ...errors import SceneError
from .camera import Camera, check_camera
from .gl21 import GL_SHININESS, GL_SPOT_EXPONENT
from .light import Light, check_light
from .objects import SceneObject, check_object, mirror_plane
from .rules import check_fields
from .scene import Scene
from .texture import Environment, check_environment
from .types import GL21_SHADING, MAX_SHADOW_LIGHTS


class PartChecks(Protocol):
    """A memo of parts that passed their checks (pyshade.scene.checked_parts)."""

    def check_once(self, check: Callable[[Any, str, str], None], part: Any, source: str,
                   prefix: str) -> None:
        """``check(part, source, prefix)`` unless this very part passed it already."""


class _Always:
    def check_once(self, check: Callable[[Any, str, str], None], part: Any, source: str,
                   prefix: str) -> None:
        check(part, source, prefix)


def validate(scene: Scene, source: str | None = None, *, parts: PartChecks | None = None
             ) -> None:
    """Raise :class:`SceneError` naming the first rule ``scene`` breaks (``source``
    names the scene in the message; default ``scene.source``). ``parts``: a memo that
    lets a light, object or environment that already passed under this source and key
    skip its own checks (the renderer's, for the many views of one scene); the rules
    that span the scene always run."""
    source = scene.source if source is None else source
    _check_parts(scene, source, _Always() if parts is None else parts)
    _check_cameras(scene, source)
    _check_reflections(scene, source)
    casting = [i for i, light in enumerate(scene.lights) if light.casts_shadows]
    if len(casting) > MAX_SHADOW_LIGHTS:
        raise SceneError(source, f"lights[{casting[MAX_SHADOW_LIGHTS]}].casts_shadows",
                         "at most four lights cast shadows in one scene")
    if scene.lighting == "gl21":
        _check_gl21(scene, source)
    elif scene.separate_specular:
        raise SceneError(source, "render.separate_specular", "applies to lighting = \"gl21\" "
                         "(GL_SEPARATE_SPECULAR_COLOR) only")


def validate_view(scene: Scene, camera: Camera, source: str | None = None) -> None:
    """Raise what ``validate(scene.seen_by(camera))`` raises, for a ``scene`` that passed
    :func:`validate` already: only the rules a camera can break run, the camera's own (as
    ``camera``, the key a single render reports). The camera-name rule holds for the one
    camera of ``seen_by``; the planar mirror's rule reads the eye only to orient the plane
    (its one failure, a mirror that is not flat, is the mirror's); every other rule reads
    parts that ``seen_by`` keeps as they were (lights, objects, environment, the [render]
    settings), so the earlier pass of ``scene`` answers for them."""
    source = scene.source if source is None else source
    if not isinstance(camera, Camera):
        raise SceneError(source, "camera", f"must be a Camera, got {type(camera).__name__}")
    check_camera(camera, source, "camera")


def _check_parts(scene: Scene, source: str, parts: PartChecks) -> None:
    """Every part on its own: cameras, lights, objects, the [render] settings."""
    views = scene.views()
    for i, camera in enumerate(views):
        prefix = f"cameras[{i}]" if scene.cameras else "camera"
        if not isinstance(camera, Camera):
            raise SceneError(source, prefix, f"must be a Camera, got {type(camera).__name__}")
        check_camera(camera, source, prefix)
    for j, light in enumerate(scene.lights):
        if not isinstance(light, Light):
            raise SceneError(source, f"lights[{j}]", f"must be a Light, got "
                             f"{type(light).__name__}")
        parts.check_once(check_light, light, source, f"lights[{j}]")
    for i, obj in enumerate(scene.objects):
        if not isinstance(obj, SceneObject):
            raise SceneError(source, f"objects[{i}]", f"must be a SceneObject, got "
                             f"{type(obj).__name__}")
        parts.check_once(check_object, obj, source, f"objects[{i}]")
    check_fields(scene, source, "render")
    if scene.environment is not None:
        if not isinstance(scene.environment, Environment):
            raise SceneError(source, "render.environment", "must be an Environment, got "
                             f"{type(scene.environment).__name__}")
        parts.check_once(check_environment, scene.environment, source, "render.environment")


def _check_cameras(scene: Scene, source: str) -> None:
    names = [camera.name for camera in scene.views()]
    for i, name in enumerate(names):
        if names.index(name) != i:
            raise SceneError(source, f"cameras[{i}].name", f"{name!r} is used twice; camera "
                             "names must be unique (they name the output files)")


def _check_reflections(scene: Scene, source: str) -> None:
    """Reflections are per fragment (Phong shading); one planar mirror, flat; environment
    reflections need an environment."""
    objects = scene.objects
    reflective = [i for i, o in enumerate(objects) if o.material.reflectivity > 0]
    for i in reflective:
        if objects[i].shading != "phong":
            raise SceneError(source, f"objects[{i}].material.reflectivity", "reflections are "
                             "looked up per fragment: this object needs shading = \"phong\"")
    mirrors = [i for i in reflective if objects[i].material.mirror]
    reflective = [i for i in reflective if i not in mirrors]
    if len(mirrors) > 1:
        raise SceneError(source, f"objects[{mirrors[1]}].material.mirror", "one planar mirror "
                         "per scene (each would need its own pass, and mirrors in mirrors)")
    if mirrors:
        try:
            mirror_plane(objects[mirrors[0]], scene.camera.eye)
        except ValueError as exc:
            raise SceneError(source, f"objects[{mirrors[0]}].mesh", str(exc)) from None
    if reflective and scene.environment is None:
        raise SceneError(source, "render.environment", "is missing: reflective materials "
                         "need one", "\"sky\", { sky = [...] }, { faces = [6 images] }, "
                         "{ equirect = \"image\" }")


_GL21_OFF = "compatibility mode draws GL 2.1's opaque fixed-function material only; use " \
    "lighting = \"pyshade\" for it"


def _check_gl21_object(obj: SceneObject, source: str, prefix: str) -> None:
    if obj.shading not in GL21_SHADING:
        raise SceneError(source, f"{prefix}.shading", f"is {obj.shading!r}; lighting = "
                         "\"gl21\" reproduces fixed-function Gouraud shading (glShadeModel "
                         "GL_SMOOTH) and GL_FLAT", ", ".join(GL21_SHADING))
    material = obj.material
    if material.shininess > (GL_SHININESS.high or 0):
        raise SceneError(source, f"{prefix}.material.shininess", f"{float(material.shininess)} is "
                         "outside GL_SHININESS's range", GL_SHININESS.span())
    if material.fresnel:
        raise SceneError(source, f"{prefix}.material.fresnel",
                         "GL 2.1's fixed function has no Fresnel term")
    if obj.mesh.colors is not None:
        raise SceneError(source, f"{prefix}.mesh", "has vertex colours, which compatibility "
                         "mode does not draw (GL 2.1's GL_COLOR_MATERIAL replaces the "
                         "material's colour instead of multiplying it); use lighting = "
                         "\"pyshade\"")
    for name, off in (("opacity", material.opacity == 1.0),
                      ("alpha_mode", material.alpha_mode == "opaque"),
                      ("unlit", not material.unlit),
                      ("emission_texture", material.emission_texture is None),
                      ("specular_texture", material.specular_texture is None),
                      ("opacity_texture", material.opacity_texture is None)):
        if not off:
            raise SceneError(source, f"{prefix}.material.{name}", _GL21_OFF)


def _check_gl21(scene: Scene, source: str) -> None:
    """GL 2.1's own limits, which compatibility mode keeps."""
    for i, obj in enumerate(scene.objects):
        _check_gl21_object(obj, source, f"objects[{i}]")
    for j, light in enumerate(scene.lights):
        if light.casts_shadows:
            raise SceneError(source, f"lights[{j}].casts_shadows", "GL 2.1's fixed "
                             "function has no shadow maps")
        if light.type == "spot":
            GL_SPOT_EXPONENT.check(source, f"lights[{j}].spot_exponent", light.spot_exponent)
    for i, obj in enumerate(scene.objects):
        texture = obj.material.texture
        if texture is not None and texture.modulate_specular:
            raise SceneError(source, f"objects[{i}].material.texture.modulate_specular",
                             "GL_MODULATE textures the primary colour; whether specular is "
                             "textured follows separate_specular (GL_SEPARATE_SPECULAR_COLOR)")

