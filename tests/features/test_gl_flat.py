"""Compatibility mode's GL_FLAT (glShadeModel(GL_FLAT)) by hand and against the twin.

Mesa's own fixed-function GL_FLAT is the third check (tests/features/test_compat_against_mesa.py).
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from pyshade.errors import SceneError
from pyshade.reference import gl21
from pyshade.render import Renderer
from pyshade.scene import Camera, load_scene, scene_from_dict
from pyshade.scene.fixed_function import GLLight, GLLightModel, GLMaterial, fixed_function_scene
from pyshade.scene.meshes import Mesh
from pyshade.variant.source import ShaderFeatures

from ..conftest import SCENES
from ..support.reference_check import check_against_reference

ABOVE = Camera(eye=(0.0, 3.0, 0.0), target=(0.0, 0.0, 0.0), up=(0.0, 0.0, -1.0), fov_y=40,
               size=(48, 48))
S = 1 / math.sqrt(2.0)
# One triangle facing up whose three vertex normals differ: straight up, 45 degrees
# toward +x, and 60 degrees from up toward +z.
NORMALS = np.array([[0.0, 1.0, 0.0], [S, S, 0.0], [0.0, 0.5, math.sqrt(0.75)]])
POSITIONS = np.array([[-0.8, 0.0, 0.6], [0.8, 0.0, 0.6], [0.0, 0.0, -0.8]])
OVERHEAD = GLLight(position=(0, 1, 0, 0), diffuse=(1, 1, 1), specular=(0, 0, 0))
MATERIAL = GLMaterial(ambient=(0, 0, 0), diffuse=(0.8, 0.8, 0.8))


def _triangle(order: tuple[int, int, int]) -> Mesh:
    return Mesh(POSITIONS, NORMALS, [order], name="triangle")


@pytest.mark.parametrize(("order", "last"), [((0, 1, 2), 2), ((1, 2, 0), 0), ((2, 0, 1), 1)])
def test_the_whole_triangle_takes_its_last_vertexs_colour(renderer: Renderer,
                                                          order: tuple[int, int, int],
                                                          last: int) -> None:
    # n . VP with the light overhead is the vertex normal's y: 0.8 * y, hand-computed;
    # rotating the indices (same triangle, same winding) moves the provoking vertex.
    scene = fixed_function_scene([OVERHEAD], [(_triangle(order), MATERIAL)],
                                 GLLightModel(ambient=(0, 0, 0)), ABOVE, shade_model="flat")
    assert scene.objects[0].shading == "flat"
    frame = renderer.render(scene, dtype="float32", surface_outputs=True)
    assert frame.object_id is not None
    covered = frame.object_id > 0
    assert covered.sum() > 200
    expected = 0.8 * NORMALS[last][1]
    np.testing.assert_allclose(frame.color[covered][:, :3], expected, atol=2e-6)
    # GL_SMOOTH on the same triangle varies across it.
    smooth = renderer.render(replace(scene, objects=(replace(scene.objects[0],
                                                             shading="gouraud"),)),
                             dtype="float32").color
    assert np.ptp(smooth[covered][:, 0]) > 0.1


def test_twin_flat_colour_is_the_provoking_vertexs() -> None:
    colours = np.array([[0.1, 0.1, 0.1], [0.5, 0.5, 0.5], [0.9, 0.9, 0.9]])
    fragments = np.array([[0, 1, 2], [2, 0, 1], [1, 2, 0]])
    np.testing.assert_array_equal(gl21.gl21_flat_color(colours, fragments),
                                  colours[[2, 1, 0]])


@pytest.mark.parametrize("separate", [False, True])
@pytest.mark.parametrize("two_sided", [False, True])
def test_gl_flat_scene_against_the_twin(renderer: Renderer, separate: bool,
                                        two_sided: bool) -> None:
    scene = load_scene(SCENES / "gl21_fixed_function.toml").with_size((96, 72))
    scene = replace(scene, separate_specular=separate, two_sided=two_sided, objects=tuple(
        replace(o, shading="flat") for o in scene.objects))
    check_against_reference(renderer, scene, f"gl-flat-{separate}-{two_sided}")


def test_scene_files_take_flat_in_compatibility_mode() -> None:
    scene = scene_from_dict({"render": {"lighting": "gl21", "shading": "flat"},
                             "lights": [{}], "objects": [{"mesh": "cube"}]})
    assert scene.objects[0].shading == "flat"
    with pytest.raises(SceneError, match=r"GL_FLAT \(allowed: gouraud, flat\)"):
        scene_from_dict({"render": {"lighting": "gl21"},
                         "objects": [{"mesh": "cube", "shading": "wireframe"}]})
    flat = ShaderFeatures(shading="flat", gl21=True)
    assert flat.program == "gl21_gouraud" and "PYSHADE_GL21_FLAT" in flat.defines()
    assert "PYSHADE_GL21_FLAT" not in ShaderFeatures(shading="flat").defines()
    with pytest.raises(ValueError, match="GL_FLAT"):
        fixed_function_scene([OVERHEAD], [(_triangle((0, 1, 2)), MATERIAL)],
                             shade_model="faceted")  # type: ignore[arg-type]


@pytest.mark.parametrize("last", [0, 2])
def test_a_triangle_the_near_plane_cuts_keeps_its_provoking_colour(renderer: Renderer,
                                                                  last: int) -> None:
    # Two corners behind the camera: GL clips the triangle into a new polygon, and the
    # colour stays that of the source triangle's provoking vertex (clipped away or not).
    positions = np.array([[-1.0, 0.0, 3.0], [1.0, 0.0, 3.0], [0.0, 0.0, -3.0]])
    order = (0, 1, 2) if last == 2 else (1, 2, 0)
    mesh = Mesh(positions, NORMALS, [order], name="long triangle")
    camera = Camera(eye=(0.0, 0.6, 1.0), target=(0.0, 0.0, -2.0), near=0.1, far=10.0,
                    size=(48, 48))
    scene = fixed_function_scene([OVERHEAD], [(mesh, MATERIAL)], GLLightModel(ambient=(0, 0, 0)),
                                 camera, shade_model="flat")
    frame = renderer.render(scene, dtype="float32", surface_outputs=True)
    assert frame.object_id is not None
    covered = frame.object_id > 0
    assert covered.sum() > 300 and not covered[0].any() and covered[-1].any()  # cut
    np.testing.assert_allclose(frame.color[covered][:, :3], 0.8 * NORMALS[last][1], atol=2e-6)
