"""Mesh files drawn as they say: each conformance file rendered through the three routes
(scene file, trimesh, `pyshade render MODEL`) against a scene built in code from an
independent reading (tests/support/asset_reader.py), interior pixels within 1/255; the OBJ + MTL
robot link also against Mesa's own fixed-function pipeline."""

from __future__ import annotations

import math
import warnings
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import trimesh
from PIL import Image

from pyshade.cli import main
from pyshade.compare import dilate
from pyshade.render import Renderer
from pyshade.scene import (
    Camera,
    Light,
    Material,
    Scene,
    SceneObject,
    Texture,
    Transform,
    load_scene,
)
from pyshade.scene.assets import AssetWarning
from pyshade.scene.assets.camera import default_lights, orbit_camera
from pyshade.scene.from_trimesh import scene_from_trimesh
from pyshade.scene.meshes import Mesh

from ..support import asset_reader
from ..support.scripts import load_script

ASSETS = Path(__file__).resolve().parents[1] / "assets"
SIZE = (64, 64)
CAMERA = Camera(eye=(1.6, 1.4, 3.2), target=(0.0, 0.0, 0.0), fov_y=45, near=0.5, far=12.0,
                size=SIZE)
LIGHTS = (Light("directional", direction=(0.4, 0.8, 0.6), diffuse=(0.8, 0.8, 0.8),
                specular=(0.7, 0.7, 0.7)), Light("ambient", ambient=(0.25, 0.25, 0.25)))


def assert_interior_close(actual: np.ndarray, expected: np.ndarray, covered_min: float = 0.02
                          ) -> None:
    """Every pixel covered in both images, away from silhouettes, within 1/255; coverage
    itself equal but for a few silhouette pixels."""
    a_cover, e_cover = actual[..., 3] > 0, expected[..., 3] > 0
    assert e_cover.mean() > covered_min, "the model is not in view"
    assert (a_cover != e_cover).sum() <= max(2, 0.01 * e_cover.sum())
    interior = ~dilate(~(a_cover & e_cover), 1)
    difference = np.abs(actual.astype(int) - expected.astype(int))[..., :3].max(axis=-1)
    worst = int(difference[interior].max(initial=0))
    assert worst <= 1, f"{int((difference[interior] > 1).sum())} interior pixels differ, " \
        f"by up to {worst}"


def _mesh(corners: dict[str, np.ndarray | None], name: str) -> Mesh:
    positions = corners["positions"]
    assert positions is not None
    return Mesh(positions, corners["normals"], np.arange(len(positions)).reshape(-1, 3), name,
                uvs=corners["uvs"], colors=corners["colors"])


def _unstated_material(mesh: Mesh) -> Material:
    """A part its file gives no material, as the docs state it: white diffuse where the
    part has vertex colours (drawn as authored, rho_d x c = c), pyshade's grey otherwise."""
    return Material(diffuse=(1.0, 1.0, 1.0)) if mesh.colors is not None else Material()


def _mtl_material(values: dict[str, list], base: Path) -> Material:
    """MTL -> pyshade, as the docs' table states it (written out here, not imported)."""
    kd = tuple(values.get("Kd", [0.8, 0.8, 0.8]))
    illum = int(values.get("illum", [2])[0])
    texture = (Texture(image=str(base / values["map_Kd"][0]), srgb=True)
               if "map_Kd" in values else None)
    return Material(diffuse=kd, ambient=tuple(values["Ka"]) if "Ka" in values else None,
                    specular=(0.0, 0.0, 0.0) if illum == 1 else tuple(values.get("Ks",
                                                                                 [0, 0, 0])),
                    shininess=min(max(values.get("Ns", [0.0])[0], 0.0), 1e6),
                    emission=tuple(values.get("Ke", [0, 0, 0])), specular_model="blinn",
                    texture=texture, unlit=illum == 0)  # type: ignore[arg-type]


def _obj_objects(path: Path) -> list[SceneObject]:
    parts, mtl = asset_reader.obj(path)
    meshes = {name: _mesh(corners.arrays(), name) for name, corners in parts.items()}
    return [SceneObject(mesh, _mtl_material(mtl[name], path.parent) if name in mtl
                        else _unstated_material(mesh), name=name)
            for name, mesh in meshes.items()]


