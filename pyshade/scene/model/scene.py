"""The scene: cameras, lights, objects and the render settings one image needs."""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Literal

import numpy as np
import numpy.typing as npt

from .camera import Camera
from .light import Light
from .objects import SceneObject, Transform, mirror_plane
from .rules import COLOR, Boolean, Choice, Rgba, ruled
from .texture import Environment, matrix3
from .types import ENCODINGS, LIGHTING_MODES, VIEWERS, Lighting, Vec3

# Rec. 709 luminance of linear RGB: the single intensity of achromatic mode.
LUMINANCE = (0.2126, 0.7152, 0.0722)


def grey(color: Vec3) -> Vec3:
    """The luminance Y = 0.2126 R + 0.7152 G + 0.0722 B, as (Y, Y, Y)."""
    y = sum(w * c for w, c in zip(LUMINANCE, color, strict=True))
    return (y, y, y)


@dataclass(frozen=True)
class Scene:
    """Everything one image needs. ``background`` is RGBA; colours are linear.

    The render settings (``global_ambient`` ... ``output_encoding``) are a scene file's
    ``[render]`` table."""

    camera: Camera = field(default_factory=Camera)
    lights: tuple[Light, ...] = ()
    objects: tuple[SceneObject, ...] = ()
    global_ambient: Vec3 = ruled((0.0, 0.0, 0.0), COLOR)
    background: tuple[float, float, float, float] = ruled((0.0, 0.0, 0.0, 0.0), Rgba())
    viewer: Literal["local", "infinite"] = ruled("local", Choice(VIEWERS))
    two_sided: bool = ruled(False, Boolean())
    gated_specular: bool = ruled(True, Boolean())
    achromatic: bool = ruled(False, Boolean())
    lighting: Lighting = ruled("pyshade", Choice(LIGHTING_MODES))
    separate_specular: bool = ruled(False, Boolean())
    source: str = "<scene>"
    cameras: tuple[Camera, ...] = ()  # more views of the scene, besides ``camera``
    environment: Environment | None = None
    # How 8-bit and 16-bit images encode the linear intensities: "linear" writes
    # round(clamp(I) * 255); "srgb" applies IEC 61966-2-1's transfer function first.
    # The default of render(encoding=...), checked with that argument when rendering.
    output_encoding: Literal["linear", "srgb"] = ruled("linear", Choice(ENCODINGS),
                                                       in_code=False)

    def two_sided_for(self, obj: SceneObject) -> bool:
        """Two-sided lighting for ``obj``: its own ``two_sided``, else the scene's."""
        return self.two_sided if obj.two_sided is None else obj.two_sided

    def views(self) -> tuple[Camera, ...]:
        """Every camera of the scene, ``camera`` first."""
        return (self.camera, *self.cameras)

    def seen_by(self, camera: Camera) -> Scene:
        """The scene drawn from ``camera``: ``replace(self, camera=camera, cameras=())``.

        Built by copying the fields rather than through ``replace``, which runs the
        generated ``__init__`` over all of Scene's fields (a tenth of a dataset view's
        Python); Scene has no ``__post_init__`` and keeps no derived state, so the two
        are equal field for field (tests/scene/test_seen_by.py)."""
        seen = object.__new__(Scene)
        fields = seen.__dict__
        fields.update(self.__dict__)
        fields["camera"] = camera
        fields["cameras"] = ()
        return seen

    def prepared(self) -> Scene:
        """The scene as the renderers draw it: in achromatic mode every colour becomes
        its luminance, so the equation runs on a single intensity (in all channels)."""
        if not self.achromatic:
            return self
        lights = tuple(replace(light, ambient=grey(light.ambient), diffuse=grey(light.diffuse),
                               specular=grey(light.specular)) for light in self.lights)
        objects = tuple(replace(obj, material=replace(
            obj.material, diffuse=grey(obj.material.diffuse),
            ambient=grey(obj.material.rho_a), specular=grey(obj.material.specular),
            emission=grey(obj.material.emission),
            vertex_color_specular=grey(obj.material.vertex_color_specular)),
            edge_color=None if obj.edge_color is None else grey(obj.edge_color))
            for obj in self.objects)
        return replace(self, lights=lights, objects=objects,
                       global_ambient=grey(self.global_ambient), achromatic=False)

    def with_size(self, size: tuple[int, int]) -> Scene:
        return replace(self, camera=replace(self.camera, size=size))

    def total_global_ambient(self) -> npt.NDArray[np.float64]:
        """global_ambient plus the La of every ambient-type light."""
        total = np.array(self.global_ambient, dtype=np.float64)
        for light in self.lights:
            if light.type == "ambient":
                total += light.ambient
        return total

    def directed_lights(self) -> tuple[Light, ...]:
        """The lights with a direction or position (all but ambient-type lights)."""
        return tuple(light for light in self.lights if light.type != "ambient")

    def mirror_index(self) -> int | None:
        """The index of the planar mirror among ``objects``, or None."""
        mirrors = [i for i, o in enumerate(self.objects)
                   if o.material.mirror and o.material.reflectivity > 0]
        return mirrors[0] if mirrors else None

    def mirrored(self) -> tuple[Scene, npt.NDArray[np.float64]]:
        """What the mirror shows, and the plane that bounds it.

        Every other object and every light reflected in the mirror's plane n.x + d = 0
        (n toward the camera), x' = x - 2 (n.x + d) n; the camera stays. Seen from the
        camera, a reflected point is lit exactly as the real point seen from the camera's
        mirror image, which is what the mirror shows. Returns that scene and the plane
        (4,) -(n, d) that keeps what lies behind the mirror after reflection: the real
        scene in front of it (the GPU clips by it, gl_ClipDistance[0] >= 0).
        """
        index = self.mirror_index()
        if index is None:
            raise ValueError("the scene has no mirror (a material with mirror = true)")
        n, d = mirror_plane(self.objects[index], self.camera.eye)
        reflect = np.eye(4)
        reflect[:3, :3] -= 2.0 * np.outer(n, n)
        reflect[:3, 3] = -2.0 * d * n
        objects = tuple(replace(o, transform=Transform.from_matrix(reflect @ o.transform.matrix()))
                        for i, o in enumerate(self.objects) if i != index)

        def point(p: Vec3) -> Vec3:
            x = reflect[:3, :3] @ np.asarray(p, np.float64) + reflect[:3, 3]
            return (float(x[0]), float(x[1]), float(x[2]))

        def direction(v: Vec3) -> Vec3:
            x = reflect[:3, :3] @ np.asarray(v, np.float64)
            return (float(x[0]), float(x[1]), float(x[2]))

        lights = tuple(replace(light, position=point(light.position),
                               direction=direction(light.direction)) for light in self.lights)
        plane = -np.array([*n, d])
        environment = self.environment
        if environment is not None:  # a reflected ray r' is the real ray reflect @ r'
            environment = replace(environment, orientation=matrix3(
                np.asarray(environment.orientation) @ reflect[:3, :3]))
        return replace(self, objects=objects, lights=lights, cameras=(),
                       environment=environment), plane
