"""Camera, Light, Material, SceneObject and Scene, and the TOML scene loader.

Scenes are TOML files read with :mod:`tomllib` and validated field by field: every bad
field raises :class:`~pyshade.errors.SceneError` naming the file, the key and the
allowed values. The dataclasses can also be built directly from Python.
"""

from __future__ import annotations

import difflib
import math
import tomllib
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field, replace
from functools import lru_cache
from pathlib import Path
from typing import Any, Literal, TypeVar

import numpy as np
import numpy.typing as npt
import pyrr

from . import meshes
from .encoding import ENCODINGS
from .errors import MeshError, SceneError
from .meshes import Mesh

Vec3 = tuple[float, float, float]
Matrix = npt.NDArray[np.float64]
LightType = Literal["directional", "point", "spot", "ambient"]
SpecularModel = Literal["phong", "blinn"]
MaterialKind = Literal["plastic", "metal"]
Shading = Literal["wireframe", "flat", "gouraud", "phong"]

LIGHT_TYPES: tuple[str, ...] = ("directional", "point", "spot", "ambient")
SPECULAR_MODELS: tuple[str, ...] = ("phong", "blinn")
MATERIAL_KINDS: tuple[str, ...] = ("plastic", "metal")
SHADING_MODELS: tuple[str, ...] = ("wireframe", "flat", "gouraud", "phong")
VIEWERS: tuple[str, ...] = ("local", "infinite")
LIGHTING_MODES: tuple[str, ...] = ("pyshade", "gl21")
# glShadeModel's two models: GL_SMOOTH (Gouraud) and GL_FLAT (the provoking vertex's colour).
GL21_SHADING: tuple[str, ...] = ("gouraud", "flat")
Lighting = Literal["pyshade", "gl21"]
MAX_IMAGE_SIDE = 16384
MAX_SHADOW_LIGHTS = 4  # the Phong program declares this many shadow samplers
MAX_POINT_SHADOW_MAP = 4096  # 3 x 4096 wide: within every GL 4.x driver's texture size


Projection = Literal["perspective", "orthographic"]
PROJECTIONS: tuple[str, ...] = ("perspective", "orthographic")


@dataclass(frozen=True)
class Intrinsics:
    """Pinhole intrinsics in OpenCV's convention: pixel (u, v), u right, v down, the centre
    of the top-left pixel at (0, 0); a camera-space point (X, Y, Z), Y down, Z forward,
    lands at u = fx X / Z + cx, v = fy Y / Z + cy."""

    fx: float
    fy: float
    cx: float
    cy: float

    def matrix(self) -> Matrix:
        """K = [[fx, 0, cx], [0, fy, cy], [0, 0, 1]]."""
        return np.array([[self.fx, 0.0, self.cx], [0.0, self.fy, self.cy], [0.0, 0.0, 1.0]])

    def scaled(self, from_size: tuple[int, int], to_size: tuple[int, int]) -> Intrinsics:
        """The same camera at another image size (pixel centres map to pixel centres)."""
        sx, sy = to_size[0] / from_size[0], to_size[1] / from_size[1]
        return Intrinsics(self.fx * sx, self.fy * sy, (self.cx + 0.5) * sx - 0.5,
                          (self.cy + 0.5) * sy - 0.5)


@dataclass(frozen=True)
class Camera:
    """A camera looking from ``eye`` at ``target``, ``up`` toward the image's top.

    Perspective by vertical field of view ``fov_y`` (degrees), or by pinhole
    ``intrinsics`` (OpenCV convention; they replace ``fov_y``), or orthographic with
    ``ortho_height`` world units from the image's bottom to its top.
    """

    eye: Vec3 = (0.0, 0.0, 3.0)
    target: Vec3 = (0.0, 0.0, 0.0)
    up: Vec3 = (0.0, 1.0, 0.0)
    fov_y: float = 45.0
    near: float = 0.1
    far: float = 100.0
    size: tuple[int, int] = (256, 256)  # width, height in pixels
    projection: Projection = "perspective"
    ortho_height: float = 2.0
    intrinsics: Intrinsics | None = None
    name: str = "camera"

    def view_matrix(self) -> Matrix:
        """World to eye space, for column vectors (pyrr's row-vector matrix, transposed)."""
        look = pyrr.matrix44.create_look_at(
            np.array(self.eye, float), np.array(self.target, float), np.array(self.up, float)
        )
        return np.asarray(look, dtype=np.float64).T.copy()

    def projection_matrix(self, size: tuple[int, int] | None = None) -> Matrix:
        """Eye to clip space, for column vectors: OpenGL's perspective or orthographic
        matrix, or the off-centre frustum of the intrinsics (the y flip from OpenCV's
        y-down image to GL's y-up window happens here, once)."""
        width, height = size or self.size
        near, far = self.near, self.far
        if self.projection == "orthographic":
            top = self.ortho_height / 2
            right = top * width / height
            projection = pyrr.matrix44.create_orthogonal_projection(
                -right, right, -top, top, near, far)
            return np.asarray(projection, dtype=np.float64).T.copy()
        if self.intrinsics is not None:
            k = self.intrinsics.scaled(self.size, (width, height))
            return np.array([
                [2 * k.fx / width, 0.0, 1 - 2 * (k.cx + 0.5) / width, 0.0],
                [0.0, 2 * k.fy / height, 2 * (k.cy + 0.5) / height - 1, 0.0],
                [0.0, 0.0, (far + near) / (near - far), 2 * far * near / (near - far)],
                [0.0, 0.0, -1.0, 0.0],
            ])
        projection = pyrr.matrix44.create_perspective_projection(
            self.fov_y, width / height, near, far)
        return np.asarray(projection, dtype=np.float64).T.copy()

    def view_direction(self) -> npt.NDArray[np.float64]:
        """The unit vector from the target toward the eye (the infinite viewer's v)."""
        d = np.subtract(self.eye, self.target, dtype=np.float64)
        unit: npt.NDArray[np.float64] = d / np.linalg.norm(d)
        return unit

    def forward(self) -> npt.NDArray[np.float64]:
        """The unit viewing direction (eye toward target): depth is measured along it."""
        return -self.view_direction()

    def intrinsics_matrix(self, size: tuple[int, int] | None = None) -> Matrix:
        """OpenCV's K for this perspective camera (from ``fov_y`` or its intrinsics)."""
        width, height = size or self.size
        if self.projection != "perspective":
            raise ValueError("an orthographic camera has no pinhole intrinsics")
        if self.intrinsics is not None:
            return self.intrinsics.scaled(self.size, (width, height)).matrix()
        f = height / (2 * math.tan(math.radians(self.fov_y) / 2))
        return Intrinsics(f, f, (width - 1) / 2, (height - 1) / 2).matrix()

    def opencv_extrinsics(self) -> tuple[Matrix, npt.NDArray[np.float64]]:
        """(R, t) with X_camera = R X_world + t, OpenCV's axes (x right, y down, z forward)."""
        view = self.view_matrix()  # GL eye axes: x right, y up, z backward
        flip = np.diag([1.0, -1.0, -1.0])
        return flip @ view[:3, :3], flip @ view[:3, 3]

    @classmethod
    def from_opencv(cls, K: npt.ArrayLike, R: npt.ArrayLike, t: npt.ArrayLike,
                    size: tuple[int, int], near: float = 0.1, far: float = 100.0,
                    name: str = "camera") -> Camera:
        """A camera from OpenCV's K (3 x 3), R (3 x 3) and t (3,): X_cam = R X_world + t."""
        K, R, t = np.asarray(K, float), np.asarray(R, float), np.asarray(t, float).reshape(3)
        eye = -R.T @ t
        forward = R.T @ np.array([0.0, 0.0, 1.0])
        up = -(R.T @ np.array([0.0, 1.0, 0.0]))
        intrinsics = Intrinsics(float(K[0, 0]), float(K[1, 1]), float(K[0, 2]), float(K[1, 2]))
        return cls(eye=tuple(eye), target=tuple(eye + forward), up=tuple(up),  # type: ignore[arg-type]
                   near=near, far=far, size=size, intrinsics=intrinsics, name=name)