def _gltf_texture(document: dict, info: dict) -> Texture:
    """The texture of a textureInfo: its image's bytes, the sampler as the docs map it
    (NEAREST -> nearest, LINEAR -> bilinear, *_MIPMAP_LINEAR -> trilinear)."""
    texture = document["textures"][info["index"]]
    sampler = document.get("samplers", [{}])[texture.get("sampler", 0)] if "sampler" in \
        texture else {}
    filters = {9728: "nearest", 9729: "bilinear", 9986: "trilinear", 9987: "trilinear"}
    wraps = {10497: "repeat", 33071: "clamp", 33648: "mirror"}
    image = document["images"][texture["source"]]
    if "bufferView" not in image:  # the generated fixtures' image is also a file
        data = (ASSETS / "checker.png").read_bytes()
    else:
        data = asset_reader.gltf_image(document, texture["source"])
    return Texture(image=image.get("name") or f"image {texture['source']}", data=data,
                   srgb=True, filter=filters[sampler.get("minFilter", 9987)],  # type: ignore[arg-type]
                   wrap=wraps[sampler.get("wrapS", 10497)])  # type: ignore[arg-type]


def _gltf_material(m: dict, document: dict) -> Material:
    pbr = m.get("pbrMetallicRoughness", {})
    base = pbr.get("baseColorFactor", [1, 1, 1, 1])
    metallic, rough = pbr.get("metallicFactor", 1.0), pbr.get("roughnessFactor", 1.0)
    strength = m.get("extensions", {}).get("KHR_materials_emissive_strength", {}).get(
        "emissiveStrength", 1.0)
    texture = (_gltf_texture(document, pbr["baseColorTexture"])
               if "baseColorTexture" in pbr else None)
    alpha = rough * rough
    unlit = "KHR_materials_unlit" in m.get("extensions", {})
    if unlit:  # colour only: rho_d = base
        return Material(diffuse=tuple(base[:3]), specular=(0.0, 0.0, 0.0), shininess=0.0,
                        unlit=True)  # type: ignore[arg-type]
    return Material(diffuse=tuple(c * (1 - metallic) for c in base[:3]),
                    specular=tuple(0.04 + (c - 0.04) * metallic for c in base[:3]),
                    # Walter's eq. 33, floored at 1 (docs/mesh-files.md: no constant wash)
                    shininess=max(2 / alpha ** 2 - 2, 1.0),
                    kind="metal" if metallic >= 0.5 else "plastic",
                    emission=tuple(e * strength for e in m.get("emissiveFactor", [0, 0, 0])),
                    texture=texture, opacity=base[3],
                    alpha_mode=m.get("alphaMode", "OPAQUE").lower(),  # type: ignore[arg-type]
                    alpha_cutoff=m.get("alphaCutoff", 0.5), unlit=unlit)


def _gltf_objects(path: Path) -> list[SceneObject]:
    parts, document = asset_reader.gltf(path)
    return [SceneObject(_mesh(part.corners, part.name), _gltf_material(part.material, document),
                        Transform.from_matrix(part.matrix), name=part.name,
                        two_sided=part.material.get("doubleSided", False)) for part in parts]


def _ply_objects(path: Path) -> list[SceneObject]:
    mesh = _mesh(asset_reader.ply_ascii(path).arrays(), path.name)
    return [SceneObject(mesh, _unstated_material(mesh))]


def _binary_ply_objects(path: Path) -> list[SceneObject]:
    positions, faces, colours = asset_reader.ply_binary(path)  # no normals: crease angle
    corners = faces.reshape(-1)
    mesh = Mesh(positions[corners], asset_reader.crease_normals(positions, faces),
                np.arange(len(corners)).reshape(-1, 3), path.name, colors=colours[corners])
    return [SceneObject(mesh, _unstated_material(mesh))]


def _stl_objects(path: Path) -> list[SceneObject]:
    corners = asset_reader.stl_binary(path)
    faces = np.arange(len(corners)).reshape(-1, 3)
    return [SceneObject(Mesh(corners, asset_reader.crease_normals(corners, faces), faces,
                             path.name))]


