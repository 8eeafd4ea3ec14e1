"""One point in the space of quality knobs, and how it changes a scene."""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Literal

from ..render.renderer import OutputType
from ..scene import Scene, Shading, TextureFilter

# "scene": each object keeps the specular model its scene gives it (scenes that mix them).
SpecularModel = Literal["phong", "blinn", "scene"]
TARGET_NAMES = {"uint8": "RGBA8", "float16": "RGBA16F", "float32": "RGBA32F"}


@dataclass(frozen=True)
class Setting:
    """A value for every knob; ``None`` keeps the scene's own choice for that knob.

    ``shadow_pcf`` is the PCF kernel's side (1 = no filtering: one depth comparison).
    """

    shading: Shading | None = None
    specular_model: SpecularModel | None = None
    segments: tuple[int, int] | None = None
    dtype: OutputType = "uint8"
    samples: int = 0
    shadow_map_size: int | None = None
    shadow_pcf: int | None = None
    texture_filter: TextureFilter | None = None

    def label(self) -> str:
        """Every knob this setting fixes, in words: "gouraud, blinn specular, ..."."""
        parts: list[str] = []
        if self.shading:
            parts.append(self.shading)
        if self.specular_model == "scene":
            parts.append("scene's specular models")
        elif self.specular_model:
            parts.append(f"{self.specular_model} specular")
        if self.segments:
            parts.append(f"segments {self.segments[0]}x{self.segments[1]}")
        parts.append(TARGET_NAMES[self.dtype])
        parts.append(f"MSAA {self.samples}" if self.samples else "no MSAA")
        if self.shadow_map_size:
            parts.append(f"shadow map {self.shadow_map_size}")
        if self.shadow_pcf:
            parts.append("no PCF" if self.shadow_pcf == 1 else
                         f"PCF {self.shadow_pcf}x{self.shadow_pcf}")
        if self.texture_filter:
            parts.append(f"{self.texture_filter} textures")
        return ", ".join(parts)

    def short_label(self) -> str:
        """A few characters per knob, for labels on a plot: "G 32x16 M4"."""
        parts: list[str] = []
        if self.shading:
            parts.append(self.shading[0].upper())
        if self.specular_model:
            parts.append({"blinn": "bl", "phong": "ph", "scene": "sc"}[self.specular_model])
        if self.segments:
            parts.append(f"{self.segments[0]}x{self.segments[1]}")
        if self.dtype != "uint8":
            parts.append(TARGET_NAMES[self.dtype][4:])
        if self.samples:
            parts.append(f"M{self.samples}")
        if self.shadow_map_size:
            parts.append(f"S{self.shadow_map_size}")
        if self.shadow_pcf:
            parts.append(f"P{self.shadow_pcf}")
        if self.texture_filter:
            parts.append(self.texture_filter[:3])
        return " ".join(parts)

    def apply(self, scene: Scene) -> Scene:
        """The scene with this setting's shading, specular model, tessellation of the
        built-in sphere and torus, shadow maps and texture filtering."""
        objects = []
        for obj in scene.objects:
            if self.shading:
                obj = replace(obj, shading=self.shading)
            material = obj.material
            if self.specular_model in ("phong", "blinn"):
                material = replace(material, specular_model=self.specular_model)
            if self.texture_filter and material.texture is not None:
                material = replace(material, texture=replace(material.texture,
                                                             filter=self.texture_filter))
            obj = replace(obj, material=material)
            shape = obj.mesh.shape
            if self.segments and shape is not None and shape.kind in ("sphere", "torus"):
                obj = replace(obj, mesh=shape.tessellate(self.segments))
            objects.append(obj)
        lights = []
        for light in scene.lights:
            if light.casts_shadows and self.shadow_map_size:
                light = replace(light, shadow_map_size=self.shadow_map_size)
            if light.casts_shadows and self.shadow_pcf:
                light = replace(light, shadow_filter="none" if self.shadow_pcf == 1 else "pcf",
                                shadow_pcf=self.shadow_pcf)
            lights.append(light)
        return replace(scene, objects=tuple(objects), lights=tuple(lights))
