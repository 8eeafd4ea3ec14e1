// The order the viewer draws in, pyshade.plan.draw_order's for the current eye: opaque
// and masked objects first in scene order, then blended ones farthest first by the
// distance from the eye to their world bounding box's centre, and within a blended
// object its faces farthest first by the view depth of their centroids. The eye moves
// (orbit, pan, zoom), so the sort runs per frame, in float64 as NumPy sorts.

// The unit viewing direction (eye toward target), as Camera.forward computes it.
function pyshadeForward(eye, target) {
  const d = [eye[0] - target[0], eye[1] - target[1], eye[2] - target[2]];
  const norm = Math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  return [-(d[0] / norm), -(d[1] / norm), -(d[2] / norm)];
}

// Object indices in drawing order; blended[i] says whether object i blends (in the
// shading it is drawn with), centres[i] its world bounding box's centre.
function pyshadeDrawOrder(blended, centres, eye) {
  const solid = [], seeThrough = [];
  blended.forEach((blends, i) => (blends ? seeThrough : solid).push(i));
  const distance = new Map(seeThrough.map((i) => {
    const c = centres[i], d = [c[0] - eye[0], c[1] - eye[1], c[2] - eye[2]];
    return [i, Math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2])];
  }));
  // Array.prototype.sort is stable: equal distances keep scene order, as sorted() does.
  seeThrough.sort((a, b) => distance.get(b) - distance.get(a));
  return solid.concat(seeThrough);
}

// The per-face vertex indices (3f, 3f + 1, 3f + 2) of the faces farthest first, from
// their corners' world positions (Float64Array, corner k of face f at 3f + k): the view
// depth (x - eye) . forward of each corner, the centroid's as (d0 + d1 + d2) / 3, ties
// in face order (draw_order.back_to_front).
function pyshadeBackToFront(corners, eye, forward) {
  const count = corners.length / 9;
  const depth = new Float64Array(count);
  for (let f = 0; f < count; f++) {
    let sum = 0;
    for (let k = 0; k < 3; k++) {
      const at = 9 * f + 3 * k;
      sum += (corners[at] - eye[0]) * forward[0] + (corners[at + 1] - eye[1]) * forward[1] +
             (corners[at + 2] - eye[2]) * forward[2];
    }
    depth[f] = sum / 3;
  }
  const faces = Array.from({ length: count }, (_, f) => f);
  faces.sort((a, b) => depth[b] - depth[a]);
  const indices = new Uint32Array(3 * count);
  faces.forEach((f, n) => { indices[3 * n] = 3 * f; indices[3 * n + 1] = 3 * f + 1; indices[3 * n + 2] = 3 * f + 2; });
  return indices;
}
