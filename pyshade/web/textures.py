"""The page's textures: each image the variant samples, as the renderer uploads it
(pyshade.gpu.textures), carried as raw texels in base64.

An image (a file's, or bytes embedded in a model) travels as its 8-bit texels, tagged
sRGB when the texture is, so WebGL2 stores it as SRGB8_ALPHA8 and the GPU decodes before
filtering as GL does; a procedural checker as float32 texels (RGBA32F). Rows go bottom
first, as GL's ``texImage2D`` takes them, so v = 0 is the first row as in pyshade render.
Trilinear textures get WebGL's ``generateMipmap``; "mirror" wrap is clamped on the GPU
and folded in GLSL (sample_texture.glsl), as the renderer does.
"""

from __future__ import annotations

import base64
from typing import Any

import numpy as np

from ..gpu.units import MAP_UNITS, TEXTURE_UNIT
from ..outputs.encoding import encode_srgb
from ..scene import Material, Texture
from ..scene.texels import texture_texels
from ..variant.source import ShaderFeatures


def texture_payload(texture: Texture) -> dict[str, Any]:
    """One texture's texels, format, size, filter and wrap, JSON-ready."""
    texels = texture_texels(texture)
    height, width = texels.shape[:2]
    if texture.image is not None or texture.data is not None:
        values = texels.astype(np.float64)
        if texture.srgb:  # back to the file's encoding (exact on 8 bits)
            values[..., :3] = encode_srgb(np.clip(values[..., :3], 0.0, 1.0))
        data = np.round(np.clip(values, 0.0, 1.0) * 255).astype(np.uint8).tobytes()
        format_ = "srgb8_alpha8" if texture.srgb else "rgba8"
    else:
        data = np.ascontiguousarray(texels, np.float32).tobytes()
        format_ = "rgba32f"
    return {"width": int(width), "height": int(height), "format": format_,
            "texels": base64.b64encode(data).decode("ascii"), "filter": texture.filter,
            "repeat": texture.wrap == "repeat"}


def bound_textures(material: Material, features: ShaderFeatures) -> list[dict[str, Any]]:
    """The textures the variant samples, each with its unit and uniforms (the names and
    units pyshade.render.draw.objects binds)."""
    bound = []
    if features.texture and material.texture is not None:
        bound.append({"unit": TEXTURE_UNIT, "sampler": "u_texture",
                      "uniforms": {"u_texture_scale": list(material.texture.scale)},
                      **texture_payload(material.texture)})
    for name, used in (("emission", features.emission_texture),
                       ("specular", features.specular_texture),
                       ("opacity", features.opacity_texture)):
        texture = getattr(material, f"{name}_texture")
        if not used or texture is None:
            continue
        bound.append({"unit": MAP_UNITS[name], "sampler": f"u_{name}_texture",
                      "uniforms": {f"u_{name}_texture_scale": list(texture.scale),
                                   f"u_{name}_texture_mirrored_repeat":
                                       int(texture.wrap == "mirror")},
                      **texture_payload(texture)})
    return bound
