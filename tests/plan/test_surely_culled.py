"""Flat shading's geometry stage drops faces GL will cull before lighting them
(raster/surely_culled.glsl, twin pyshade.plan.culling.surely_culled)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from pyshade.compare.glsl_eval import run_glsl_function
from pyshade.plan.culling import back_faces_hidden, surely_culled
from pyshade.render import Renderer
from pyshade.scene import Camera, Light, Scene, SceneObject, Transform, meshes

WRAPPER = """
#include "raster/surely_culled.glsl"
float culled(vec4 p0, vec4 p1, vec4 p2, float cull_winding) {
    return surely_culled(p0, p1, p2, cull_winding, vec2(48.0, 32.0)) ? 1.0 : 0.0;
}
"""
CAMERA = Camera(eye=(0.0, 0.3, 3.2), target=(0.0, 0.0, 0.0), near=0.5, size=(96, 64))


def test_the_function_matches_its_twin(backend: str, tmp_path: Path) -> None:
    rng = np.random.default_rng(7)
    n = 3000
    corners = [np.column_stack([rng.uniform(-1.5, 1.5, (n, 2)), rng.uniform(-1, 1, n),
                                rng.uniform(0.2, 3.0, n)]) for _ in range(3)]
    corners[0][:50, 3] = -1.0                    # a corner behind the eye: left to GL
    corners[2][50:100] = corners[1][50:100]      # degenerate: in doubt, left to GL
    winding = rng.choice([-1.0, 0.0, 1.0], n)
    path = tmp_path / "wrapper.glsl"
    path.write_text(WRAPPER)
    args = {f"p{i}": ("vec4", c) for i, c in enumerate(corners)}
    args["cull_winding"] = ("float", winding)
    gpu = run_glsl_function(str(path), "culled", "float", args, backend=backend) == 1.0
    f32 = [c.astype(np.float32) for c in corners]
    twin = np.array([surely_culled(f32[0][i], f32[1][i], f32[2][i], winding[i], (48.0, 32.0))
                     for i in range(n)])
    # The GPU never drops a face the twin keeps (the direction that would lose pixels);
    # float32 against float64 could only differ at the margin itself, none here.
    assert not (gpu & ~twin).any()
    assert (gpu == twin).mean() > 0.999
    assert 0.2 < twin.mean() < 0.5        # the cases are not vacuous
    assert not twin[:100].any() and not twin[winding == 0.0].any()


def _flat_scene(transform: Transform) -> Scene:
    # Dense: slivers at the poles, faces a pixel or two across elsewhere.
    sphere = SceneObject(meshes.sphere(1.0, (96, 48)), shading="flat", transform=transform)
    lights = (Light("directional", direction=(1.0, 1.0, 1.0)),
              Light("point", position=(-2.0, 1.0, 2.0), diffuse=(0.6, 0.6, 0.9)))
    return Scene(camera=CAMERA, lights=lights, objects=(sphere,))


@pytest.mark.parametrize("mode", ["specialised", "uber", "msaa", "other size"])
@pytest.mark.parametrize("transform", [Transform(rotate=(70.0, 0.0, 0.0)),
                                       Transform(rotate=(20.0, 30.0, 0.0),
                                                 scale=(-1.0, 1.0, 1.0))],
                         ids=["plain", "mirroring"])
def test_every_pixel_and_surface_output_as_without(renderer: Renderer, transform: Transform,
                                                   mode: str) -> None:
    scene = _flat_scene(transform)
    assert back_faces_hidden(scene.objects[0], scene.camera)
    outputs = ("color",) if mode == "msaa" else ("color", "normal", "position", "mask")
    options = {"specialised": {}, "uber": {"uber": True}, "msaa": {"samples": 4},
               "other size": {"size": (61, 37)}}[mode]
    culled = renderer.render(scene, outputs=outputs, **options)  # type: ignore[arg-type]
    renderer.cull_hidden_back_faces = False
    try:
        every_face = renderer.render(scene, outputs=outputs, **options)  # type: ignore[arg-type]
    finally:
        renderer.cull_hidden_back_faces = True
    for name in outputs:
        np.testing.assert_array_equal(culled.outputs[name], every_face.outputs[name])
    assert (culled.outputs["color"][..., 3] > 0).sum() > 500


def test_the_faces_lit_are_those_the_twin_keeps(renderer: Renderer) -> None:
    scene = _flat_scene(Transform(rotate=(70.0, 0.0, 0.0)))
    obj = scene.objects[0]
    mesh = obj.mesh
    model = obj.transform.matrix()
    clip = np.column_stack([mesh.positions, np.ones(len(mesh.positions))]) @ (
        scene.camera.projection_matrix() @ scene.camera.view_matrix() @ model).T
    faces = mesh.faces
    kept = ~surely_culled(clip[faces[:, 0]], clip[faces[:, 1]], clip[faces[:, 2]], 1.0,
                          (48.0, 32.0))
    with renderer.current():
        query = renderer.ctx.query(primitives=True)
        with query:
            renderer.draw(scene)
        emitted = query.primitives
    # GL_PRIMITIVES_GENERATED counts what the geometry stage emitted.
    assert abs(emitted - kept.sum()) <= 0.001 * len(faces)
    assert kept.sum() < 0.6 * len(faces)  # about half the sphere faces away
    renderer.cull_hidden_back_faces = False
    try:
        with renderer.current():
            with query:
                renderer.draw(scene)
            assert query.primitives == len(faces)
    finally:
        renderer.cull_hidden_back_faces = True
