"""Samplers as arguments: pyshade's own sample_texture.glsl against the texture twin
(pyshade.reference.texture) for each filter and wrap, mipmap levels, a cube map's faces
and a shadow sampler's comparison, with answers worked out independently."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from pyshade.compare.glsl_eval import GlslTexture, GlslTypeError, run_glsl_function
from pyshade.reference import texture as twin
from pyshade.scene import Texture
from pyshade.scene.texels import texture_texels

HERE = Path(__file__).parent / "glsl"
# llvmpipe weighs bilinear texels with 8 fractional bits: a weight is off by at most 1/512,
# a value in [0, 1] by at most 4 of those across the four texels.
BILINEAR_ATOL = 4 / 512


def _texture(tmp_path: Path, rng: np.random.Generator, height: int = 6, **fields: object
             ) -> Texture:
    """A random 8 x ``height`` RGBA image written as a PNG and read back as the twin reads
    it."""
    path = tmp_path / "random.png"
    Image.fromarray(rng.integers(0, 256, (height, 8, 4), dtype=np.uint8)).save(path)
    return Texture(image=str(path), srgb=False, **fields)  # type: ignore[arg-type]


@pytest.mark.parametrize("filter_", ["nearest", "bilinear"])
@pytest.mark.parametrize("wrap", ["repeat", "clamp", "mirror"])
def test_sample_texture_matches_the_twin(backend: str, tmp_path: Path, rng: np.random.Generator,
                                         filter_: str, wrap: str) -> None:
    texture = _texture(tmp_path, rng, filter=filter_, wrap=wrap, scale=(1.5, 2.0))
    # Nearest lookups stay off texel edges, where float rounding may pick either texel.
    uv = rng.uniform(-1.5, 2.5, size=(500, 2)).astype(np.float32)
    if filter_ == "nearest":
        st = twin.fold(uv.astype(np.float64) * texture.scale, wrap == "mirror")
        cell = st * [8, 6]
        uv = uv[np.all(np.abs(cell - np.round(cell)) > 1e-3, axis=1)]
    gl_wrap = "repeat" if wrap == "repeat" else "clamp"  # mirror folds in the GLSL
    gpu = run_glsl_function(
        "texture/sample_texture.glsl", "sample_texture", "vec4",
        {"tex": ("sampler2D", GlslTexture(texture_texels(texture), filter_, gl_wrap)),  # type: ignore[arg-type]
         "uv": ("vec2", uv), "scale": ("vec2", np.tile(texture.scale, (len(uv), 1))),
         "mirror": ("bool", np.full(len(uv), wrap == "mirror"))}, backend=backend)
    expected = twin.sample_texture(texture, uv)
    np.testing.assert_allclose(gpu, expected, atol=BILINEAR_ATOL if filter_ == "bilinear"
                               else 1e-7)


def test_mipmap_levels_match_the_twins_box_filtered_levels(backend: str, tmp_path: Path,
                                                          rng: np.random.Generator) -> None:
    # Square and a power of two: how a driver halves an odd size is its own choice.
    texture = _texture(tmp_path, rng, 8, filter="trilinear", wrap="repeat")
    uv = rng.uniform(0, 1, size=(300, 2)).astype(np.float32)
    lod = rng.uniform(0, 3, size=300).astype(np.float32)
    gpu = run_glsl_function(
        "sampling.glsl", "at_lod", "vec4",
        {"tex": ("sampler2D", GlslTexture(texture_texels(texture), "trilinear", "repeat",
                                          mipmaps=True)),
         "uv": ("vec2", uv), "lod": ("float", lod)}, backend=backend, near=HERE)
    np.testing.assert_allclose(gpu, twin.sample_texture(texture, uv, lod), atol=2 * BILINEAR_ATOL)


def test_a_cube_map_answers_with_the_face_a_direction_points_at(backend: str) -> None:
    faces = np.zeros((6, 4, 4, 4), np.float32)
    for face in range(6):
        faces[face] = [face / 5, 1 - face / 5, 0.5, 1.0]  # one flat colour per face
    directions = np.array([[1, 0.2, -0.1], [-1, 0.3, 0.3], [0.1, 1, 0.2], [0.2, -1, 0],
                           [0.3, 0.1, 1], [-0.2, 0.2, -1]], np.float32)
    gpu = run_glsl_function("sampling.glsl", "cube_at", "vec4",
                            {"cube": ("samplerCube", faces), "direction": ("vec3", directions)},
                            backend=backend, near=HERE)
    np.testing.assert_allclose(gpu, faces[:, 0, 0], atol=1e-7)  # +x, -x, +y, -y, +z, -z


def test_a_shadow_sampler_compares_the_reference_depth(backend: str) -> None:
    depths = np.full((4, 4), 0.5, np.float32)
    depths[:, 2:] = 0.25  # the right half is nearer the light
    position = np.array([[0.2, 0.5, 0.4], [0.2, 0.5, 0.6], [0.8, 0.5, 0.2], [0.8, 0.5, 0.3]],
                        np.float32)
    lit = run_glsl_function("sampling.glsl", "lit_fraction", "float",
                            {"depths": ("sampler2DShadow", depths),
                             "position": ("vec3", position)}, backend=backend, near=HERE)
    assert lit.tolist() == [1.0, 0.0, 1.0, 0.0]  # lit where r <= the stored depth


def test_texture_settings_that_do_not_exist_are_refused() -> None:
    with pytest.raises(GlslTypeError, match="mirrored repeat: fold the coordinate"):
        run_glsl_function("sampling.glsl", "at_lod", "vec4",
                          {"tex": ("sampler2D", GlslTexture(np.zeros((2, 2)), wrap="mirror")),  # type: ignore[arg-type]
                           "uv": ("vec2", [[0, 0]]), "lod": ("float", [0])}, near=HERE)
    with pytest.raises(GlslTypeError, match="pass mipmaps=True"):
        run_glsl_function("sampling.glsl", "at_lod", "vec4",
                          {"tex": ("sampler2D", GlslTexture(np.zeros((2, 2)), "trilinear")),
                           "uv": ("vec2", [[0, 0]]), "lod": ("float", [0])}, near=HERE)
