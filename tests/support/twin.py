"""Shading-only comparison: the NumPy twin evaluated on the GPU's own per-pixel inputs."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from pyshade.plan import plan_frame
from pyshade.reference import lighting as ref
from pyshade.reference import texture as tex
from pyshade.reference.environment import environment_reflection
from pyshade.render import Frame
from pyshade.scene import Scene
from pyshade.scene.texels import environment_faces


def twin_image(scene: Scene, frame: Frame) -> npt.NDArray[np.float64]:
    """Float64 RGBA image: the lighting equation at each covered pixel's P and m, for
    every draw of the frame plan's main pass with the features it is drawn with."""
    assert frame.position is not None and frame.normal is not None
    assert frame.object_id is not None
    height, width = frame.object_id.shape
    scene = scene.prepared()
    image = np.zeros((height, width, 4), np.float64)
    image[...] = scene.background
    camera = scene.camera
    lights = scene.directed_lights()
    for draw in plan_frame(scene, surface=True).main.draws:
        covered = frame.object_id == draw.index + 1
        if not covered.any():
            continue
        obj, features = draw.obj, draw.features
        P = frame.position[covered].astype(np.float64)
        m = frame.normal[covered].astype(np.float64)
        material = obj.material
        if features.texture and frame.uv is not None and features.shading == "phong":
            assert material.texture is not None
            uv = frame.uv.astype(np.float64)
            lod = tex.level_of_detail(material.texture, uv, covered)[covered]
            texel = tex.sample_texture(material.texture, uv[covered], lod)
            material = tex.textured_material(material, texel)
        v = ref.view_vector(P, camera.eye, camera.view_direction(),
                            infinite_viewer=features.infinite_viewer)
        visibility = None
        if frame.visibility is not None and features.shadows:
            # The GPU's own visibility of the first shadow-casting light: the lighting
            # is checked here, the shadow map against exact shadows elsewhere.
            visibility = [1.0] * len(lights)
            visibility[features.shadows[0][0]] = frame.visibility[covered].astype(np.float64)
        color = ref.illumination(
            P, m, v, material, scene.total_global_ambient(), lights, visibility=visibility,
            two_sided=features.two_sided, specular_model=features.specular_model,
            gated_specular=features.gated_specular, fresnel=features.fresnel,
        )
        if features.reflection:
            assert scene.environment is not None
            color = environment_reflection(color, environment_faces(scene.environment),
                                           scene.environment.filter, v, m,
                                           obj.material.reflectivity,
                                           scene.environment.orientation,
                                           features.reflect_fresnel, features.two_sided)
        image[covered, :3] = color
        image[covered, 3] = 1.0
    return image