@dataclass(frozen=True)
class Light:
    """A light with its own RGB ambient (La), diffuse (Ld) and specular (Ls) intensity.

    ``direction`` points toward the light for a directional light and along the cone's
    axis (away from the light) for a spot. Ambient lights add ``La * rho_a`` everywhere.
    """

    type: LightType = "directional"
    ambient: Vec3 = (0.0, 0.0, 0.0)
    diffuse: Vec3 = (1.0, 1.0, 1.0)
    specular: Vec3 = (1.0, 1.0, 1.0)
    position: Vec3 = (0.0, 0.0, 0.0)
    direction: Vec3 = (0.0, 0.0, 1.0)
    attenuation: Vec3 = (1.0, 0.0, 0.0)  # kc, kl, kq
    spot_cutoff: float = 30.0  # degrees, half-angle of the cone
    spot_exponent: float = 0.0
    # Shadow maps (Phong shading; a point light's map is six faces of this size): the
    # map's resolution (a power of two), "none" or "pcf" filtering with a pcf x pcf
    # kernel, a constant depth bias and a slope-scaled one (polygon offset factor).
    casts_shadows: bool = False
    shadow_map_size: int = 1024
    shadow_filter: Literal["none", "pcf"] = "pcf"
    shadow_pcf: int = 3
    shadow_bias: float = 0.0005
    shadow_slope_bias: float = 2.0

    @property
    def spot_cos_cutoff(self) -> float:
        return math.cos(math.radians(self.spot_cutoff))


AlphaMode = Literal["opaque", "mask", "blend"]
ALPHA_MODES: tuple[str, ...] = ("opaque", "mask", "blend")
TextureFilter = Literal["nearest", "bilinear", "trilinear"]
TextureWrap = Literal["repeat", "clamp", "mirror"]
TEXTURE_FILTERS: tuple[str, ...] = ("nearest", "bilinear", "trilinear")
TEXTURE_WRAPS: tuple[str, ...] = ("repeat", "clamp", "mirror")


@dataclass(frozen=True)
class Texture:
    """An image (PNG, JPEG, ... read with Pillow) or a procedural checker that modulates
    rho_d and rho_a (and rho_s with ``modulate_specular``) by the sampled colour.

    ``srgb``: the image's colours are sRGB-encoded (PNG/JPEG photographs and paintings)
    and are decoded to linear before filtering; False for data textures. A checker's
    colours are linear. ``scale`` multiplies the texture coordinates (tiling).
    """

    image: str | None = None
    checker: tuple[int, int] | None = None   # squares along u and v
    checker_colors: tuple[Vec3, Vec3] = ((1.0, 1.0, 1.0), (0.2, 0.2, 0.2))
    filter: TextureFilter = "bilinear"
    wrap: TextureWrap = "repeat"
    srgb: bool = True
    scale: tuple[float, float] = (1.0, 1.0)
    modulate_specular: bool = False
    # The encoded image file itself (PNG, JPEG, ...), for images that live inside another
    # file (a .glb's buffer views, a data URI); ``image`` then only names it in reports.
    data: bytes | None = field(default=None, repr=False)

    def texels(self) -> npt.NDArray[np.float32]:
        """The texture as linear RGBA float32, (H, W, 4), row 0 at the bottom (t = 0)."""
        if self.data is not None:
            return _texels_from_bytes(self.data, self.image or "<embedded image>", self.srgb)
        return _texels(self.image, _mtime(self.image), self.checker, self.checker_colors,
                       self.srgb)


def _mtime(path: str | None) -> float:
    return Path(path).stat().st_mtime if path and Path(path).exists() else 0.0