def _off_objects(path: Path) -> list[SceneObject]:
    positions, faces, colours = asset_reader.off(path)
    corners = faces.reshape(-1)
    mesh = Mesh(positions[corners], asset_reader.crease_normals(positions, faces),
                np.arange(len(corners)).reshape(-1, 3), path.name, colors=colours[corners])
    return [SceneObject(mesh, _unstated_material(mesh))]


CASES = {"link.obj": _obj_objects, "ball.stl": _stl_objects, "ball.off": _off_objects,
         "alpha.gltf": _gltf_objects, "far_camera.gltf": _gltf_objects, "quad.obj": _obj_objects,
         "tetra_colours.obj": _obj_objects, "scan.ply": _ply_objects,
         "scene.gltf": _gltf_objects,
         # Public sample models (tests/assets/LICENSES.md)
         "Duck.glb": _gltf_objects, "BoxTextured.glb": _gltf_objects,
         "reference.ply": _binary_ply_objects}


def _scene_file(tmp_path: Path, model: Path, camera: Camera = CAMERA) -> Path:
    eye, target = list(camera.eye), list(camera.target)
    text = (f"[camera]\neye = {eye}\ntarget = {target}\nfov_y = {camera.fov_y}\n"
            f"near = {camera.near}\nfar = {camera.far}\nsize = {list(camera.size)}\n"
            "[[lights]]\ntype = \"directional\"\ndirection = [0.4, 0.8, 0.6]\n"
            "diffuse = [0.8, 0.8, 0.8]\nspecular = [0.7, 0.7, 0.7]\n"
            "[[lights]]\ntype = \"ambient\"\nambient = [0.25, 0.25, 0.25]\n"
            f"[[objects]]\nmesh = \"{model}\"\n")
    path = tmp_path / "scene.toml"
    path.write_text(text)
    return path


@pytest.mark.parametrize("name", sorted(CASES))
def test_scene_file_and_trimesh_routes_draw_the_files_values(
        renderer: Renderer, tmp_path: Path, name: str) -> None:
    path = ASSETS / name
    expected_scene = Scene(camera=CAMERA, lights=LIGHTS, objects=tuple(CASES[name](path)))
    expected = renderer.render(expected_scene).color
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", AssetWarning)
        from_file = renderer.render(load_scene(_scene_file(tmp_path, path))).color
    assert_interior_close(from_file, expected)
    if name in ("scan.ply", "quad.obj", "reference.ply"):
        # trimesh keeps all these files say (normals, UVs, colours to 8 bits). It drops
        # MTL Ke, invents Ka 0.4 where an MTL has none, drops an OBJ's vertex colours
        # beside a material and glTF samplers and emissive strength, so those files are
        # compared through the other routes only (docs/mesh-files.md).
        loaded = trimesh.load(path, process=False)
        # In the expected scene's encoding (the trimesh route's own is sRGB).
        via_trimesh = replace(scene_from_trimesh(loaded, size=SIZE), camera=CAMERA,
                              lights=LIGHTS, output_encoding=expected_scene.output_encoding)
        assert_interior_close(renderer.render(via_trimesh).color, expected)


@pytest.mark.parametrize("name", sorted(CASES))
def test_render_model_command_frames_and_lights_the_file(
        renderer: Renderer, tmp_path: Path, name: str, capsys: pytest.CaptureFixture[str]
) -> None:
    path = ASSETS / name
    objects = CASES[name](path)
    out = tmp_path / "model.png"
    assert main(["render", str(path), "-o", str(out), "--size", "64x64", "--azimuth", "35",
                 "--elevation", "25", "--backend", renderer.backend]) == 0
    corners = np.concatenate([
        o.mesh.positions.astype(float) @ o.transform.matrix()[:3, :3].T
        + o.transform.matrix()[:3, 3] for o in objects])
    bounds = np.array([corners.min(axis=0), corners.max(axis=0)])
    camera = orbit_camera(bounds, SIZE, 35.0, 25.0)
    lights = default_lights(camera)
    if name == "scene.gltf":  # the file brings its own lights
        lights = load_scene(_scene_file(tmp_path, path)).lights and _gltf_lights(path)
    # A model file's image is sRGB-encoded (its colours are authored for an sRGB display).
    expected = renderer.render(Scene(camera=camera, lights=lights, objects=tuple(objects)),
                               encoding="srgb").color
    with Image.open(out) as image:
        assert_interior_close(np.asarray(image.convert("RGBA")), expected)
    assert "wrote" in capsys.readouterr().out


