"""The scene model's rules hold however a scene was made: a scene built in code, a scene
file, the compatibility-mode builder and the trimesh import break a rule with the same
SceneError (same key, same problem); and the model itself reads no file and imports no
twin."""

from __future__ import annotations

import ast
from collections.abc import Callable
from dataclasses import fields, replace
from pathlib import Path

import pytest
import trimesh
from hypothesis import given, settings
from hypothesis import strategies as st

from pyshade.errors import SceneError
from pyshade.render import Renderer
from pyshade.scene import load_scene, meshes, scene_from_dict
from pyshade.scene.fixed_function import GLLight, GLMaterial, fixed_function_scene
from pyshade.scene.from_trimesh import material_from_visual, scene_from_trimesh
from pyshade.scene.model import (
    Camera,
    Environment,
    Light,
    Material,
    Scene,
    SceneObject,
    Texture,
    Transform,
    validate,
)
from pyshade.scene.model.catalogue import rule_rows
from pyshade.scene.model.rules import Ranged, key_of

MODEL = Path(__file__).resolve().parents[2] / "pyshade" / "scene" / "model"
BALL = meshes.sphere(1.0, (8, 4))
KEY_LIGHT = Light("directional", direction=(0.0, 1.0, 1.0))
TOML_LIGHT = '[[lights]]\ntype = "directional"\ndirection = [0, 1, 1]\n'


def _object(**fields: object) -> SceneObject:
    return SceneObject(BALL, **fields)  # type: ignore[arg-type]


def _scene(*objects: SceneObject, lights: tuple[Light, ...] = (KEY_LIGHT,),
           **settings: object) -> Scene:
    return Scene(objects=objects or (_object(),), lights=lights, **settings)  # type: ignore[arg-type]


def _toml(objects: str = "", lights: str = TOML_LIGHT, head: str = "") -> str:
    ball = '[[objects]]\nmesh = "sphere"\nsegments = [8, 4]\n'
    return head + lights + ball + objects


SPOT = '[[lights]]\ntype = "spot"\nposition = [0, 2, 0]\ndirection = [0, -1, 0]\n'

# (what is wrong, the scene built in code, the same scene as a TOML file, key, problem)
BAD_SCENES: list[tuple[str, Callable[[], Scene], str, str, str]] = [
    ("negative shininess", lambda: _scene(_object(material=Material(shininess=-5))),
     _toml("[objects.material]\nshininess = -5\n"),
     "objects[0].material.shininess", "-5.0 is out of range"),
    ("Fresnel on a plastic", lambda: _scene(_object(material=Material(fresnel=True))),
     _toml("[objects.material]\nfresnel = true\n"),
     "objects[0].material.fresnel", "applies to metals only"),
    ("a point light attenuated by (0, 0, 0)",
     lambda: _scene(lights=(Light("point", position=(0, 2, 0), attenuation=(0, 0, 0)),)),
     _toml(lights='[[lights]]\ntype = "point"\nposition = [0, 2, 0]\n'
                  'attenuation = [0, 0, 0]\n'),
     "lights[0].attenuation", "must not be all zero"),
    ("an even PCF kernel", lambda: _scene(lights=(replace(KEY_LIGHT, shadow_pcf=4),)),
     _toml(lights=TOML_LIGHT + "shadow_pcf = 4\n"),
     "lights[0].shadow_pcf", "4 is not an odd kernel size"),
    ("a spot cone of 120 degrees",
     lambda: _scene(lights=(Light("spot", position=(0, 2, 0), direction=(0, -1, 0),
                                  spot_cutoff=120),)),
     _toml(lights=SPOT + "cutoff = 120\n"), "lights[0].cutoff", "120.0 is out of range"),
    ("an edge colour on a Phong object", lambda: _scene(_object(edge_color=(1, 0, 0))),
     _toml('edge_color = [1, 0, 0]\n'), "objects[0].edge_color",
     "only applies to shading = \"wireframe\""),
    ("opacity above 1", lambda: _scene(_object(material=Material(opacity=1.5))),
     _toml("[objects.material]\nopacity = 1.5\n"), "objects[0].material.opacity",
     "1.5 is out of range"),
    ("a mirror that reflects nothing", lambda: _scene(_object(material=Material(mirror=True))),
     _toml("[objects.material]\nmirror = true\n"), "objects[0].material.mirror",
     "a mirror needs reflectivity > 0"),
    ("a texture with no texels", lambda: _scene(_object(material=Material(texture=Texture()))),
     _toml("[objects.material.texture]\nfilter = \"nearest\"\n"),
     "objects[0].material.texture", "needs either image"),
    ("a flattening scale", lambda: _scene(_object(transform=Transform(scale=(1, 0, 1)))),
     _toml("[objects.transform]\nscale = [1, 0, 1]\n"), "objects[0].transform.scale",
     "must not contain 0"),
    ("a field of view of 200 degrees", lambda: _scene(camera=Camera(fov_y=200)),
     _toml(head="[camera]\nfov_y = 200\n"), "camera.fov_y", "200.0 is out of range"),
    ("a background alpha of 2", lambda: _scene(background=(0, 0, 0, 2)),
     _toml(head="[render]\nbackground = [0, 0, 0, 2]\n"), "render.background",
     "must lie in [0, 1]"),
    ("an environment face size of 100",
     lambda: _scene(_object(material=Material(reflectivity=0.5)),
                    environment=Environment(size=100)),
     _toml("[objects.material]\nreflectivity = 0.5\n",
           head="[render]\nenvironment = { size = 100 }\n"),
     "render.environment.size", "100 is not a positive power of two"),
    ("five shadow-casting lights",
     lambda: _scene(lights=(replace(KEY_LIGHT, casts_shadows=True, shadow_map_size=64),) * 5),
     _toml(lights=(TOML_LIGHT + "casts_shadows = true\nshadow_map_size = 64\n") * 5),
     "lights[4].casts_shadows", "at most four lights cast shadows"),
    ("GL_SHININESS above 128",
     lambda: _scene(_object(material=Material(shininess=200), shading="gouraud"),
                    lights=(), lighting="gl21"),
     _toml("[objects.material]\nshininess = 200\n", lights="",
           head="[render]\nlighting = \"gl21\"\n"),
     "objects[0].material.shininess", "outside GL_SHININESS's range"),
]
IDS = [case[0] for case in BAD_SCENES]


