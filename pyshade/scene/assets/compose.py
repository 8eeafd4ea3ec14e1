"""Scenes from assets: objects from parts, the file's camera and lights or made ones."""

from __future__ import annotations

from dataclasses import replace

from ..model import Material, Scene, SceneObject, Shading, Transform, validate
from .asset import Asset
from .camera import DEFAULT_SIZE, default_lights, file_camera, orbit_camera


def asset_objects(asset: Asset, shading: Shading = "phong",
                  transform: Transform | None = None) -> list[SceneObject]:
    """One object per part, placed by the part's matrix (after ``transform``, if given)."""
    outer = None if transform is None else transform.matrix()
    objects = []
    for part in asset.parts:
        matrix = part.matrix if outer is None else outer @ part.matrix
        objects.append(SceneObject(part.mesh, part.material, Transform.from_matrix(matrix),
                                   shading, name=part.name, two_sided=part.two_sided))
    return objects


def override_material(file_material: Material, given: Material,
                      keys: set[str]) -> Material:
    """The file's material with the fields a scene file names replaced by its values (a
    named material, ``name = "gold"``, replaces every field). A given ``specular`` also
    drops the file's vertex_color_specular: the scene's rho_s is not the file's base colour."""
    if "name" in keys:
        return given
    fields = {key: getattr(given, key) for key in keys if hasattr(given, key)}
    if "diffuse" in keys and "ambient" not in keys and file_material.ambient is not None:
        fields["ambient"] = given.ambient  # rho_a follows a given rho_d unless named
    if "specular" in keys:  # a rho_s the scene gives is its own: vertex colours leave it
        fields["vertex_color_specular"] = (0.0, 0.0, 0.0)
    return replace(file_material, **fields)


def asset_scene(asset: Asset, size: tuple[int, int] | None = None, azimuth: float | None = None,
                elevation: float | None = None, shading: Shading = "phong") -> Scene:
    """The scene ``pyshade render MODEL`` draws: the file's first camera unless an azimuth
    or elevation is asked for (then an orbit camera framing the model,
    :func:`~.camera.orbit_camera`), the file's lights or the key, fill and back rig
    (:func:`~.camera.default_lights`).

    Its 8-bit images are sRGB-encoded (``output_encoding = "srgb"``): a model file's colours
    and textures are authored as they look on an sRGB display, the textures are decoded
    from sRGB for lighting, so the lit result is encoded back for the display as every
    model viewer does (a linear PNG would store a mid-grey texel lit at full strength as
    55, not 128). Scene files keep their own ``output_encoding``."""
    objects = asset_objects(asset, shading)
    bounds = asset.world_bounds()
    if asset.cameras and azimuth is None and elevation is None:
        camera = file_camera(asset.cameras[0], bounds, size)
    else:
        camera = orbit_camera(bounds, size or DEFAULT_SIZE, 30.0 if azimuth is None else azimuth,
                              20.0 if elevation is None else elevation)
    lights = tuple(asset.lights) or default_lights(camera)
    scene = Scene(camera=camera, lights=lights, objects=tuple(objects), source=asset.path,
                  output_encoding="srgb")
    validate(scene)  # the scene rules, as a scene file is held to them
    return scene