def _gltf_lights(path: Path) -> tuple[Light, ...]:
    """KHR_lights_punctual as the docs map it: colour x intensity, 1 / d^2 falloff."""
    _, document = asset_reader.gltf(path)
    lights = document["extensions"]["KHR_lights_punctual"]["lights"]
    out = []
    for node in document["nodes"]:
        ref = node.get("extensions", {}).get("KHR_lights_punctual")
        if ref is None:
            continue
        light = lights[ref["light"]]
        rgb = tuple(c * light["intensity"] for c in light["color"])
        m = asset_reader._matrix(node)
        if light["type"] == "directional":
            out.append(Light("directional", direction=tuple(m[:3, 2]), diffuse=rgb, specular=rgb))
        else:
            out.append(Light("point", position=tuple(m[:3, 3]), diffuse=rgb, specular=rgb,
                             attenuation=(0.0, 0.0, 1.0)))
    return tuple(out)  # type: ignore[arg-type]


def test_gltf_camera_is_used_as_the_file_sets_it(renderer: Renderer, tmp_path: Path) -> None:
    path = ASSETS / "scene.gltf"
    _parts, document = asset_reader.gltf(path)
    node = next(n for n in document["nodes"] if "camera" in n)
    m = asset_reader._matrix(node)
    perspective = document["cameras"][0]["perspective"]
    camera = Camera(eye=tuple(m[:3, 3]), target=tuple(m[:3, 3] - m[:3, 2]), up=tuple(m[:3, 1]),
                    fov_y=asset_reader.yfov_degrees(document), near=perspective["znear"],
                    far=perspective["zfar"], size=(96, 64))  # type: ignore[arg-type]
    out = tmp_path / "camera.png"
    assert main(["render", str(path), "-o", str(out), "--size", "96x64",
                 "--backend", renderer.backend]) == 0
    expected = renderer.render(Scene(camera=camera, lights=_gltf_lights(path),
                                     objects=tuple(_gltf_objects(path))),
                               encoding="srgb").color  # a model file's image is sRGB
    with Image.open(out) as image:
        assert_interior_close(np.asarray(image.convert("RGBA")), expected)


def test_a_far_narrow_file_camera_sees_the_model(renderer: Renderer, tmp_path: Path) -> None:
    # 60 units away, yfov 3 degrees, znear 1, zfar 1000: the model fills the view.
    out = tmp_path / "far.png"
    assert main(["render", str(ASSETS / "far_camera.gltf"), "-o", str(out), "--size",
                 "48x48", "--backend", renderer.backend]) == 0
    with Image.open(out) as image:
        alpha = np.asarray(image.convert("RGBA"))[..., 3]
    assert 0.1 < (alpha > 0).mean() < 0.6  # a 1.5-unit box in a 3.1-unit-high view