def _from_file(tmp_path: Path, text: str) -> SceneError:
    path = tmp_path / "bad.toml"
    path.write_text(text)
    with pytest.raises(SceneError) as info:
        load_scene(path)
    return info.value


@pytest.mark.parametrize(("what", "built", "text", "key", "problem"), BAD_SCENES, ids=IDS)
def test_a_rule_reads_the_same_from_code_and_from_a_file(
        tmp_path: Path, what: str, built: Callable[[], Scene], text: str, key: str,
        problem: str) -> None:
    from_file = _from_file(tmp_path, text)
    scene = replace(built(), source=str(tmp_path / "bad.toml"))
    with pytest.raises(SceneError) as in_code:
        validate(scene)
    assert from_file.key == key, str(from_file)
    assert problem in from_file.problem, str(from_file)
    assert str(in_code.value) == str(from_file)


@pytest.mark.parametrize(("what", "built", "text", "key", "problem"), BAD_SCENES, ids=IDS)
def test_the_renderer_refuses_a_bad_scene_built_in_code(
        renderer: Renderer, what: str, built: Callable[[], Scene], text: str, key: str,
        problem: str) -> None:
    scene = replace(built(), source="code")
    with pytest.raises(SceneError) as rendering:
        renderer.render(scene.with_size((8, 8)))
    assert rendering.value.key == key and problem in rendering.value.problem
    with pytest.raises(SceneError) as explaining:
        renderer.explain(scene)
    assert str(explaining.value) == str(rendering.value)


def test_a_good_scene_passes_every_route(tmp_path: Path) -> None:
    validate(_scene())
    path = tmp_path / "good.toml"
    path.write_text(_toml())
    scene = load_scene(path)
    assert scene.objects[0].material.rho_a == Material().rho_a and scene.lights == (KEY_LIGHT,)


def test_compatibility_mode_reports_like_its_scene_files(tmp_path: Path) -> None:
    gl_file = '[render]\nlighting = "gl21"\n[[objects]]\nmesh = "cube"\n'
    from_file = _from_file(tmp_path, gl_file + "[objects.material]\nshininess = 200\n")
    with pytest.raises(SceneError) as in_code:
        fixed_function_scene([], [(meshes.cube(), GLMaterial(shininess=200))])
    assert (in_code.value.key, in_code.value.problem) == (from_file.key, from_file.problem)
    light = '[[lights]]\nposition = [0, 1, 0, 1]\nspot_cutoff = 120\n'
    from_file = _from_file(tmp_path, gl_file + light)
    with pytest.raises(SceneError) as in_code:
        fixed_function_scene([GLLight(position=(0, 1, 0, 1), spot_cutoff=120)],
                             [(meshes.cube(), GLMaterial())])
    assert (in_code.value.key, in_code.value.problem) == (from_file.key, from_file.problem)
    assert in_code.value.key == "lights[0].spot_cutoff"


