"""The float64 reference of the exact surface: ray casting the shapes behind the meshes.

For built-in shapes (sphere, torus, cube, plane; any affine transform) every sample ray
from the eye is intersected with the exact surface in the object's own space: the
sphere's quadratic, the cube's slabs, the plane's rectangle, and the torus by sphere
tracing its signed distance to 1e-12 followed by Newton steps. The lighting twin shades
the exact point with the exact normal, and ``samples`` x ``samples`` stratified rays per
pixel are averaged (a box filter): the image an infinitely fine, anti-aliased renderer
would give. Shadows are exact too (a shadow ray from each hit point against the same
analytic shapes), and textures are looked up at each ray's exact texture coordinate.
This is what ``pyshade bench`` measures every setting's error against.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import numpy.typing as npt

from ..errors import RenderError
from ..scene import Light, Scene, SceneObject
from . import lighting as ref
from .texture import sample_texture, textured_material

Array = npt.NDArray[np.float64]


def exact_available(scene: Scene) -> bool:
    """Whether every object is a built-in shape (with an exact surface to ray-cast)."""
    return all(obj.mesh.shape is not None for obj in scene.objects)


def _rays(scene: Scene, size: tuple[int, int], samples: int) -> tuple[Array, Array]:
    """Origins (N, 3) on the near plane and unit directions (N, 3) of every sample, row 0
    at the top: through the inverse view-projection, so perspective, intrinsics and
    orthographic cameras are all handled by their own matrices."""
    width, height = size
    camera = scene.camera
    inverse = np.linalg.inv(camera.projection_matrix(size) @ camera.view_matrix())
    offsets = (np.arange(samples) + 0.5) / samples
    x = (np.arange(width)[:, None] + offsets[None, :]).reshape(-1)          # W*s
    y = (np.arange(height)[:, None] + offsets[None, :]).reshape(-1)         # H*s
    gx, gy = np.meshgrid(x, y)  # (H*s, W*s), gy grows downward = image rows
    ndc_x = gx / width * 2 - 1
    ndc_y = 1 - gy / height * 2

    def unproject(z: float) -> Array:
        clip = np.stack([ndc_x, ndc_y, np.full_like(ndc_x, z), np.ones_like(ndc_x)], -1)
        world = clip @ inverse.T
        return (world[..., :3] / world[..., 3:]).reshape(-1, 3)

    origin, far = unproject(-1.0), unproject(1.0)
    direction = far - origin
    direction /= np.linalg.norm(direction, axis=1, keepdims=True)
    return origin, direction


def _sphere(o: Array, d: Array, radius: float) -> tuple[Array, Array]:
    a = np.einsum("ij,ij->i", d, d)
    b = 2 * np.einsum("ij,ij->i", o, d)
    c = np.einsum("ij,ij->i", o, o) - radius * radius
    disc = b * b - 4 * a * c
    root = np.sqrt(np.maximum(disc, 0.0))
    near = (-b - root) / (2 * a)
    far = (-b + root) / (2 * a)
    t = np.where(near > 0, near, far)
    t = np.where((disc >= 0) & (t > 0), t, np.inf)
    p = o + np.where(np.isfinite(t), t, 0.0)[:, None] * d
    return t, p / radius


def _plane(o: Array, d: Array, extent: tuple[float, ...]) -> tuple[Array, Array]:
    with np.errstate(divide="ignore", invalid="ignore"):
        t = -o[:, 1] / d[:, 1]
    p = o + np.nan_to_num(t, nan=np.inf, posinf=np.inf, neginf=-np.inf)[:, None] * d
    inside = (np.abs(p[:, 0]) <= extent[0] / 2) & (np.abs(p[:, 2]) <= extent[1] / 2)
    t = np.where(inside & (t > 0) & np.isfinite(t), t, np.inf)
    return t, np.broadcast_to([0.0, 1.0, 0.0], o.shape)


def _cube(o: Array, d: Array, edge: float) -> tuple[Array, Array]:
    half = edge / 2
    with np.errstate(divide="ignore", invalid="ignore"):
        t1 = (-half - o) / d
        t2 = (half - o) / d
    t_min = np.nanmax(np.minimum(t1, t2), axis=1)
    t_max = np.nanmin(np.maximum(t1, t2), axis=1)
    t = np.where(t_min > 0, t_min, t_max)
    hit = (t_max >= t_min) & (t > 0)
    t = np.where(hit, t, np.inf)
    p = o + np.where(hit, t, 0.0)[:, None] * d
    axis = np.argmax(np.abs(p) / half, axis=1)
    normal = np.zeros_like(p)
    normal[np.arange(len(p)), axis] = np.sign(p[np.arange(len(p)), axis])
    return t, normal


def _torus_distance(p: Array, major: float, minor: float) -> Array:
    ring = np.hypot(p[:, 0], p[:, 2]) - major
    return np.hypot(ring, p[:, 1]) - minor


def _torus(o: Array, d: Array, major: float, minor: float) -> tuple[Array, Array]:
    speed = np.linalg.norm(d, axis=1)  # d is not unit length in object space
    bound_t, _ = _sphere(o, d, major + minor)
    inside = np.linalg.norm(o, axis=1) < major + minor
    t = np.where(inside, 0.0, bound_t)
    hit = np.zeros(len(o), bool)
    # March only the rays still in flight (the others are done: hit or gone).
    marching = np.flatnonzero(np.isfinite(t))
    t = np.where(np.isfinite(t), t, 0.0)
    for _ in range(400):
        if not len(marching):
            break
        p = o[marching] + t[marching, None] * d[marching]
        distance = _torus_distance(p, major, minor)
        arrived = distance < 1e-12 * (major + minor)
        hit[marching[arrived]] = True
        t[marching] += np.where(arrived, 0.0, distance / speed[marching])
        marching = marching[~arrived & (t[marching] < 1e6)]
    # Newton on the distance along the ray polishes the last digits.
    for _ in range(3):
        p = o + t[:, None] * d
        distance = _torus_distance(p, major, minor)
        t = np.where(hit, t - distance / speed, t)
    p = o + t[:, None] * d
    ring_point = p.copy()
    ring_point[:, 1] = 0.0
    ring_point *= major / np.maximum(np.linalg.norm(ring_point, axis=1, keepdims=True), 1e-300)
    normal = (p - ring_point) / minor
    return np.where(hit, t, np.inf), normal


def _intersect(shape_kind: str, size: tuple[float, ...], o: Array, d: Array
               ) -> tuple[Array, Array]:
    """Distance along each object-space ray to the shape (inf: miss) and the normal there."""
    if shape_kind == "sphere":
        return _sphere(o, d, size[0])
    if shape_kind == "torus":
        return _torus(o, d, size[0], size[1])
    if shape_kind == "cube":
        return _cube(o, d, size[0])
    return _plane(o, d, size)


def _object_rays(obj: SceneObject, origins: Array, directions: Array
                 ) -> tuple[Array, Array, Array]:
    """The world rays in the object's own space, and the world-to-object matrix."""
    inverse = np.asarray(np.linalg.inv(obj.transform.matrix()), np.float64)
    local_origins: Array = origins @ inverse[:3, :3].T + inverse[:3, 3]
    local_directions: Array = directions @ inverse[:3, :3].T
    return local_origins, local_directions, inverse


