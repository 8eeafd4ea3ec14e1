"""docs/testing-plugin.md's example of testing a GLSL function that samples a texture:
pyshade's own ``texture/sample_texture.glsl`` held to its NumPy twin
(``pyshade.reference.texture``), with a NumPy image given to the ``sampler2D`` argument.

A sampler argument takes a ``GlslTexture(image, filter, wrap, mipmaps)``: one texture for
every row, the rows varying the coordinates.
"""

import numpy as np
import pytest

from pyshade.reference.texture import sample_texture
from pyshade.scene import Texture
from pyshade.scene.texels import texture_texels
from pyshade.testing import GlslTexture, assert_glsl_close


@pytest.mark.parametrize("wrap", ["repeat", "clamp"])
def test_sample_texture_matches_its_twin(glsl_function, wrap: str) -> None:
    texture = Texture(checker=(4, 4), filter="bilinear", wrap=wrap, scale=(2.0, 2.0))
    image = texture_texels(texture)  # (H, W, 4) linear RGBA, row 0 at t = 0
    rng = np.random.default_rng(2)
    uv = rng.uniform(-1.0, 2.0, size=(2000, 2))
    gpu = glsl_function("texture/sample_texture.glsl", "sample_texture", "vec4",
                        tex=("sampler2D", GlslTexture(image, "bilinear", wrap)),
                        uv=("vec2", uv), scale=("vec2", np.tile(texture.scale, (2000, 1))),
                        mirror=("bool", np.zeros(2000, bool)))
    # GPUs weigh bilinear texels with a few fractional bits (llvmpipe: 8), hence 1/128.
    assert_glsl_close(gpu, sample_texture(texture, uv), atol=1 / 128, inputs={"uv": uv})