_IDENTITY = ((1.0, 0.0, 0.0, 0.0), (0.0, 1.0, 0.0, 0.0), (0.0, 0.0, 1.0, 0.0),
             (0.0, 0.0, 0.0, 1.0))
# (what is wrong, a model matrix given directly, what the error says)
BAD_MODELS: list[tuple[str, object, str]] = [
    ("NaN", ((float("nan"),) * 4,) * 4, "must be finite"),
    ("all zero", ((0.0,) * 4,) * 4, "singular"),
    ("3 x 3", tuple(r[:3] for r in _IDENTITY[:3]), "4 x 4"),
    ("ragged", (_IDENTITY[0], _IDENTITY[1][:2]), "4 x 4"),
    ("too large", ((1e13, 0.0, 0.0, 0.0), *_IDENTITY[1:]), "too large for float32"),
]


@pytest.mark.parametrize(("what", "model", "problem"), BAD_MODELS,
                         ids=[case[0] for case in BAD_MODELS])
def test_a_model_matrix_given_in_code_is_checked(what: str, model: object,
                                                 problem: str) -> None:
    scene = _scene(_object(transform=Transform(model=model)))  # type: ignore[arg-type]
    with pytest.raises(SceneError) as info:
        validate(scene)
    assert info.value.key == "objects[0].transform" and problem in info.value.problem
    with pytest.raises(ValueError, match=problem):  # from_matrix holds to the same rule
        Transform.from_matrix(model)  # type: ignore[arg-type]


def test_a_good_model_matrix_given_in_code_passes() -> None:
    validate(_scene(_object(transform=Transform(model=_IDENTITY))))


def _cut_off_at(cutoff: float) -> trimesh.visual.TextureVisuals:
    material = trimesh.visual.material.PBRMaterial(baseColorFactor=[0.5, 0.5, 0.5, 1.0],
                                                   alphaMode="MASK", alphaCutoff=cutoff)
    return trimesh.visual.TextureVisuals(material=material)


def test_the_trimesh_import_rejects_a_bad_material() -> None:
    with pytest.raises(SceneError) as info:
        material_from_visual(_cut_off_at(2.0))
    assert info.value.key == "material.alpha_cutoff" and "out of range" in info.value.problem
    box = trimesh.creation.box(extents=[1.0, 1.0, 1.0])
    box.visual = _cut_off_at(2.0)
    with pytest.raises(SceneError) as info:
        scene_from_trimesh(box)
    assert info.value.key == "objects[0].material.alpha_cutoff"
    box.visual = _cut_off_at(0.25)
    assert scene_from_trimesh(box).objects[0].material.alpha_cutoff == 0.25


def test_the_trimesh_import_keeps_a_cut_off_of_zero() -> None:
    # 0 is falsy: it must not be read as "not given" (glTF's default 0.5).
    assert material_from_visual(_cut_off_at(0.0)).alpha_cutoff == 0.0
    unset = trimesh.visual.material.PBRMaterial(baseColorFactor=[0.5, 0.5, 0.5, 1.0],
                                                alphaMode="MASK")
    visual = trimesh.visual.TextureVisuals(material=unset)
    assert material_from_visual(visual).alpha_cutoff == 0.5


# All the model may import at run time: the standard library's pure modules, NumPy and
# pyrr for its matrices, pyshade's errors, and itself. No file, image, mesh-loading or twin
# module (pyshade.reference, pyshade.scene.texels, pyshade.scene.meshes, PIL, os, pathlib,
# io, tomllib ...) is on the list; type-checking-only imports do not run.
ALLOWED_MODULES = ("__future__", "abc", "collections.abc", "dataclasses", "functools", "math",
                   "numbers", "typing", "numpy", "numpy.typing", "pyrr", "pyshade.errors")
FORBIDDEN_CALLS = ("open", "read_bytes", "read_text", "write_bytes", "write_text", "stat",
                   "exists", "is_file", "__import__", "import_module")