def srgb_to_linear(c: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
    """The sRGB decoding function (IEC 61966-2-1), as GL applies it to sRGB textures."""
    linear: npt.NDArray[np.float64] = np.where(c <= 0.04045, c / 12.92,
                                               ((c + 0.055) / 1.055) ** 2.4)
    return linear


@lru_cache(maxsize=16)
def _texels(image: str | None, mtime: float, checker: tuple[int, int] | None,
            colors: tuple[Vec3, Vec3], srgb: bool) -> npt.NDArray[np.float32]:
    from PIL import Image, UnidentifiedImageError

    if checker is not None:
        squares_u, squares_v = checker
        size = 16  # texels per square
        ii, jj = np.meshgrid(np.arange(squares_v * size), np.arange(squares_u * size),
                             indexing="ij")
        odd = ((ii // size) + (jj // size)) % 2 == 1
        rgb = np.where(odd[..., None], np.asarray(colors[1]), np.asarray(colors[0]))
        out = np.concatenate([rgb, np.ones((*odd.shape, 1))], axis=-1)
        return out.astype(np.float32)
    assert image is not None
    try:
        with Image.open(image) as picture:
            array = np.asarray(picture.convert("RGBA"), dtype=np.float64) / 255.0
    except (OSError, UnidentifiedImageError) as exc:
        raise SceneError(image, "<image>", f"cannot be read as an image ({exc})") from None
    if srgb:
        array[..., :3] = srgb_to_linear(array[..., :3])
    return np.flipud(array).astype(np.float32).copy()  # GL's t = 0 is the bottom row


@lru_cache(maxsize=16)
def _texels_from_bytes(data: bytes, name: str, srgb: bool) -> npt.NDArray[np.float32]:
    import io

    from PIL import Image, UnidentifiedImageError

    try:
        with Image.open(io.BytesIO(data)) as picture:
            array = np.asarray(picture.convert("RGBA"), dtype=np.float64) / 255.0
    except (OSError, UnidentifiedImageError) as exc:
        raise SceneError(name, "<image>", f"cannot be read as an image ({exc})") from None
    if srgb:
        array[..., :3] = srgb_to_linear(array[..., :3])
    return np.flipud(array).astype(np.float32).copy()


@dataclass(frozen=True)
class Environment:
    """What reflective surfaces reflect: a cube map from six square images (+x, -x, +y,
    -y, +z, -z, rows top down as GL's cube-map convention has them), one equirectangular
    image, or a procedural sky (zenith, horizon and ground colours, linear)."""

    faces: tuple[str, ...] | None = None
    equirect: str | None = None
    sky: tuple[Vec3, Vec3, Vec3] = ((0.25, 0.45, 0.85), (0.9, 0.9, 0.95), (0.3, 0.25, 0.2))
    size: int = 128                        # face size for the sky and equirect resampling
    filter: Literal["nearest", "bilinear"] = "bilinear"
    srgb: bool = True
    # World to map directions: a reflected ray r is looked up at orientation @ r (rows).
    # TOML's rotate = [x, y, z] turns the map by those angles; a mirror's pass reflects it.
    orientation: tuple[Vec3, Vec3, Vec3] = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))

    def __post_init__(self) -> None:
        m = np.asarray(self.orientation, np.float64)
        if m.shape != (3, 3) or not np.isfinite(m).all() \
                or not np.allclose(m @ m.T, np.eye(3), atol=1e-6):
            raise ValueError("an environment's orientation must be a 3 x 3 rotation (or "
                             f"reflection) matrix, got {m.tolist()!r}")
        object.__setattr__(self, "orientation", _matrix3(m))  # hashable rows

    def unoriented(self) -> Environment:
        """The same map, unturned: what its cube-map texels depend on."""
        return replace(self, orientation=Environment.orientation)

    def faces_texels(self) -> npt.NDArray[np.float32]:
        """(6, N, N, 4) linear texels, face order +x, -x, +y, -y, +z, -z; row = t * N."""
        from .reference.environment import environment_faces

        return environment_faces(self)


@dataclass(frozen=True)
class Material:
    """Reflection coefficients rho_a, rho_d, rho_s (RGB), emission and exponent f.

    ``ambient`` defaults to ``diffuse`` (rho_a = rho_d, the classic model's convention). ``kind``
    "plastic" has a grey rho_s (highlights in the light's colour); "metal" a rho_s
    tinted by the metal (the default for a metal without ``specular`` is rho_d) and,
    with ``fresnel``, a highlight whose colour varies across it (Schlick's Fresnel,
    F = rho_s + (1 - rho_s)(1 - cos(h, v))^5, in place of rho_s).
    """

    diffuse: Vec3 = (0.8, 0.8, 0.8)
    ambient: Vec3 | None = None
    specular: Vec3 = (0.5, 0.5, 0.5)
    emission: Vec3 = (0.0, 0.0, 0.0)
    shininess: float = 32.0
    specular_model: SpecularModel = "blinn"
    kind: MaterialKind = "plastic"
    fresnel: bool = False
    texture: Texture | None = None
    # Mirror reflection of the scene's environment, mixed in by this weight (or by
    # Schlick's Fresnel with this weight as F0, with reflect_fresnel); Phong shading.
    reflectivity: float = 0.0
    reflect_fresnel: bool = False
    # A planar mirror instead: the scene reflected in this (flat) object's plane, drawn by
    # a second pass and mixed in by the same weight.
    mirror: bool = False
    # Coverage: alpha = opacity x texel alpha x vertex alpha. "opaque" ignores alpha (as
    # glTF's OPAQUE does); "mask" discards where alpha < alpha_cutoff; "blend" draws the
    # object after the opaque ones, back to front, as C = a C_src + (1 - a) C_dst.
    opacity: float = 1.0
    alpha_mode: AlphaMode = "opaque"
    alpha_cutoff: float = 0.5
    # Colour only, no lighting: rho_d (x texel x vertex colour) + emission (MTL illum 0,
    # glTF KHR_materials_unlit).
    unlit: bool = False
    # Further maps from mesh files: emission x texel (glTF emissiveTexture), rho_s x texel
    # (MTL map_Ks), opacity x texel's first channel (MTL map_d).
    emission_texture: Texture | None = None
    specular_texture: Texture | None = None
    opacity_texture: Texture | None = None

    @property
    def rho_a(self) -> Vec3:
        """The ambient coefficient in effect: ``ambient``, else ``diffuse``."""
        return self.diffuse if self.ambient is None else self.ambient


@dataclass(frozen=True)
class Transform:
    """Scale, then rotate (degrees about x, then y, then z), then translate; or a whole
    4 x 4 ``model`` matrix (row-major, column vectors), as a scene graph gives it."""

    translate: Vec3 = (0.0, 0.0, 0.0)
    rotate: Vec3 = (0.0, 0.0, 0.0)
    scale: Vec3 = (1.0, 1.0, 1.0)
    model: tuple[tuple[float, float, float, float], ...] | None = None

    @classmethod
    def from_matrix(cls, matrix: npt.ArrayLike) -> Transform:
        m = np.asarray(matrix, np.float64)
        if m.shape != (4, 4) or not np.isfinite(m).all():
            raise ValueError(f"a model matrix must be a finite 4 x 4 array, got {m.shape}")
        if abs(np.linalg.det(m[:3, :3])) < 1e-300:
            raise ValueError("the model matrix is singular (it flattens the object)")
        rows = [(float(r[0]), float(r[1]), float(r[2]), float(r[3])) for r in m]
        return cls(model=tuple(rows))

    def matrix(self) -> Matrix:
        if self.model is not None:
            return np.array(self.model, np.float64)
        rx, ry, rz = (math.radians(a) for a in self.rotate)
        cx, sx, cy, sy, cz, sz = (math.cos(rx), math.sin(rx), math.cos(ry), math.sin(ry),
                                  math.cos(rz), math.sin(rz))
        about_x = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
        about_y = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
        about_z = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
        matrix = np.eye(4)
        matrix[:3, :3] = about_z @ about_y @ about_x @ np.diag(self.scale)  # x first
        matrix[:3, 3] = self.translate
        return matrix


@dataclass(frozen=True)
class SceneObject:
    """A mesh drawn with a material, a transform and a shading model.

    Shading models: ``wireframe`` (edges only, hidden lines removed by depth; in
    ``edge_color``, default rho_d, or lit per fragment with ``lit_edges``), ``flat``
    (once per face, true face normal, at the centroid), ``gouraud`` (once per vertex,
    colours interpolated), ``phong`` (once per fragment, normal re-normalised).
    """

    mesh: Mesh
    material: Material = field(default_factory=Material)
    transform: Transform = field(default_factory=Transform)
    shading: Shading = "phong"
    name: str = "object"
    edge_color: Vec3 | None = None
    lit_edges: bool = False
    # Two-sided lighting for this object alone (glTF doubleSided); None: the scene's.
    two_sided: bool | None = None

    @property
    def wire_color(self) -> Vec3:
        return self.material.diffuse if self.edge_color is None else self.edge_color


@dataclass(frozen=True)
class Scene:
    """Everything one image needs. ``background`` is RGBA; colours are linear."""

    camera: Camera = field(default_factory=Camera)
    lights: tuple[Light, ...] = ()
    objects: tuple[SceneObject, ...] = ()
    global_ambient: Vec3 = (0.0, 0.0, 0.0)
    background: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)
    viewer: Literal["local", "infinite"] = "local"
    two_sided: bool = False
    gated_specular: bool = True
    achromatic: bool = False
    lighting: Lighting = "pyshade"
    separate_specular: bool = False
    source: str = "<scene>"
    cameras: tuple[Camera, ...] = ()  # more views of the scene, besides ``camera``
    environment: Environment | None = None
    # How 8-bit and 16-bit images encode the linear intensities: "linear" writes
    # round(clamp(I) * 255); "srgb" applies IEC 61966-2-1's transfer function first.
    output_encoding: Literal["linear", "srgb"] = "linear"

    def two_sided_for(self, obj: SceneObject) -> bool:
        """Two-sided lighting for ``obj``: its own ``two_sided``, else the scene's."""
        return self.two_sided if obj.two_sided is None else obj.two_sided

    def views(self) -> tuple[Camera, ...]:
        """Every camera of the scene, ``camera`` first."""
        return (self.camera, *self.cameras)

    def seen_by(self, camera: Camera) -> Scene:
        """The scene drawn from ``camera``."""
        return replace(self, camera=camera, cameras=())

    def prepared(self) -> Scene:
        """The scene as the renderers draw it: in achromatic mode every colour becomes
        its luminance, so the equation runs on a single intensity (in all channels)."""
        if not self.achromatic:
            return self
        lights = tuple(replace(light, ambient=_grey(light.ambient), diffuse=_grey(light.diffuse),
                               specular=_grey(light.specular)) for light in self.lights)
        objects = tuple(replace(obj, material=replace(
            obj.material, diffuse=_grey(obj.material.diffuse),
            ambient=_grey(obj.material.rho_a), specular=_grey(obj.material.specular),
            emission=_grey(obj.material.emission)),
            edge_color=None if obj.edge_color is None else _grey(obj.edge_color))
            for obj in self.objects)
        return replace(self, lights=lights, objects=objects,
                       global_ambient=_grey(self.global_ambient), achromatic=False)

    def with_size(self, size: tuple[int, int]) -> Scene:
        return replace(self, camera=replace(self.camera, size=size))

    def total_global_ambient(self) -> npt.NDArray[np.float64]:
        """global_ambient plus the La of every ambient-type light."""
        total = np.array(self.global_ambient, dtype=np.float64)
        for light in self.lights:
            if light.type == "ambient":
                total += light.ambient
        return total

    def directed_lights(self) -> tuple[Light, ...]:
        """The lights with a direction or position (all but ambient-type lights)."""
        return tuple(light for light in self.lights if light.type != "ambient")

    def mirror_index(self) -> int | None:
        """The index of the planar mirror among ``objects``, or None."""
        mirrors = [i for i, o in enumerate(self.objects)
                   if o.material.mirror and o.material.reflectivity > 0]
        return mirrors[0] if mirrors else None

    def mirrored(self) -> tuple[Scene, npt.NDArray[np.float64]]:
        """What the mirror shows, and the plane that bounds it.

        Every other object and every light reflected in the mirror's plane n.x + d = 0
        (n toward the camera), x' = x - 2 (n.x + d) n; the camera stays. Seen from the
        camera, a reflected point is lit exactly as the real point seen from the camera's
        mirror image, which is what the mirror shows. Returns that scene and the plane
        (4,) -(n, d) that keeps what lies behind the mirror after reflection: the real
        scene in front of it (the GPU clips by it, gl_ClipDistance[0] >= 0).
        """
        index = self.mirror_index()
        if index is None:
            raise ValueError("the scene has no mirror (a material with mirror = true)")
        n, d = mirror_plane(self.objects[index], self.camera.eye)
        reflect = np.eye(4)
        reflect[:3, :3] -= 2.0 * np.outer(n, n)
        reflect[:3, 3] = -2.0 * d * n
        objects = tuple(replace(o, transform=Transform.from_matrix(reflect @ o.transform.matrix()))
                        for i, o in enumerate(self.objects) if i != index)

        def point(p: Vec3) -> Vec3:
            x = reflect[:3, :3] @ np.asarray(p, np.float64) + reflect[:3, 3]
            return (float(x[0]), float(x[1]), float(x[2]))

        def direction(v: Vec3) -> Vec3:
            x = reflect[:3, :3] @ np.asarray(v, np.float64)
            return (float(x[0]), float(x[1]), float(x[2]))

        lights = tuple(replace(light, position=point(light.position),
                               direction=direction(light.direction)) for light in self.lights)
        plane = -np.array([*n, d])
        environment = self.environment
        if environment is not None:  # a reflected ray r' is the real ray reflect @ r'
            environment = replace(environment, orientation=_matrix3(
                np.asarray(environment.orientation) @ reflect[:3, :3]))
        return replace(self, objects=objects, lights=lights, cameras=(),
                       environment=environment), plane


