"""Scene-driven variants: what is compiled follows the scene; the uber program agrees."""

from __future__ import annotations

import re
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from pyshade.cli import main
from pyshade.errors import RenderError, SceneError
from pyshade.plan import features_for
from pyshade.plan.outputs import PlanKey
from pyshade.render import Renderer
from pyshade.scene import Environment, Light, load_scene
from pyshade.variant.output_layout import RAW_SURFACE_PLANES

from ..conftest import SCENES


def _uber_can_render(path: Path) -> bool:
    """The uber program covers pyshade's own lighting (shadows and reflections included),
    not the compatibility mode."""
    return load_scene(path).lighting != "gl21"


ALL_SCENES = sorted(p.stem for p in SCENES.glob("*.toml") if _uber_can_render(p))


@pytest.mark.parametrize("name", ALL_SCENES)
@pytest.mark.parametrize("shading", ["scene", "wireframe", "flat", "gouraud", "phong"])
def test_uber_program_gives_the_same_pixels(renderer: Renderer, name: str, shading: str) -> None:
    scene = load_scene(SCENES / f"{name}.toml").with_size((96, 72))
    if shading != "scene":
        scene = replace(scene, objects=tuple(replace(o, shading=shading)
                                             for o in scene.objects))
    try:
        special = renderer.render(scene).color.astype(int)
    except SceneError as exc:  # mirrors need Phong: both programs refuse
        with pytest.raises(SceneError, match=re.escape(str(exc)[:40])):
            renderer.render(scene, uber=True)
        return
    if shading in ("gouraud", "flat") and any(light.casts_shadows for light in scene.lights):
        with pytest.raises(RenderError, match="Phong surfaces only"):
            renderer.render(scene, uber=True)
        return
    uber = renderer.render(scene, uber=True).color.astype(int)
    differing = np.abs(special - uber).max(axis=-1)
    # Constant-folded and uniform-driven code round float32 differently now and then.
    assert differing.max() <= 1
    assert (differing > 0).mean() <= 1e-3


def test_features_follow_the_scene() -> None:
    scene = load_scene(SCENES / "showcase.toml")
    features = features_for(scene, scene.objects[2], "main")
    assert features.light_types == ("directional", "directional", "point", "spot")
    assert features.attenuation  # the point light is attenuated
    assert features.specular_model == "phong" and not features.fresnel
    directional_only = replace(scene, lights=tuple(
        light for light in scene.lights if light.type == "directional"))
    lean = features_for(directional_only, scene.objects[0], "main")
    assert lean.light_types == ("directional", "directional") and not lean.attenuation
    assert "PYSHADE_WITH_ATTENUATION false" in lean.defines()
    unattenuated_point = replace(scene, lights=(Light("point", position=(0, 1, 0)),))
    assert not features_for(unattenuated_point, scene.objects[0], "main").attenuation
    materials = load_scene(SCENES / "materials.toml")
    assert [features_for(materials, o, "main").fresnel for o in materials.objects] == [
        False, False, True, False]


def test_resources_exist_only_for_features_in_use(renderer: Renderer) -> None:
    scene = load_scene(SCENES / "spot.toml").with_size((40, 30))
    renderer.render(scene)
    # Colour alone: an output plan's target with no data attachments.
    plain = PlanKey(40, 30, "uint8", 0, ())
    targets = renderer.targets.cache
    assert plain in targets
    assert len(targets[plain].attachments) == 2  # colour, depth
    surface = PlanKey(40, 30, "uint8", 0, RAW_SURFACE_PLANES)
    assert surface not in targets
    renderer.render(scene, surface_outputs=True)
    # colour, position, normal, texture coordinates, depth
    assert len(targets[surface].attachments) == 5
    renderer.render(scene, samples=4)
    multisampled = targets[PlanKey(40, 30, "uint8", 4, ())]
    assert len(multisampled.attachments) == 3 and multisampled.resolve is not None
    memory = renderer.gpu_memory(scene)
    assert memory["render_targets"] == 40 * 30 * 8  # RGBA8 + 24-bit depth (padded to 32)
    assert memory["buffers"] == sum(o.mesh.positions.nbytes * 2 + o.mesh.faces.nbytes
                                    for o in scene.objects)


def test_uber_refuses_what_it_does_not_hold(renderer: Renderer) -> None:
    gl21 = load_scene(SCENES / "gl21_fixed_function.toml")
    with pytest.raises(RenderError, match="compatibility program"):
        renderer.render(gl21, uber=True)
    many = replace(load_scene(SCENES / "spot.toml"),
                   lights=tuple(Light("directional", direction=(0, 1, i)) for i in range(9)))
    with pytest.raises(RenderError, match="room for 8 lights"):
        renderer.render(many, uber=True)


def test_explain_reports_features_defines_size_and_cache(
        tmp_path: Path, capsys: pytest.CaptureFixture[str], backend: str) -> None:
    out = tmp_path / "x.png"
    assert main(["render", str(SCENES / "materials.toml"), "-o", str(out), "--explain",
                 "--backend", backend]) == 0
    text = capsys.readouterr().out
    assert "program phong_shading" in text and "KiB" in text
    assert "lights=[directional, point]" in text
    assert "PYSHADE_WITH_FRESNEL true" in text
    assert "from the in-process cache" in text  # two objects share a variant
    assert text.count("defines:") == 4


def test_explain_lists_the_mirror_and_shadow_passes(renderer: Renderer) -> None:
    mirror = renderer.explain(load_scene(SCENES / "mirror.toml"))
    reflected = [r for r in mirror if r.object_name.endswith("(in the mirror)")]
    assert len(reflected) == 3 and all(r.features.clip_plane for r in reflected)
    assert "PYSHADE_WITH_CLIP_PLANE" in reflected[0].defines
    assert mirror[0].features.mirror and "PYSHADE_WITH_MIRROR" in mirror[0].defines
    lantern = renderer.explain(load_scene(SCENES / "lantern.toml"))
    assert lantern[-1].object_name == "shadow maps" and lantern[-1].program == "shadow_depth"
    assert lantern[0].features.shadows == ((0, 3, True),)  # light 0, PCF 3, six faces


def test_reflect_fresnel_is_a_switch_only_where_a_reflection_is_drawn() -> None:
    """With neither an environment reflection nor a mirror the define is omitted, so
    reflect_fresnel must not split one variant into two (two cache keys, one source)."""
    scene = load_scene(SCENES / "showcase.toml")
    obj = scene.objects[0]
    plain = replace(obj, material=replace(obj.material, reflectivity=0.0, mirror=False,
                                          reflect_fresnel=False))
    fresnel = replace(plain, material=replace(plain.material, reflect_fresnel=True))
    unreflected = features_for(scene, fresnel, "main")
    assert not unreflected.reflection and not unreflected.mirror
    assert unreflected == features_for(scene, plain, "main")
    assert unreflected.defines() == features_for(scene, plain, "main").defines()
    shiny = replace(fresnel, material=replace(fresnel.material, reflectivity=0.5),
                    shading="phong")
    with_environment = features_for(replace(scene, environment=Environment()), shiny, "main")
    assert with_environment.reflection and with_environment.reflect_fresnel
    mirror = replace(shiny, material=replace(shiny.material, mirror=True))
    assert features_for(scene, mirror, "main").reflect_fresnel