def _imports(tree: ast.Module, package: str) -> list[tuple[str, bool]]:
    """(module, only for type checking) of every import in a module of ``package``."""
    typing_only: set[int] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
            typing_only |= {id(inner) for inner in ast.walk(node)}
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found += [(alias.name, id(node) in typing_only) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = package.rsplit(".", node.level - 1)[0] if node.level > 1 else package
            name = f"{base}.{node.module}" if node.level and node.module else \
                (node.module or base)
            found.append((name, id(node) in typing_only))
    return found


@pytest.mark.parametrize("module", sorted(p.name for p in MODEL.glob("*.py")))
def test_the_model_reads_no_file_and_imports_no_twin(module: str) -> None:
    tree = ast.parse((MODEL / module).read_text())
    for name, typing_only in _imports(tree, "pyshade.scene.model"):
        allowed = name in ALLOWED_MODULES or (name + ".").startswith("pyshade.scene.model.")
        assert typing_only or allowed, f"pyshade/scene/model/{module} imports {name}"
    for node in ast.walk(tree):
        if isinstance(node, ast.Call):
            called = node.func.attr if isinstance(node.func, ast.Attribute) else \
                getattr(node.func, "id", "")
            assert called not in FORBIDDEN_CALLS, \
                f"pyshade/scene/model/{module} line {node.lineno} calls {called}()"


def test_the_import_scan_names_what_is_imported() -> None:
    tree = ast.parse("from ...reference import lighting\nfrom . import rules\n"
                     "from .types import Vec3\nimport PIL.Image\n"
                     "if TYPE_CHECKING:\n    from ..meshes import Mesh\n")
    assert sorted(_imports(tree, "pyshade.scene.model")) == [
        ("PIL.Image", False), ("pyshade.reference", False), ("pyshade.scene.meshes", True),
        ("pyshade.scene.model", False), ("pyshade.scene.model.types", False)]


def test_the_guide_lists_every_field_rule() -> None:
    guide = (Path(__file__).resolve().parents[2] / "docs" / "scene-model.md").read_text()
    marker = "<!-- rules table: generated from pyshade.scene.model.catalogue.rule_rows -->"
    table = guide.split(marker)[1]
    table = table.split("<!-- end of rules table -->")[0]
    listed = [tuple(cell.strip() for cell in line.strip("|").split(" | "))
              for line in table.strip().splitlines()[2:]]
    assert listed == [(f"`{key}`", accepts) for key, accepts in rule_rows()]


def _ranged(cls: type) -> list[str]:
    return [f.name for f in fields(cls) if isinstance(f.metadata.get("rule"), Ranged)]


def _outcome(make: Callable[[], object]) -> str | None:
    try:
        make()
    except SceneError as error:
        return str(error)
    return None


SPOT_LIGHT = {"type": "spot", "position": [0, 2, 0], "direction": [0, -1, 0]}
FileScene = Callable[[str, float], dict]
CodeScene = Callable[[str, float], Scene]
# (a part, the file's scene with one of its keys at a value, the same scene built in code)
RANGED_PARTS: list[tuple[type, FileScene, CodeScene]] = [
    (Material,
     lambda key, v: {"objects": [{"mesh": "cube", "material": {"kind": "metal", key: v}}]},
     lambda name, v: Scene(objects=(SceneObject(meshes.cube(), Material(
         kind="metal", **{name: v})),))),
    (Light,
     lambda key, v: {"objects": [{"mesh": "cube"}], "lights": [{**SPOT_LIGHT, key: v}]},
     lambda name, v: Scene(objects=(SceneObject(meshes.cube()),), lights=(Light(
         "spot", position=(0, 2, 0), direction=(0, -1, 0), **{name: v}),))),
    (Camera,
     lambda key, v: {"objects": [{"mesh": "cube"}], "camera": {key: v}},
     lambda name, v: Scene(objects=(SceneObject(meshes.cube()),), camera=Camera(**{name: v}))),
]


@settings(max_examples=80, deadline=None)
@given(part=st.sampled_from(RANGED_PARTS), data=st.data(),
       value=st.one_of(st.integers(-10, 200), st.floats(-2e12, 2e12, allow_nan=False)))
def test_any_number_reads_alike_from_code_and_from_a_file(
        part: tuple[type, FileScene, CodeScene], data: st.DataObject, value: float) -> None:
    # One rule, two routes: a number in a ranged field of a material, a light or a camera
    # is refused (with one text) or accepted by the file reader exactly when it is in code.
    cls, as_file, as_code = part
    name = data.draw(st.sampled_from(_ranged(cls)))
    from_file = _outcome(lambda: scene_from_dict(as_file(key_of(cls, name), value), "s.toml"))
    in_code = _outcome(lambda: validate(replace(as_code(name, value), source="s.toml")))
    assert from_file == in_code