def _cast(scene: Scene, size: tuple[int, int],
          samples: int) -> tuple[Array, Array, Array, npt.NDArray[np.int64]]:
    """Nearest exact hits of every sample ray: (point, normal, view depth, object index)."""
    if not exact_available(scene):
        names = [o.name for o in scene.objects if o.mesh.shape is None]
        raise RenderError(f"no exact surface for {', '.join(names)} (meshes from files); "
                          "use the reference rasteriser instead")
    origins, directions = _rays(scene, size, samples)
    count = len(directions)
    best_t = np.full(count, np.inf)
    best_point = np.zeros((count, 3))
    best_normal = np.zeros((count, 3))
    best_object = np.full(count, -1)
    camera = scene.camera
    forward = -camera.view_direction()
    for index, obj in enumerate(scene.objects):
        shape = obj.mesh.shape
        assert shape is not None
        o, d, inverse = _object_rays(obj, origins, directions)
        t, n = _intersect(shape.kind, shape.size, o, d)
        # t is a world distance (world directions are unit; the affine map keeps t).
        # Rays start on the near plane: depth = the origin's depth + the distance's share.
        depth = (origins - np.asarray(camera.eye)) @ forward + t * (directions @ forward)
        t = np.where((depth >= camera.near) & (depth <= camera.far), t, np.inf)
        closer = t < best_t
        best_t[closer] = t[closer]
        best_point[closer] = origins[closer] + t[closer, None] * directions[closer]
        best_normal[closer] = n[closer] @ inverse[:3, :3]  # inverse transpose, for normals
        best_object[closer] = index
    view_depth = np.where(best_object >= 0, (best_point - camera.eye) @ forward, 0.0)
    return best_point, best_normal, view_depth, best_object


