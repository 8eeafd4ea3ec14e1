"""Compatibility mode: OpenGL 1.x/2.x fixed-function lighting parameters, GL's defaults.

Code ported from legacy GL keeps its look: :func:`fixed_function_scene` takes glLight,
glMaterial and glLightModel parameters under their GL names and returns a scene with
``lighting = "gl21"``, which renders with the OpenGL 2.1 specification's lighting
equation (section 2.14.1, ``shaders/lighting/gl21_light_sum.glsl``), Gouraud shading
(glShadeModel(GL_SMOOTH)) or GL_FLAT (``shade_model="flat"``: the provoking, last,
vertex's lit colour over the whole triangle), per-vertex colour clamping, the front or
back colour chosen by winding, and GL_SEPARATE_SPECULAR_COLOR on request.

Light positions and spot directions are taken in world coordinates, as if glLight was
called right after the viewing transform was loaded (the usual idiom); pass
``eye_space=True`` for lights given in eye coordinates (a headlight).

>>> from pyshade import meshes
>>> from pyshade.scene.fixed_function import GLLight, GLMaterial, fixed_function_scene
>>> scene = fixed_function_scene([GLLight(position=(0, 0, 1, 0))],
...                              [(meshes.sphere(1.0, (16, 8)), GLMaterial())])
>>> scene.lighting, scene.objects[0].shading, scene.global_ambient
('gl21', 'gouraud', (0.2, 0.2, 0.2))
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np

from .meshes import Mesh
from .model import (
    Camera,
    Light,
    Material,
    Scene,
    SceneObject,
    Transform,
    Vec3,
    gl21_light,
    validate,
)

Vec4 = tuple[float, float, float, float]


@dataclass(frozen=True)
class GLLight:
    """glLight parameters; ``None`` colours take GL's default (white for light 0)."""

    position: Vec4 = (0.0, 0.0, 1.0, 0.0)        # GL_POSITION; w = 0: directional
    ambient: Vec3 = (0.0, 0.0, 0.0)              # GL_AMBIENT
    diffuse: Vec3 | None = None                  # GL_DIFFUSE
    specular: Vec3 | None = None                 # GL_SPECULAR
    spot_direction: Vec3 = (0.0, 0.0, -1.0)      # GL_SPOT_DIRECTION
    spot_exponent: float = 0.0                   # GL_SPOT_EXPONENT, 0..128
    spot_cutoff: float = 180.0                   # GL_SPOT_CUTOFF, 0..90 or 180
    constant_attenuation: float = 1.0
    linear_attenuation: float = 0.0
    quadratic_attenuation: float = 0.0
    eye_space: bool = False

    def to_light(self, index: int, camera: Camera) -> Light:
        position = np.array(self.position, np.float64)
        direction = np.array(self.spot_direction, np.float64)
        if self.eye_space:  # eye -> world: the inverse of the (rigid) view matrix
            to_world = np.linalg.inv(camera.view_matrix())
            position = to_world @ position
            direction = to_world[:3, :3] @ direction
        return gl21_light(f"GL_LIGHT{index}", f"lights[{index}]", index, position=tuple(position),
                          ambient=self.ambient, diffuse=self.diffuse, specular=self.specular,
                          spot_direction=tuple(direction), spot_exponent=self.spot_exponent,
                          spot_cutoff=self.spot_cutoff,
                          attenuation=(self.constant_attenuation, self.linear_attenuation,
                                       self.quadratic_attenuation))


@dataclass(frozen=True)
class GLMaterial:
    """glMaterial parameters (front and back alike), with GL's defaults."""

    ambient: Vec3 = (0.2, 0.2, 0.2)
    diffuse: Vec3 = (0.8, 0.8, 0.8)
    specular: Vec3 = (0.0, 0.0, 0.0)
    emission: Vec3 = (0.0, 0.0, 0.0)
    shininess: float = 0.0  # 0..128

    def to_material(self) -> Material:
        """The material; its GL_SHININESS range (0..128) is held by the scene's check."""
        return Material(diffuse=self.diffuse, ambient=self.ambient, specular=self.specular,
                        emission=self.emission, shininess=self.shininess)


@dataclass(frozen=True)
class GLLightModel:
    """glLightModel parameters, with GL's defaults."""

    ambient: Vec3 = (0.2, 0.2, 0.2)          # GL_LIGHT_MODEL_AMBIENT
    local_viewer: bool = False               # GL_LIGHT_MODEL_LOCAL_VIEWER
    two_side: bool = False                   # GL_LIGHT_MODEL_TWO_SIDE
    color_control: Literal["single_color", "separate_specular_color"] = "single_color"


def fixed_function_scene(
    lights: Sequence[GLLight],
    objects: Sequence[tuple[Mesh, GLMaterial] | tuple[Mesh, GLMaterial, Transform]],
    model: GLLightModel | None = None,
    camera: Camera | None = None,
    background: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0),
    shade_model: Literal["smooth", "flat"] = "smooth",
) -> Scene:
    """A scene lit the way OpenGL 2.1's fixed function lights it (GL_LIGHTi in order),
    shaded as glShadeModel(GL_SMOOTH) or (``shade_model="flat"``) GL_FLAT."""
    if shade_model not in ("smooth", "flat"):
        raise ValueError(f"shade_model must be 'smooth' (GL_SMOOTH) or 'flat' (GL_FLAT), "
                         f"got {shade_model!r}")
    model = model or GLLightModel()
    camera = camera or Camera()
    if len(lights) > 8:
        raise ValueError(f"{len(lights)} lights given; fixed-function GL guarantees 8")
    scene_objects = []
    for index, item in enumerate(objects):
        mesh, material = item[0], item[1]
        transform = item[2] if len(item) == 3 else Transform()  # type: ignore[misc]
        scene_objects.append(SceneObject(mesh, material.to_material(), transform,
                                         shading="gouraud" if shade_model == "smooth"
                                         else "flat", name=f"object {index}"))
    scene = Scene(
        camera=camera,
        lights=tuple(light.to_light(i, camera) for i, light in enumerate(lights)),
        objects=tuple(scene_objects),
        global_ambient=model.ambient,
        background=background,
        viewer="local" if model.local_viewer else "infinite",
        two_sided=model.two_side,
        lighting="gl21",
        separate_specular=model.color_control == "separate_specular_color",
        source="<fixed function>",
    )
    validate(scene)
    return scene


__all__ = ["GLLight", "GLLightModel", "GLMaterial", "fixed_function_scene"]