def mirror_plane(obj: SceneObject, eye: Vec3) -> tuple[npt.NDArray[np.float64], float]:
    """(n, d): the world-space plane n.x + d = 0 of a flat object, unit n toward ``eye``.

    Raises ValueError when the object is not flat (its vertices off their best-fitting
    plane by more than 1e-6 of its size)."""
    model = obj.transform.matrix()
    points = obj.mesh.positions.astype(np.float64) @ model[:3, :3].T + model[:3, 3]
    centre = points.mean(axis=0)
    _, spread, axes = np.linalg.svd(points - centre, full_matrices=False)
    n = axes[-1]
    size = float(spread[0]) or 1.0
    if len(points) < 3 or float(np.abs((points - centre) @ n).max()) > 1e-6 * size \
            or spread[1] <= 1e-9 * size:
        raise ValueError(f"a mirror must be flat: {obj.name}'s vertices do not lie on one "
                         "plane (use mesh = \"plane\" or a flat mesh)")
    if float(n @ (np.asarray(eye, np.float64) - centre)) < 0:
        n = -n
    return n, float(-n @ centre)


# Rec. 709 luminance of linear RGB: the single intensity of achromatic mode.
LUMINANCE = (0.2126, 0.7152, 0.0722)


def _grey(color: Vec3) -> Vec3:
    y = sum(w * c for w, c in zip(LUMINANCE, color, strict=True))
    return (y, y, y)


# --------------------------------------------------------------------------- loading

T = TypeVar("T")


class _Table:
    """One TOML table being read: takes keys, checks them, reports leftovers as unknown."""

    def __init__(self, source: str, prefix: str, data: Any) -> None:
        self.source = source
        self.prefix = prefix
        if not isinstance(data, Mapping):
            raise SceneError(source, prefix or "<top>", f"must be a table, got {_kind(data)}")
        self.data = dict(data)
        self.used: set[str] = set()

    def key(self, name: str) -> str:
        return f"{self.prefix}.{name}" if self.prefix else name

    def has(self, name: str) -> bool:
        return name in self.data

    def get(self, name: str, parse: Callable[[str, str, Any], T], default: T) -> T:
        self.used.add(name)
        if name not in self.data:
            return default
        return parse(self.source, self.key(name), self.data[name])

    def finish(self, allowed_extra: tuple[str, ...] = ()) -> None:
        known = self.used | set(allowed_extra)
        for name in self.data:
            if name not in known:
                close = difflib.get_close_matches(name, sorted(known), n=1)
                hint = f"; did you mean {close[0]!r}?" if close else ""
                raise SceneError(self.source, self.key(name), f"unknown key{hint}",
                                 ", ".join(sorted(known)))


def _kind(value: Any) -> str:
    return {bool: "a boolean", int: "an integer", float: "a float", str: "a string",
            list: "an array", dict: "a table"}.get(type(value), type(value).__name__)