def exact_visibility(scene: Scene, P: Array, m: Array, light: Light) -> Array:
    """1 where the segment from each point P (N, 3) toward ``light`` meets no exact surface,
    else 0: a shadow ray against the analytic shapes, not their triangles.

    The ray starts a hair (1e-6 of the scene's size) off the surface on the light's side
    of the normal m, so a point does not shadow itself; positional lights stop the ray at
    the light, a directional light's runs to infinity.
    """
    s = ref.light_vector(light, P)
    distance = np.linalg.norm(s, axis=1)
    direction = s / np.maximum(distance, 1e-300)[:, None]
    limit = np.inf if light.type == "directional" else distance
    extent = max(1.0, float(np.abs(P).max(initial=0.0)))
    side = np.sign(np.einsum("ij,ij->i", m, direction))[:, None]
    unit_m = m / np.maximum(np.linalg.norm(m, axis=1, keepdims=True), 1e-300)
    origins = P + 1e-6 * extent * np.where(side == 0, 1.0, side) * unit_m
    blocked = np.zeros(len(P), bool)
    for obj in scene.objects:
        shape = obj.mesh.shape
        assert shape is not None
        o, d, _ = _object_rays(obj, origins, direction)
        t, _ = _intersect(shape.kind, shape.size, o, d)
        blocked |= (t > 0) & (t < limit)
    return np.where(blocked, 0.0, 1.0)


def exact_uv(kind: str, size: tuple[float, ...], p: Array, n: Array) -> Array:
    """Texture coordinates (N, 2) of object-space points p on a shape (normals n for the
    cube's faces): the parameterisation ``meshes.with_uvs`` gives the tessellated shapes.

    sphere: u = atan2(x, z) / 2 pi mod 1, v = 1 - acos(y / r) / pi; torus: u the same,
    v = atan2(y, hypot(x, z) - R) / 2 pi mod 1; cube: the face's two other axes over
    [0, 1]; plane: u = x / width + 1/2, v = 1/2 - z / depth.
    """
    if kind in ("sphere", "torus"):
        u = (np.arctan2(p[:, 0], p[:, 2]) / (2 * np.pi)) % 1.0
        if kind == "sphere":
            v = 1.0 - np.arccos(np.clip(p[:, 1] / size[0], -1.0, 1.0)) / np.pi
        else:
            v = (np.arctan2(p[:, 1], np.hypot(p[:, 0], p[:, 2]) - size[0]) / (2 * np.pi)) % 1.0
        return np.stack([u, v], axis=1)
    if kind == "cube":
        axis = np.argmax(np.abs(n), axis=1)
        half = size[0] / 2
        a = np.where(axis == 0, p[:, 2] * -np.sign(n[:, 0]),
                     p[:, 0] * np.where(axis == 2, np.sign(n[:, 2]), 1.0))
        b = np.where(axis == 1, -p[:, 2] * np.sign(n[:, 1]), p[:, 1])
        return np.stack([a / (2 * half) + 0.5, b / (2 * half) + 0.5], axis=1)
    return np.stack([p[:, 0] / size[0] + 0.5, 0.5 - p[:, 2] / size[1]], axis=1)


