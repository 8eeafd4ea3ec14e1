"""features_for: the one place that decides which shader variant draws an object in a pass.

The GPU renderer compiles (or, with the uber program, switches) exactly these features;
the NumPy twin reads the same ones to know what is textured, mapped, shadowed, mirrored
or clipped, so the two can never disagree on what an object is drawn with.
"""

from __future__ import annotations

from dataclasses import replace

from ..errors import RenderError
from ..scene import Scene, SceneObject
from ..variant.source import ShaderFeatures
from .draw_order import alpha_mode
from .passes import PASS_KINDS, MainPass, Pass, PassKind

# Every object of a shadow pass is drawn with the depth-only program.
SHADOW_FEATURES = ShaderFeatures(light_types=(), shadow_pass=True)


def features_for(scene: Scene, obj: SceneObject, pass_: Pass | PassKind | bool = "main", *,
                 surface_outputs: bool = False, outputs: tuple[str, ...] = ()
                 ) -> ShaderFeatures:
    """The variant ``obj`` of ``scene`` (as ``prepared()``) is drawn with in a pass.

    ``pass_``: a pass object or its kind. ``"main"`` draws the lit surface, with
    ``surface_outputs`` the raw surface planes or with ``outputs`` an output plan's data
    attachments (a MainPass object brings its own); ``"mirror"`` the same surface of the
    reflected scene (give ``scene.mirrored()[0]``) clipped at the mirror's plane;
    ``"shadow"`` the depth-only program of the shadow maps. A bool is read as
    ``surface_outputs`` of the main pass (the older call ``features_for(scene, obj, False)``).
    """
    if isinstance(pass_, bool):
        surface_outputs, pass_ = pass_, "main"
    kind = pass_ if isinstance(pass_, str) else pass_.kind
    if kind not in PASS_KINDS:
        raise RenderError(f"unknown pass {kind!r}; passes are " + ", ".join(PASS_KINDS))
    if kind == "shadow":
        return SHADOW_FEATURES
    if kind == "readback":
        raise RenderError("the readback pass draws nothing: ask for the main pass's features")
    if isinstance(pass_, MainPass):
        surface_outputs, outputs = pass_.surface, pass_.outputs
    if kind == "mirror":
        return replace(surface_features(scene, obj, False), clip_plane=True)
    features = surface_features(scene, obj, surface_outputs)
    return features.with_outputs(outputs) if outputs else features


def surface_features(scene: Scene, obj: SceneObject, surface_outputs: bool) -> ShaderFeatures:
    """The lit surface's variant of ``obj``, whatever pass draws it."""
    lights = scene.directed_lights()
    # Unlit wireframe edges take no texture, no maps and no vertex colours.
    edges = obj.shading == "wireframe" and not obj.lit_edges
    material = obj.material
    texture = None if edges else material.texture
    reflection = obj.shading == "phong" and material.reflectivity > 0 \
        and not material.mirror and scene.environment is not None
    mirror = obj.shading == "phong" and material.mirror and material.reflectivity > 0
    return ShaderFeatures(
        shading=obj.shading,
        lit_edges=obj.lit_edges,
        light_types=tuple(light.type for light in lights),  # type: ignore[misc]
        attenuation=any(light.type != "directional" and light.attenuation != (1.0, 0.0, 0.0)
                        for light in lights),
        specular_model=material.specular_model,
        infinite_viewer=scene.viewer == "infinite",
        two_sided=scene.two_sided_for(obj),
        gated_specular=scene.gated_specular,
        fresnel=material.fresnel,
        gl21=scene.lighting == "gl21",
        separate_specular=scene.separate_specular,
        shadows=_shadows(scene, obj),
        reflection=reflection,
        mirror=mirror,
        # Only where a reflection is drawn (the switch table's only_if): otherwise the
        # define is omitted, and a second variant of the same source would be compiled.
        reflect_fresnel=material.reflect_fresnel and (reflection or mirror),
        texture=texture is not None,
        texture_mirrored_repeat=texture is not None and texture.wrap == "mirror",
        textured_specular=texture is not None and texture.modulate_specular,
        vertex_colors=obj.mesh.colors is not None and not edges,
        # Only a glTF-style material sets the part of rho_s a vertex colour multiplies.
        vertex_colored_specular=obj.mesh.colors is not None and not edges
        and not material.unlit and any(k > 0 for k in material.vertex_color_specular),
        alpha_mode=alpha_mode(obj),
        unlit=material.unlit and not edges,
        emission_texture=material.emission_texture is not None and not edges,
        specular_texture=material.specular_texture is not None and not edges,
        opacity_texture=material.opacity_texture is not None and not edges,
        surface_outputs=surface_outputs,
    )


def _shadows(scene: Scene, obj: SceneObject) -> tuple[tuple[int, int, bool], ...]:
    """(light index, PCF kernel, six-face map) per shadow-casting light that shades
    ``obj``: lit surfaces under pyshade's own lighting only."""
    if obj.shading not in ("phong", "gouraud", "flat") or scene.lighting == "gl21":
        return ()
    return tuple((j, light.shadow_pcf if light.shadow_filter == "pcf" else 1,
                  light.type == "point")
                 for j, light in enumerate(scene.directed_lights()) if light.casts_shadows)