def _number(source: str, key: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise SceneError(source, key, f"must be a number, got {_kind(value)} {value!r}")
    if not math.isfinite(value):
        raise SceneError(source, key, f"must be finite, got {value!r}")
    return float(value)


def _ranged(low: float | None = None, high: float | None = None, *, low_open: bool = False,
            high_open: bool = False) -> Callable[[str, str, Any], float]:
    def parse(source: str, key: str, value: Any) -> float:
        number = _number(source, key, value)
        too_low = low is not None and (number <= low if low_open else number < low)
        too_high = high is not None and (number >= high if high_open else number > high)
        if too_low or too_high:
            left = "(" if low_open else "["
            right = ")" if high_open else "]"
            lowest = "-inf" if low is None else low
            highest = "inf" if high is None else high
            span = f"{left}{lowest}, {highest}{right}"
            raise SceneError(source, key, f"{number!r} is out of range", span)
        return number
    return parse


# Bounds that keep every float32 product in the shaders finite (see the README's table of
# extremes): coordinates up to 1e12 in magnitude, intensities and coefficients up to 1e6.
MAX_COORDINATE = 1e12
MAX_INTENSITY = 1e6


def _vector(length: int, *, non_negative: bool = False,
            limit: float = MAX_COORDINATE) -> Callable[[str, str, Any], Any]:
    def parse(source: str, key: str, value: Any) -> tuple[float, ...]:
        if not isinstance(value, list) or len(value) != length:
            raise SceneError(source, key, f"must be an array of {length} numbers, got "
                             f"{_kind(value)} {value!r}")
        numbers = tuple(_number(source, f"{key}[{i}]", v) for i, v in enumerate(value))
        if non_negative and any(n < 0 for n in numbers):
            raise SceneError(source, key, f"must not be negative, got {list(numbers)}",
                             "numbers >= 0")
        if any(abs(n) > limit for n in numbers):
            raise SceneError(source, key, f"{list(numbers)} is too large for float32 "
                             "shading", f"magnitudes up to {limit:g}")
        return numbers
    return parse


_vec3 = _vector(3)
_rgb = _vector(3, non_negative=True, limit=MAX_INTENSITY)


def _color(source: str, key: str, value: Any) -> Vec3:
    """An RGB colour [r, g, b] >= 0, or one number for a grey (achromatic) one."""
    if isinstance(value, int | float) and not isinstance(value, bool):
        grey = _ranged(0, MAX_INTENSITY)(source, key, value)
        return (grey, grey, grey)
    color: Vec3 = _rgb(source, key, value)
    return color


def _rgba(source: str, key: str, value: Any) -> tuple[float, float, float, float]:
    numbers = _vector(4, non_negative=True)(source, key, value)
    if any(n > 1 for n in numbers):
        raise SceneError(source, key, f"must lie in [0, 1], got {list(numbers)}")
    return numbers  # type: ignore[no-any-return]


def _choice(choices: tuple[str, ...]) -> Callable[[str, str, Any], Any]:
    def parse(source: str, key: str, value: Any) -> str:
        if not isinstance(value, str) or value not in choices:
            raise SceneError(source, key, f"unknown value {value!r}", ", ".join(choices))
        return value
    return parse


def _boolean(source: str, key: str, value: Any) -> bool:
    if not isinstance(value, bool):
        raise SceneError(source, key, f"must be true or false, got {_kind(value)} {value!r}")
    return value


def _string(source: str, key: str, value: Any) -> str:
    if not isinstance(value, str) or not value:
        raise SceneError(source, key, f"must be a non-empty string, got {_kind(value)} {value!r}")
    return value


def _int_pair(low: int, high: int) -> Callable[[str, str, Any], tuple[int, int]]:
    def parse(source: str, key: str, value: Any) -> tuple[int, int]:
        ok = (isinstance(value, list) and len(value) == 2
              and all(isinstance(v, int) and not isinstance(v, bool) for v in value))
        if not ok:
            raise SceneError(source, key, f"must be an array of 2 integers, got {value!r}")
        if not all(low <= v <= high for v in value):
            raise SceneError(source, key, f"{value!r} is out of range", f"integers {low}..{high}")
        return (value[0], value[1])
    return parse


def parse_size(source: str, key: str, value: Any) -> tuple[int, int]:
    """An image size [width, height], each 1..16384 pixels."""
    return _int_pair(1, MAX_IMAGE_SIDE)(source, key, value)


def _not_degenerate(source: str, key: str, vector: tuple[float, ...]) -> None:
    if not any(vector):
        raise SceneError(source, key, "must not be the zero vector (it has no direction)")


def _intrinsics(source: str, key: str, value: Any) -> Intrinsics:
    if isinstance(value, Mapping):
        table = _Table(source, key, value)
        numbers = [table.get(name, _number, None) for name in ("fx", "fy", "cx", "cy")]
        table.finish()
        if any(n is None for n in numbers):
            raise SceneError(source, key, "needs fx, fy, cx and cy")
    else:
        numbers = list(_vector(4)(source, key, value))
    fx, fy, cx, cy = (float(n) for n in numbers)  # type: ignore[arg-type]
    return Intrinsics(fx, fy, cx, cy)


def _camera(source: str, data: Any, prefix: str = "camera",
            name: str = "camera") -> Camera:
    table = _Table(source, prefix, data)
    d = Camera()
    camera = Camera(
        eye=table.get("eye", _vec3, d.eye),
        target=table.get("target", _vec3, d.target),
        up=table.get("up", _vec3, d.up),
        fov_y=table.get("fov_y", _ranged(0, 180, low_open=True, high_open=True), d.fov_y),
        near=table.get("near", _ranged(0, MAX_COORDINATE, low_open=True), d.near),
        far=table.get("far", _ranged(0, MAX_COORDINATE, low_open=True), d.far),
        size=table.get("size", parse_size, d.size),
        projection=table.get("projection", _choice(PROJECTIONS), d.projection),
        ortho_height=table.get("ortho_height", _ranged(0, MAX_COORDINATE, low_open=True),
                               d.ortho_height),
        intrinsics=table.get("intrinsics", _intrinsics, None),
        name=table.get("name", _string, name),
    )
    table.finish()
    if camera.intrinsics is not None:
        k, (width, height) = camera.intrinsics, camera.size
        where = table.key("intrinsics")
        if camera.projection == "orthographic":
            raise SceneError(source, where, "an orthographic camera has no pinhole intrinsics")
        if table.has("fov_y"):
            raise SceneError(source, table.key("fov_y"), "conflicts with intrinsics (they fix "
                             "the field of view); give one of them")
        if not (k.fx > 0 and k.fy > 0):
            raise SceneError(source, where, f"fx and fy must be positive, got {k.fx}, {k.fy}")
        if not (-0.5 <= k.cx <= width - 0.5 and -0.5 <= k.cy <= height - 0.5):
            raise SceneError(source, where, f"principal point ({k.cx}, {k.cy}) lies outside "
                             f"the {width}x{height} image; intrinsics and size disagree",
                             f"cx in [-0.5, {width - 0.5}], cy in [-0.5, {height - 0.5}]")
    if camera.far <= camera.near:
        raise SceneError(source, f"{prefix}.far", f"must be greater than {prefix}.near "
                         f"({camera.near}), got {camera.far}")
    view = np.subtract(camera.target, camera.eye)
    if not np.any(view):
        raise SceneError(source, f"{prefix}.target", f"equals {prefix}.eye; the camera has no "
                         "view direction")
    _not_degenerate(source, f"{prefix}.up", camera.up)
    if np.linalg.norm(np.cross(view, camera.up)) <= 1e-9 * np.linalg.norm(view) * np.linalg.norm(
            camera.up):
        raise SceneError(source, f"{prefix}.up", "is parallel to the view direction; pick an "
                         "up vector that is not")
    return camera


def _cameras(source: str, top: _Table) -> tuple[Camera, tuple[Camera, ...]]:
    """[camera], or [[cameras]] (several views of one scene, the first the main one)."""
    if top.has("camera") and top.has("cameras"):
        raise SceneError(source, "cameras", "give either [camera] or [[cameras]], not both")
    if not top.has("cameras"):
        return _camera(source, top.data.get("camera", {})), ()
    nothing: list[Any] = []
    listed = top.get("cameras", _array_of_tables, nothing)
    if not listed:
        raise SceneError(source, "cameras", "is empty; add a [[cameras]] table")
    cameras = [_camera(source, item, f"cameras[{i}]", f"camera{i}")
               for i, item in enumerate(listed)]
    names = [c.name for c in cameras]
    for i, name in enumerate(names):
        if names.index(name) != i:
            raise SceneError(source, f"cameras[{i}].name", f"{name!r} is used twice; camera "
                             "names must be unique (they name the output files)")
    return cameras[0], tuple(cameras[1:])


def _sky_colours(source: str, key: str, value: Any) -> tuple[Vec3, Vec3, Vec3]:
    if not isinstance(value, list) or len(value) != 3:
        raise SceneError(source, key, "must be three colours: zenith, horizon, ground")
    return (_color(source, f"{key}[0]", value[0]), _color(source, f"{key}[1]", value[1]),
            _color(source, f"{key}[2]", value[2]))


def _environment(base_dir: Path) -> Callable[[str, str, Any], Environment]:
    def parse(source: str, key: str, value: Any) -> Environment:
        if value == "sky":
            value = {}
        table = _Table(source, key, value)

        def image(src: str, k: str, v: Any) -> str:
            path = Path(_string(src, k, v))
            path = path if path.is_absolute() else base_dir / path
            if not path.is_file():
                raise SceneError(src, k, f"image {str(path)!r} does not exist")
            return str(path)

        faces = table.get("faces", lambda s, k, v: v, None)
        if faces is not None:
            if not isinstance(faces, list) or len(faces) != 6:
                raise SceneError(source, table.key("faces"), "must list six images: +x, -x, "
                                 "+y, -y, +z, -z")
            faces = tuple(image(source, f"{table.key('faces')}[{i}]", f)
                          for i, f in enumerate(faces))
        sky = table.get("sky", _sky_colours, Environment().sky)
        environment = Environment(
            faces=faces, equirect=table.get("equirect", image, None), sky=sky,
            size=table.get("size", _power_of_two, 128),
            filter=table.get("filter", _choice(("nearest", "bilinear")), "bilinear"),
            srgb=table.get("srgb", _boolean, True),
            orientation=_matrix3(Transform(rotate=table.get(
                "rotate", _vector(3), (0.0, 0.0, 0.0))).matrix()[:3, :3].T))
        table.finish()
        if environment.faces and environment.equirect:
            raise SceneError(source, key, "give faces or equirect, not both")
        try:
            environment.faces_texels()
        except SceneError as exc:
            raise SceneError(source, key, f"{exc.key}: {exc.problem}") from None
        return environment
    return parse


def _matrix3(m: npt.NDArray[np.float64]) -> tuple[Vec3, Vec3, Vec3]:
    rows = [(float(r[0]), float(r[1]), float(r[2])) for r in m]
    return (rows[0], rows[1], rows[2])


def _power_of_two(source: str, key: str, value: Any) -> int:
    ok = isinstance(value, int) and not isinstance(value, bool) and 16 <= value <= 8192 \
        and value & (value - 1) == 0
    if not ok:
        raise SceneError(source, key, f"{value!r} is not a positive power of two",
                         "16, 32, ..., 8192")
    return int(value)


def _odd_kernel(source: str, key: str, value: Any) -> int:
    if not (isinstance(value, int) and not isinstance(value, bool) and value in (1, 3, 5, 7, 9)):
        raise SceneError(source, key, f"{value!r} is not an odd kernel size", "1, 3, 5, 7, 9")
    return int(value)


def _light(source: str, index: int, data: Any) -> Light:
    table = _Table(source, f"lights[{index}]", data)
    kind = table.get("type", _choice(LIGHT_TYPES), None)
    if kind is None:
        raise SceneError(source, table.key("type"), "is missing", ", ".join(LIGHT_TYPES))
    d = Light()
    common: dict[str, Any] = {
        "ambient": table.get("ambient", _color, d.ambient),
    }
    if kind != "ambient":
        common["diffuse"] = table.get("diffuse", _color, d.diffuse)
        common["specular"] = table.get("specular", _color, d.specular)
    if kind in ("point", "spot"):
        if not table.has("position"):
            raise SceneError(source, table.key("position"), f"is required for a {kind} light")
        common["position"] = table.get("position", _vec3, d.position)
        common["attenuation"] = table.get("attenuation", _rgb, d.attenuation)
        if not any(common["attenuation"]):
            raise SceneError(source, table.key("attenuation"), "must not be all zero "
                             "(kc + kl d + kq d^2 would be 0 everywhere)")
    if kind in ("directional", "spot"):
        if not table.has("direction"):
            meaning = "toward the light" if kind == "directional" else "the cone's axis"
            raise SceneError(source, table.key("direction"),
                             f"is required for a {kind} light ({meaning})")
        common["direction"] = table.get("direction", _vec3, d.direction)
        _not_degenerate(source, table.key("direction"), common["direction"])
    if kind == "spot":
        common["spot_cutoff"] = table.get("cutoff", _ranged(0, 90), d.spot_cutoff)
        common["spot_exponent"] = table.get("exponent", _ranged(0, MAX_INTENSITY),
                                            d.spot_exponent)
    if kind != "ambient":
        common["casts_shadows"] = table.get("casts_shadows", _boolean, False)
        common["shadow_map_size"] = table.get("shadow_map_size", _power_of_two,
                                              d.shadow_map_size)
        if kind == "point" and common["shadow_map_size"] > MAX_POINT_SHADOW_MAP:
            raise SceneError(source, table.key("shadow_map_size"),
                             f"{common['shadow_map_size']} is too large for a point light: its "
                             "six faces share one 3 x 2 texture",
                             f"16, 32, ..., {MAX_POINT_SHADOW_MAP}")
        common["shadow_filter"] = table.get("shadow_filter", _choice(("none", "pcf")),
                                            d.shadow_filter)
        common["shadow_pcf"] = table.get("shadow_pcf", _odd_kernel, d.shadow_pcf)
        common["shadow_bias"] = table.get("shadow_bias", _ranged(0, 1), d.shadow_bias)
        common["shadow_slope_bias"] = table.get("shadow_slope_bias", _ranged(0, 100),
                                                d.shadow_slope_bias)
    table.finish()
    return Light(type=kind, **common)


# glMaterial's defaults, used by lighting = "gl21".
GL_DEFAULT_MATERIAL = Material(diffuse=(0.8, 0.8, 0.8), ambient=(0.2, 0.2, 0.2),
                               specular=(0.0, 0.0, 0.0), shininess=0.0)


def _texture(source: str, key: str, data: Any, base_dir: Path,
             colour: bool = True) -> Texture:
    """A texture table (or "file" / "checker"); ``colour`` False for data maps (opacity),
    whose images are not sRGB-encoded unless the table says srgb = true."""
    if isinstance(data, str):  # texture = "wood.png" or "checker"
        data = {"checker": [8, 8]} if data == "checker" else {"image": data}
    table = _Table(source, key, data)
    image = table.get("image", _string, None)
    checker = table.get("checker", _int_pair(1, 4096), None)
    if (image is None) == (checker is None):
        raise SceneError(source, key, "needs either image = \"file\" or checker = [u, v]")
    if image is not None:
        path = Path(image) if Path(image).is_absolute() else base_dir / image
        if not path.is_file():
            raise SceneError(source, table.key("image"), f"texture file {str(path)!r} does not "
                             "exist (paths are relative to the scene file)")
        image = str(path)
    colors = table.get("checker_colors", _color_pair, ((1.0, 1.0, 1.0), (0.2, 0.2, 0.2)))
    texture = Texture(
        image=image, checker=checker, checker_colors=colors,
        filter=table.get("filter", _choice(TEXTURE_FILTERS), "bilinear"),
        wrap=table.get("wrap", _choice(TEXTURE_WRAPS), "repeat"),
        srgb=table.get("srgb", _boolean, image is not None and colour),
        scale=table.get("scale", _vector(2), (1.0, 1.0)),
        modulate_specular=table.get("modulate_specular", _boolean, False),
    )
    table.finish()
    if texture.image is not None:
        try:
            texture.texels()
        except SceneError as exc:
            raise SceneError(source, table.key("image"), exc.problem) from None
    return texture


def _color_pair(source: str, key: str, value: Any) -> tuple[Vec3, Vec3]:
    if not isinstance(value, list) or len(value) != 2:
        raise SceneError(source, key, f"must be two colours, got {value!r}")
    return (_color(source, f"{key}[0]", value[0]), _color(source, f"{key}[1]", value[1]))


def _material(source: str, prefix: str, data: Any, gl21: bool = False,
              base_dir: Path = Path(".")) -> Material:
    from .materials import MATERIAL_NAMES, named_material

    if isinstance(data, str):  # material = "gold"
        data = {"name": data}
    table = _Table(source, prefix, data)
    name = table.get("name", _string, None)
    if name is None:
        base = GL_DEFAULT_MATERIAL if gl21 else Material()
    else:
        try:
            base = named_material(name)
        except KeyError:
            close = difflib.get_close_matches(name.lower(), MATERIAL_NAMES, n=1)
            hint = f"; did you mean {close[0]!r}?" if close else ""
            raise SceneError(source, table.key("name"), f"unknown material {name!r}{hint}",
                             ", ".join(MATERIAL_NAMES)) from None
    kind = table.get("kind", _choice(MATERIAL_KINDS), base.kind)
    diffuse = table.get("diffuse", _color, base.diffuse)
    # A metal's highlight takes the metal's colour unless its rho_s is given.
    default_specular = diffuse if kind == "metal" and name is None else base.specular
    material = Material(
        diffuse=diffuse,
        ambient=table.get("ambient", _color, base.ambient if name or gl21 else diffuse),
        specular=table.get("specular", _color, default_specular),
        emission=table.get("emission", _color, base.emission),
        shininess=table.get("shininess", _ranged(0, MAX_INTENSITY), base.shininess),
        specular_model=table.get("specular_model", _choice(SPECULAR_MODELS),
                                 base.specular_model),
        kind=kind,
        fresnel=table.get("fresnel", _boolean, False),
        texture=(_texture(source, table.key("texture"), table.data["texture"], base_dir)
                 if table.has("texture") else None),
        reflectivity=table.get("reflectivity", _ranged(0, 1), 0.0),
        reflect_fresnel=table.get("reflect_fresnel", _boolean, False),
        mirror=table.get("mirror", _boolean, False),
        opacity=table.get("opacity", _ranged(0, 1), 1.0),
        alpha_mode=table.get("alpha_mode", _choice(ALPHA_MODES), "opaque"),
        alpha_cutoff=table.get("alpha_cutoff", _ranged(0, 1), 0.5),
        unlit=table.get("unlit", _boolean, False),
        **{f"{name}_texture": _texture(source, table.key(f"{name}_texture"),
                                       table.data[f"{name}_texture"], base_dir,
                                       colour=name != "opacity")
           for name in ("emission", "specular", "opacity") if table.has(f"{name}_texture")},
    )
    table.used.update({"texture", "emission_texture", "specular_texture", "opacity_texture"})
    table.finish()
    if material.fresnel and material.kind != "metal":
        raise SceneError(source, table.key("fresnel"), "applies to metals only; set kind = "
                         "\"metal\" or remove fresnel")
    if material.mirror and material.reflectivity == 0:
        raise SceneError(source, table.key("mirror"), "a mirror needs reflectivity > 0 (the "
                         "weight of the reflected scene)", "reflectivity in (0, 1]")
    return material


def _transform(source: str, prefix: str, data: Any) -> Transform:
    table = _Table(source, prefix, data)

    def scale(src: str, key: str, value: Any) -> Vec3:
        if isinstance(value, int | float) and not isinstance(value, bool):
            value = [value] * 3
        vector: Vec3 = _vec3(src, key, value)
        if any(v == 0 for v in vector):
            raise SceneError(src, key, f"must not contain 0 (a flat object has no normal), "
                             f"got {list(vector)}")
        return vector

    transform = Transform(
        translate=table.get("translate", _vec3, (0.0, 0.0, 0.0)),
        rotate=table.get("rotate", _vec3, (0.0, 0.0, 0.0)),
        scale=table.get("scale", scale, (1.0, 1.0, 1.0)),
    )
    table.finish()
    return transform


def _mesh(source: str, table: _Table, base_dir: Path) -> Mesh:
    spec = table.get("mesh", _string, None)
    if spec is None:
        raise SceneError(source, table.key("mesh"), "is missing",
                         ", ".join(meshes.BUILTIN_SHAPES) + ", or a mesh file path")
    positive = _ranged(0, None, low_open=True)
    if spec == "sphere":
        return meshes.sphere(table.get("radius", positive, 1.0),
                             table.get("segments", _int_pair(3, 4096), (64, 32)))
    if spec == "torus":
        radii = table.get("radii", _vector(2, non_negative=True), (1.0, 0.35))
        if not 0 < radii[1] < radii[0]:
            raise SceneError(source, table.key("radii"), f"need 0 < minor < major, got "
                             f"{list(radii)}")
        return meshes.torus(radii[0], radii[1],
                            table.get("segments", _int_pair(3, 4096), (64, 32)))
    if spec == "cube":
        return meshes.cube(table.get("size", positive, 1.0))
    if spec == "plane":
        size = table.get("size", _vector(2, non_negative=True), (2.0, 2.0))
        if not all(size):
            raise SceneError(source, table.key("size"), f"must be positive, got {list(size)}")
        return meshes.plane((size[0], size[1]), table.get("segments", _int_pair(1, 4096), (1, 1)))
    # Mesh files never get here: _objects reads them (one object per part).
    raise SceneError(source, table.key("mesh"), f"{spec!r} is neither a built-in shape nor "
                     "a mesh file", ", ".join(meshes.BUILTIN_SHAPES) + ", or a path ending "
                     + "/".join(meshes.MESH_SUFFIXES))


def _gl21_light(source: str, index: int, data: Any) -> Light:
    """A light in glLight terms: GL_POSITION (x, y, z, w), spot cut-off 0..90 or 180.

    Defaults are GL's: light 0 is white, the others black; position (0, 0, 1, 0).
    """
    table = _Table(source, f"lights[{index}]", data)
    white = (1.0, 1.0, 1.0) if index == 0 else (0.0, 0.0, 0.0)
    position = table.get("position", _vector(4), (0.0, 0.0, 1.0, 0.0))
    cutoff = table.get("spot_cutoff", _number, 180.0)
    if not (0 <= cutoff <= 90 or cutoff == 180):
        raise SceneError(source, table.key("spot_cutoff"), f"{cutoff!r} is out of range",
                         "[0, 90] or 180 (no cone), as glLight(GL_SPOT_CUTOFF)")
    light = Light(
        type="point",
        ambient=table.get("ambient", _color, (0.0, 0.0, 0.0)),
        diffuse=table.get("diffuse", _color, white),
        specular=table.get("specular", _color, white),
        attenuation=table.get("attenuation", _rgb, (1.0, 0.0, 0.0)),
        direction=table.get("spot_direction", _vec3, (0.0, 0.0, -1.0)),
        spot_exponent=table.get("spot_exponent", _ranged(0, 128), 0.0),
        spot_cutoff=cutoff,
    )
    table.finish()
    x, y, z, w = position
    if w == 0:
        _not_degenerate(source, table.key("position"), (x, y, z))
        return replace(light, type="directional", direction=(x, y, z), spot_cutoff=30.0)
    if not any(light.attenuation):
        raise SceneError(source, table.key("attenuation"), "must not be all zero")
    if cutoff != 180:
        _not_degenerate(source, table.key("spot_direction"), light.direction)
    return replace(light, type="point" if cutoff == 180 else "spot",
                   position=(x / w, y / w, z / w),
                   spot_cutoff=30.0 if cutoff == 180 else cutoff)


def _file_objects(source: str, table: _Table, base_dir: Path, default_shading: Shading,
                  gl21: bool) -> list[SceneObject]:
    """A mesh file's objects (one per part: per material, per glTF primitive), each with
    the file's material, overridden field by field by the scene file's material table."""
    from .assets import load_asset
    from .assets.compose import asset_objects, override_material

    spec = table.get("mesh", _string, "")
    crease = table.get("crease_angle", _ranged(0, 180), meshes.DEFAULT_CREASE_ANGLE)
    path = Path(spec) if Path(spec).is_absolute() else base_dir / spec
    try:
        asset = load_asset(path, crease)
    except MeshError as exc:
        raise SceneError(source, table.key("mesh"), str(exc)) from None
    given_data = table.data.get("material", {})
    given = _material(source, table.key("material"), given_data, gl21, base_dir)
    keys = {"name"} if isinstance(given_data, str) else set(given_data)
    transform = _transform(source, table.key("transform"), table.data.get("transform", {}))
    shading = table.get("shading", _choice(SHADING_MODELS), default_shading)
    name = table.get("name", _string, path.name)
    edge_color = table.get("edge_color", _color, None)
    lit_edges = table.get("lit_edges", _boolean, False)
    two_sided = table.get("two_sided", _boolean, None)  # None: each part's (glTF doubleSided)
    if shading != "wireframe" and (table.has("edge_color") or table.has("lit_edges")):
        key = "edge_color" if table.has("edge_color") else "lit_edges"
        raise SceneError(source, table.key(key), f"only applies to shading = \"wireframe\" "
                         f"(this object is {shading!r})")
    table.finish(allowed_extra=("material", "transform"))
    return [replace(obj, material=override_material(obj.material, given, keys),
                    name=f"{name}:{obj.name}" if len(asset.parts) > 1 else name,
                    edge_color=edge_color, lit_edges=lit_edges,
                    two_sided=obj.two_sided if two_sided is None else two_sided)
            for obj in asset_objects(asset, shading, transform)]


def _objects(source: str, index: int, data: Any, base_dir: Path,
             default_shading: Shading, gl21: bool = False) -> list[SceneObject]:
    """An [[objects]] table's objects: one, or a mesh file's parts."""
    table = _Table(source, f"objects[{index}]", data)
    spec = table.data.get("mesh")
    if isinstance(spec, str) and Path(spec).suffix.lower() in meshes.MESH_SUFFIXES \
            and spec not in meshes.BUILTIN_SHAPES:
        return _file_objects(source, table, base_dir, default_shading, gl21)
    return [_object(source, index, data, base_dir, default_shading, gl21)]


def _object(source: str, index: int, data: Any, base_dir: Path,
            default_shading: Shading, gl21: bool = False) -> SceneObject:
    table = _Table(source, f"objects[{index}]", data)
    mesh = _mesh(source, table, base_dir)
    material = _material(source, table.key("material"), table.data.get("material", {}), gl21,
                         base_dir)
    transform = _transform(source, table.key("transform"), table.data.get("transform", {}))
    obj = SceneObject(
        mesh=mesh,
        material=material,
        transform=transform,
        shading=table.get("shading", _choice(SHADING_MODELS), default_shading),
        name=table.get("name", _string, f"object {index}"),
        edge_color=table.get("edge_color", _color, None),
        lit_edges=table.get("lit_edges", _boolean, False),
        two_sided=table.get("two_sided", _boolean, None),
    )
    if obj.shading != "wireframe" and (table.has("edge_color") or table.has("lit_edges")):
        key = "edge_color" if table.has("edge_color") else "lit_edges"
        raise SceneError(source, table.key(key), f"only applies to shading = \"wireframe\" "
                         f"(this object is {obj.shading!r})")
    table.finish(allowed_extra=("material", "transform"))
    return obj


def _array_of_tables(source: str, key: str, value: Any) -> list[Any]:
    if not isinstance(value, list):
        raise SceneError(source, key, f"must be an array of tables ([[{key}]]), got "
                         f"{_kind(value)}")
    return value


def scene_from_dict(data: Mapping[str, Any], source: str = "<dict>",
                    base_dir: str | Path = ".") -> Scene:
    """Build and validate a :class:`Scene` from the TOML structure (a dict)."""
    top = _Table(source, "", data)
    base = Path(base_dir)
    camera, more_cameras = _cameras(source, top)
    no_tables: list[Any] = []
    settings = _Table(source, "render", top.data.get("render", {}))
    lighting: Lighting = settings.get("lighting", _choice(LIGHTING_MODES), "pyshade")
    gl21 = lighting == "gl21"
    default_shading: Shading = settings.get("shading", _choice(SHADING_MODELS),
                                            "gouraud" if gl21 else "phong")
    parse_light = _gl21_light if gl21 else _light
    lights = tuple(parse_light(source, i, item) for i, item in
                   enumerate(top.get("lights", _array_of_tables, no_tables)))
    objects = tuple(obj for i, item in enumerate(top.get("objects", _array_of_tables, no_tables))
                    for obj in _objects(source, i, item, base, default_shading, gl21))
    if not objects:
        raise SceneError(source, "objects", "the scene has no objects; add an [[objects]] table")
    scene = Scene(
        camera=camera,
        cameras=more_cameras,
        lights=lights,
        objects=objects,
        # GL_LIGHT_MODEL_AMBIENT and GL_LIGHT_MODEL_LOCAL_VIEWER default to (0.2, 0.2,
        # 0.2) and false in GL; pyshade's own lighting defaults to none and local.
        global_ambient=settings.get("global_ambient", _color,
                                    (0.2, 0.2, 0.2) if gl21 else (0.0, 0.0, 0.0)),
        background=settings.get("background", _rgba, (0.0, 0.0, 0.0, 0.0)),
        viewer=settings.get("viewer", _choice(VIEWERS), "infinite" if gl21 else "local"),
        two_sided=settings.get("two_sided", _boolean, False),
        gated_specular=settings.get("gated_specular", _boolean, True),
        achromatic=settings.get("achromatic", _boolean, False),
        lighting=lighting,
        separate_specular=settings.get("separate_specular", _boolean, False),
        environment=settings.get("environment", _environment(base), None),
        output_encoding=settings.get("output_encoding", _choice(ENCODINGS), "linear"),
        source=source,
    )
    settings.finish()
    check_scene(scene)
    top.finish(allowed_extra=("camera", "cameras", "render"))
    return scene



def check_scene(scene: Scene) -> None:
    """The rules that span a scene's objects and lights (reflections need Phong and an
    environment; one flat planar mirror; at most four shadow-casting lights; GL 2.1's
    limits in compatibility mode). Scene files are held to them on loading, scenes built
    in code when rendered; raises :class:`SceneError` naming the first broken one."""
    source, objects = scene.source, scene.objects
    for i, obj in enumerate(objects):
        _check_coverage(source, f"objects[{i}].material", obj.material)
    reflective = [i for i, o in enumerate(objects) if o.material.reflectivity > 0]
    for i in reflective:
        if objects[i].shading != "phong":
            raise SceneError(source, f"objects[{i}].material.reflectivity", "reflections are "
                             "looked up per fragment: this object needs shading = \"phong\"")
    mirrors = [i for i in reflective if objects[i].material.mirror]
    reflective = [i for i in reflective if i not in mirrors]
    if len(mirrors) > 1:
        raise SceneError(source, f"objects[{mirrors[1]}].material.mirror", "one planar mirror "
                         "per scene (each would need its own pass, and mirrors in mirrors)")
    if mirrors:
        try:
            mirror_plane(objects[mirrors[0]], scene.camera.eye)
        except ValueError as exc:
            raise SceneError(source, f"objects[{mirrors[0]}].mesh", str(exc)) from None
    if reflective and scene.environment is None:
        raise SceneError(source, "render.environment", "is missing: reflective materials "
                         "need one", "\"sky\", { sky = [...] }, { faces = [6 images] }, "
                         "{ equirect = \"image\" }")
    casting = [i for i, light in enumerate(scene.lights) if light.casts_shadows]
    if len(casting) > MAX_SHADOW_LIGHTS:
        raise SceneError(source, f"lights[{casting[MAX_SHADOW_LIGHTS]}].casts_shadows",
                         "at most four lights cast shadows in one scene")
    if scene.lighting == "gl21":
        _check_gl21(scene)
    elif scene.separate_specular:
        raise SceneError(source, "render.separate_specular", "applies to lighting = \"gl21\" "
                         "(GL_SEPARATE_SPECULAR_COLOR) only")


def _check_coverage(source: str, key: str, material: Material) -> None:
    """A material's opacity, alpha mode and cut-off, and its maps, as a file would be held
    to them (materials built in code pass through here when rendered)."""
    def shown(value: object) -> object:  # as a scene file's parser shows it
        return float(value) if isinstance(value, int) and not isinstance(value, bool) \
            else value

    if not (isinstance(material.opacity, int | float) and 0.0 <= material.opacity <= 1.0):
        raise SceneError(source, f"{key}.opacity", f"{shown(material.opacity)!r} is out of "
                         "range", "[0, 1]")
    if material.alpha_mode not in ALPHA_MODES:
        raise SceneError(source, f"{key}.alpha_mode", f"unknown value "
                         f"{material.alpha_mode!r}", ", ".join(ALPHA_MODES))
    if not (isinstance(material.alpha_cutoff, int | float)
            and 0.0 <= material.alpha_cutoff <= 1.0):
        raise SceneError(source, f"{key}.alpha_cutoff",
                         f"{shown(material.alpha_cutoff)!r} is out of range", "[0, 1]")
    if material.specular_texture is not None and material.texture is not None \
            and material.texture.modulate_specular:
        raise SceneError(source, f"{key}.specular_texture", "and texture.modulate_specular "
                         "both scale rho_s; keep one of them")


def _check_gl21(scene: Scene) -> None:
    """GL 2.1's own limits, which compatibility mode keeps."""
    for i, obj in enumerate(scene.objects):
        if obj.shading not in GL21_SHADING:
            raise SceneError(scene.source, f"objects[{i}].shading", f"is {obj.shading!r}; "
                             "lighting = \"gl21\" reproduces fixed-function Gouraud shading "
                             "(glShadeModel GL_SMOOTH) and GL_FLAT", ", ".join(GL21_SHADING))
        material = obj.material
        if not 0 <= material.shininess <= 128:
            raise SceneError(scene.source, f"objects[{i}].material.shininess",
                             f"{material.shininess} is outside GL_SHININESS's range", "[0, 128]")
        if material.fresnel:
            raise SceneError(scene.source, f"objects[{i}].material.fresnel",
                             "GL 2.1's fixed function has no Fresnel term")
        if obj.mesh.colors is not None:
            raise SceneError(scene.source, f"objects[{i}].mesh", "has vertex colours, which "
                             "compatibility mode does not draw (GL 2.1's GL_COLOR_MATERIAL "
                             "replaces the material's colour instead of multiplying it); use "
                             "lighting = \"pyshade\"")
        for name, off in (("opacity", material.opacity == 1.0),
                          ("alpha_mode", material.alpha_mode == "opaque"),
                          ("unlit", not material.unlit),
                          ("emission_texture", material.emission_texture is None),
                          ("specular_texture", material.specular_texture is None),
                          ("opacity_texture", material.opacity_texture is None)):
            if not off:
                raise SceneError(scene.source, f"objects[{i}].material.{name}",
                                 "compatibility mode draws GL 2.1's opaque fixed-function "
                                 "material only; use lighting = \"pyshade\" for it")
    for j, light in enumerate(scene.lights):
        if light.casts_shadows:
            raise SceneError(scene.source, f"lights[{j}].casts_shadows", "GL 2.1's fixed "
                             "function has no shadow maps")
    for i, obj in enumerate(scene.objects):
        material = obj.material
        if material.texture is not None and material.texture.modulate_specular:
            raise SceneError(scene.source, f"objects[{i}].material.texture.modulate_specular",
                             "GL_MODULATE textures the primary colour; whether specular is "
                             "textured follows separate_specular (GL_SEPARATE_SPECULAR_COLOR)")


def load_scene(path: str | Path) -> Scene:
    """Read and validate a TOML scene file; mesh paths are relative to the file."""
    path = Path(path)
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise SceneError(str(path), "<file>", f"cannot be read: {exc.strerror or exc}") from None
    try:
        data = tomllib.loads(raw.decode("utf-8"))
    except UnicodeDecodeError as exc:
        raise SceneError(str(path), "<file>", f"is not UTF-8 text ({exc.reason})") from None
    except tomllib.TOMLDecodeError as exc:
        raise SceneError(str(path), "<toml>", f"is not valid TOML: {exc}") from None
    return scene_from_dict(data, source=str(path), base_dir=path.parent)