def exact_depth(scene: Scene, size: tuple[int, int] | None = None) -> Array:
    """Analytic distance along the viewing axis at each pixel centre, 0 where no surface."""
    width, height = size or scene.camera.size
    _, _, depth, _ = _cast(scene, (width, height), 1)
    result: Array = depth.reshape(height, width)
    return result


@dataclass(frozen=True)
class ExactImage:
    """The exact reference: colour (H, W, 4) and, per pixel, the object every one of its
    sample rays hit (index into ``scene.objects``), -1 where all missed, -2 where the
    samples disagree (a silhouette or an edge between objects crosses the pixel)."""

    color: Array
    object_index: npt.NDArray[np.int64]


def render_exact(scene: Scene, size: tuple[int, int] | None = None,
                 samples: int = 4) -> Array:
    """The scene's exact surfaces lit by the twin, ``samples``^2 rays per pixel, (H, W, 4).

    Phong-style (per point, exact normal) whatever the objects' shading models: the
    ideal every setting is measured against. Shadows are exact (a shadow ray against the
    analytic shapes, for each light that casts them); textures are sampled bilinearly from
    level 0 at each ray's exact texture coordinate, whatever their filter (the 4 x 4 rays
    then box-filter them). Raises RenderError for meshes from files.
    """
    return exact_image(scene, size, samples).color


def exact_image(scene: Scene, size: tuple[int, int] | None = None,
                samples: int = 4) -> ExactImage:
    """:func:`render_exact` with the per-pixel object index (see :class:`ExactImage`)."""
    width, height = size or scene.camera.size
    scene = scene.prepared()
    best_point, best_normal, _, best_object = _cast(scene, (width, height), samples)
    camera = scene.camera
    lights = scene.directed_lights()
    colour = np.empty((len(best_object), 4))
    colour[:] = scene.background
    for index, obj in enumerate(scene.objects):
        hit = best_object == index
        if not hit.any():
            continue
        P, m = best_point[hit], best_normal[hit]
        v = ref.view_vector(P, camera.eye, camera.view_direction(),
                            infinite_viewer=scene.viewer == "infinite")
        visibility = [exact_visibility(scene, P, m, light) if light.casts_shadows else 1.0
                      for light in lights]
        material = obj.material
        if material.texture is not None:
            shape = obj.mesh.shape
            assert shape is not None
            inverse = np.linalg.inv(obj.transform.matrix())
            local = P @ inverse[:3, :3].T + inverse[:3, 3]
            local_normal = m @ obj.transform.matrix()[:3, :3]  # back to object space
            uv = exact_uv(shape.kind, shape.size, local, local_normal)
            texture = replace(material.texture, filter="bilinear")
            material = textured_material(material, sample_texture(texture, uv))
        colour[hit, :3] = ref.illumination(
            P, m, v, material, scene.total_global_ambient(), lights,
            two_sided=scene.two_sided, specular_model=obj.material.specular_model,
            gated_specular=scene.gated_specular, fresnel=obj.material.fresnel,
            visibility=visibility)
        colour[hit, 3] = 1.0
    image = colour.reshape(height, samples, width, samples, 4)
    ids = best_object.reshape(height, samples, width, samples)
    first = ids[:, :1, :, :1]
    pure = (ids == first).all(axis=(1, 3))
    object_index = np.where(pure, first[:, 0, :, 0], -2)
    result: Array = image.mean(axis=(1, 3))
    return ExactImage(result, object_index.astype(np.int64))