def _fixed_function(objects: list[SceneObject], camera: Camera, light_dir: tuple[float, ...],
                    ) -> np.ndarray:
    """The objects drawn by Mesa's fixed-function pipeline (glLight, glMaterial, glBegin),
    global ambient 0.2, infinite viewer: GL 2.1's defaults."""
    import os
    os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
    gl = pytest.importorskip("OpenGL.GL")
    peers = load_script("benchmarks/peers.py", "pyshade_peers")
    context = peers.FixedFunction()  # an EGL compatibility-profile context, an FBO
    width, height = camera.size
    context.current()
    fbo = gl.glGenFramebuffers(1)
    colour, depth = gl.glGenRenderbuffers(2)
    gl.glBindRenderbuffer(gl.GL_RENDERBUFFER, colour)
    gl.glRenderbufferStorage(gl.GL_RENDERBUFFER, gl.GL_RGBA8, width, height)
    gl.glBindRenderbuffer(gl.GL_RENDERBUFFER, depth)
    gl.glRenderbufferStorage(gl.GL_RENDERBUFFER, gl.GL_DEPTH_COMPONENT24, width, height)
    gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, fbo)
    gl.glFramebufferRenderbuffer(gl.GL_FRAMEBUFFER, gl.GL_COLOR_ATTACHMENT0,
                                 gl.GL_RENDERBUFFER, colour)
    gl.glFramebufferRenderbuffer(gl.GL_FRAMEBUFFER, gl.GL_DEPTH_ATTACHMENT,
                                 gl.GL_RENDERBUFFER, depth)
    gl.glViewport(0, 0, width, height)
    gl.glClearColor(0, 0, 0, 0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadMatrixf(np.ascontiguousarray(camera.projection_matrix().T, np.float32))
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadMatrixf(np.ascontiguousarray(camera.view_matrix().T, np.float32))
    gl.glEnable(gl.GL_LIGHTING)
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (*light_dir, 0.0))
    for obj in objects:
        m = obj.material
        for name, value in ((gl.GL_AMBIENT, m.rho_a), (gl.GL_DIFFUSE, m.diffuse),
                            (gl.GL_SPECULAR, m.specular), (gl.GL_EMISSION, m.emission)):
            gl.glMaterialfv(gl.GL_FRONT_AND_BACK, name, (*value, 1.0))
        gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, m.shininess)
        gl.glBegin(gl.GL_TRIANGLES)
        for p, n in zip(obj.mesh.positions, obj.mesh.normals, strict=True):
            gl.glNormal3f(*n)
            gl.glVertex3f(*p)
        gl.glEnd()
    gl.glFinish()
    image = np.empty((height, width, 4), np.uint8)
    gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
    gl.glReadPixels(0, 0, width, height, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image)
    gl.glDeleteRenderbuffers(2, [colour, depth])
    gl.glDeleteFramebuffers(1, [fbo])
    return np.flipud(image).copy()


def test_robot_link_obj_mtl_matches_mesas_fixed_function(renderer: Renderer,
                                                         tmp_path: Path) -> None:
    path = ASSETS / "link.obj"
    objects = _obj_objects(path)  # the independent reading of the OBJ and its MTL
    camera = replace(CAMERA, size=(72, 72))
    real = _fixed_function(objects, camera, (0.3, 0.9, 0.5))
    scene_file = tmp_path / "gl21.toml"
    scene_file.write_text(
        f"[camera]\neye = {list(camera.eye)}\nfov_y = {camera.fov_y}\nnear = {camera.near}\n"
        f"far = {camera.far}\nsize = [72, 72]\n[render]\nlighting = \"gl21\"\n"
        "[[lights]]\nposition = [0.3, 0.9, 0.5, 0.0]\n"
        f"[[objects]]\nmesh = \"{path}\"\n")
    ours = renderer.render(load_scene(scene_file)).color
    assert_interior_close(ours, real)
    assert len({tuple(c) for c in ours[ours[..., 3] > 0][:, :3].tolist()}) > 50  # shaded


def test_auto_camera_never_clips(rng: np.random.Generator) -> None:
    for _ in range(20):
        low = rng.uniform(-50, 50, 3)
        bounds = np.array([low, low + rng.uniform(0.01, 80, 3)])
        size = (int(rng.integers(16, 400)), int(rng.integers(16, 400)))
        camera = orbit_camera(bounds, size, float(rng.uniform(-180, 180)),
                              float(rng.uniform(-89, 89)))
        corners = np.array([[x, y, z] for x in bounds[:, 0] for y in bounds[:, 1]
                            for z in bounds[:, 2]])
        clip = np.c_[corners, np.ones(8)] @ (camera.projection_matrix()
                                              @ camera.view_matrix()).T
        ndc = clip[:, :3] / clip[:, 3:]
        assert (clip[:, 3] > 0).all() and (np.abs(ndc) <= 1).all(), (bounds, camera)
        assert math.isfinite(camera.near) and camera.near > 0
