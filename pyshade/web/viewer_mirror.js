// The planar mirror's reflection pass (pyshade.web.mirror): the mirrored scene drawn
// into a linear RGBA32F image of the canvas's size with its own depth buffer, cut at
// the mirror's plane by gl_ClipDistance (WebGL2's WEBGL_clip_cull_distance); the
// mirror's Phong variant then reads the texel under each of its pixels (u_mirror_image).

// spec: the payload's mirror; objects: the viewer's main-pass objects, whose buffers,
// textures and materials the reflected objects share; compileVariants(sources) gives
// the programs of a payload's variants (null for null). Returns the pass's target, its
// objects (each with `source`, the scene object it reflects) and its lights buffer.
function pyshadeMirrorSetup(gl, spec, objects, size, compileVariants, bytes, floats) {
  const clip = gl.getExtension("WEBGL_clip_cull_distance");
  if (!clip) {
    throw new Error("pyshade: this scene's planar mirror is drawn by a reflection pass cut " +
                    "at the mirror's plane by gl_ClipDistance, which WebGL2 gives through " +
                    "WEBGL_clip_cull_distance; this browser has none (set the mirror's " +
                    "material.mirror = false to draw it without the reflection)");
  }
  if (!gl.getExtension("EXT_color_buffer_float")) {
    throw new Error("pyshade: the planar mirror's reflection pass draws a float image, " +
                    "which needs WebGL2's EXT_color_buffer_float; this browser has none");
  }
  const { texture: image, framebuffer } = pyshadeFloatTarget(
    gl, size[0], size[1], "the planar mirror's float target");
  const items = spec.objects.map((reflected) => {
    const base = objects[reflected.source];
    const variants = compileVariants(reflected.variants);
    const unshadowed = compileVariants(reflected.unshadowed);
    const corners = reflected.world_corners ? new Float64Array(bytes(reflected.world_corners).buffer) : null;
    return { ...base, source: reflected.source, obj: { ...base.obj, ...reflected }, variants, unshadowed,
             vaos: new Map(), model: floats(reflected.u_model),
             normal: floats(reflected.u_normal_matrix), corners,
             order: corners ? gl.createBuffer() : null };
  });
  const lightBlock = bytes(spec.lights);
  const lights = gl.createBuffer();
  gl.bindBuffer(gl.UNIFORM_BUFFER, lights);
  gl.bufferData(gl.UNIFORM_BUFFER, lightBlock, gl.DYNAMIC_DRAW);
  return { spec, clip, image, framebuffer, items, lights, lightBlock,
           shadowLookups: spec.shadow_lookups.map(floats),
           environmentOrientation: spec.environment_orientation ? floats(spec.environment_orientation) : null };
}

// The clip plane for the current eye: the payload's keeps what lies behind the mirror
// seen from the scene's eye; seen from the mirror's other side it is turned over, as
// mirror_plane turns n toward the eye.
function pyshadeMirrorPlane(plane, eye) {
  const side = plane[0] * eye[0] + plane[1] * eye[1] + plane[2] * eye[2] + plane[3];
  return side > 0 ? plane.map((c) => -c) : plane;
}
