"""Shading-only comparison: the NumPy twin evaluated on the GPU's own per-pixel inputs."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from pyshade.reference import lighting as ref
from pyshade.reference import texture as tex
from pyshade.reference.environment import environment_reflection
from pyshade.render import Frame
from pyshade.scene import Scene
from pyshade.texels import environment_faces


def twin_image(scene: Scene, frame: Frame) -> npt.NDArray[np.float64]:
    """Float64 RGBA image: the lighting equation at each covered pixel's P and m."""
    assert frame.position is not None and frame.normal is not None
    assert frame.object_id is not None
    height, width = frame.object_id.shape
    scene = scene.prepared()
    image = np.zeros((height, width, 4), np.float64)
    image[...] = scene.background
    camera = scene.camera
    for index, obj in enumerate(scene.objects):
        covered = frame.object_id == index + 1
        if not covered.any():
            continue
        P = frame.position[covered].astype(np.float64)
        m = frame.normal[covered].astype(np.float64)
        material = obj.material
        if material.texture is not None and frame.uv is not None and obj.shading == "phong":
            uv = frame.uv.astype(np.float64)
            lod = tex.level_of_detail(material.texture, uv, covered)[covered]
            texel = tex.sample_texture(material.texture, uv[covered], lod)
            material = tex.textured_material(material, texel)
        v = ref.view_vector(P, camera.eye, camera.view_direction(),
                            infinite_viewer=scene.viewer == "infinite")
        lights = scene.directed_lights()
        visibility = None
        if frame.visibility is not None and any(light.casts_shadows for light in lights):
            # The GPU's own visibility of the (one) shadow-casting light: the lighting
            # is checked here, the shadow map against exact shadows elsewhere.
            first = next(i for i, light in enumerate(lights) if light.casts_shadows)
            visibility = [1.0] * len(lights)
            visibility[first] = frame.visibility[covered].astype(np.float64)
        color = ref.illumination(
            P, m, v, material, scene.total_global_ambient(), lights, visibility=visibility,
            two_sided=scene.two_sided_for(obj), specular_model=obj.material.specular_model,
            gated_specular=scene.gated_specular, fresnel=obj.material.fresnel,
        )
        if obj.material.reflectivity > 0 and scene.environment is not None:
            color = environment_reflection(color, environment_faces(scene.environment),
                                           scene.environment.filter, v, m,
                                           obj.material.reflectivity,
                                           scene.environment.orientation,
                                           obj.material.reflect_fresnel, scene.two_sided_for(obj))
        image[covered, :3] = color
        image[covered, 3] = 1.0
    return image
