// pyshade's gles300 programs as three.js materials: each object of a scene payload
// (pyshade.web.payload.scene_payload) becomes a THREE.Mesh with a RawShaderMaterial
// (GLSL3) whose three std140 blocks are THREE.UniformsGroups holding pyshade's packed
// bytes as they are (pyshade.gpu.std140), whose textures are THREE.DataTextures of the
// payload's texels and whose vertex colours and texture coordinates are geometry
// attributes, so three draws the equation the NumPy twin checks. An sRGB scene is drawn
// into a float render target and encoded by pyshade's own encode_srgb pass.
import * as THREE from "three";

// The per-face vertex buffer of pyshade.web.payload.face_vertices: 18 floats a vertex.
const LAYOUT = [["in_position", 3], ["in_normal", 3], ["in_corner0", 3],
                ["in_corner1", 3], ["in_corner2", 3], ["in_barycentric", 3]];
const STRIDE = 18;
// The vertex colour buffer of pyshade.web.payload.face_vertex_colors, 8 floats a vertex:
// the corner's RGBA (Gouraud, Phong), then the face's mean RGBA (flat: as the GLSL 3.30
// geometry stage averages the corners).
const COLOR_STRIDE = 8;
const COLOR_OFFSET = { flat: 4, gouraud: 0, phong: 0 };
// pyshade's texture filters (pyshade.scene Texture.filter) in three's terms.
const MIN_FILTER = { nearest: THREE.NearestFilter, bilinear: THREE.LinearFilter,
                     trilinear: THREE.LinearMipmapLinearFilter };

function bytes(b64) {
  const raw = atob(b64);
  const out = new Uint8Array(raw.length);
  for (let i = 0; i < raw.length; i++) out[i] = raw.charCodeAt(i);
  return out;
}

// A std140 block as pyshade packed it. One uniform of type "uint" holding the bytes as
// 32-bit words: three copies a typed array of its own element type into the buffer word
// for word (no float conversion touches the ints or the floats), from offset 0.
export function packedBlock(name, b64) {
  const group = new THREE.UniformsGroup();
  group.setName(name);
  const words = new THREE.Uniform(new Uint32Array(bytes(b64).buffer));
  words.type = "uint";
  group.add(words);
  return group;
}

// RawShaderMaterial prepends its own "#version 300 es" (and SHADER_NAME defines) for
// glslVersion GLSL3, so pyshade's first line goes.
function withoutVersion(source) {
  return source.replace(/^#version 300 es\n/, "");
}

// A texture of the payload (pyshade.web.textures.texture_payload) as pyshade.gpu.textures
// uploads it: a file's image as 8-bit texels, in SRGB8_ALPHA8 when the texture is sRGB
// (three picks that format for SRGBColorSpace, so the GPU decodes before filtering), a
// procedural checker as float32 texels (RGBA32F). Rows come bottom first, as texImage2D
// takes them (flipY off); trilinear gets mipmaps; "mirror" is clamped here and folded in
// GLSL (sample_texture.glsl), as the renderer does.
export function pyshadeTexture(spec) {
  const raw = bytes(spec.texels);
  const float = spec.format === "rgba32f";
  const texture = new THREE.DataTexture(float ? new Float32Array(raw.buffer) : raw,
                                        spec.width, spec.height, THREE.RGBAFormat,
                                        float ? THREE.FloatType : THREE.UnsignedByteType);
  texture.colorSpace = spec.format === "srgb8_alpha8" ? THREE.SRGBColorSpace
                                                      : THREE.NoColorSpace;
  texture.minFilter = MIN_FILTER[spec.filter];
  texture.magFilter = spec.filter === "nearest" ? THREE.NearestFilter : THREE.LinearFilter;
  texture.generateMipmaps = spec.filter === "trilinear";
  texture.wrapS = texture.wrapT = spec.repeat ? THREE.RepeatWrapping
                                              : THREE.ClampToEdgeWrapping;
  texture.flipY = false;
  texture.unpackAlignment = 1;
  texture.needsUpdate = true;
  return texture;
}

// A float texture filtered bilinear or trilinear needs OES_texture_float_linear (three
// enables it where the browser has it); without it WebGL samples such a texture as
// black, so the page refuses by name instead.
function checkFloatFiltering(renderer, objects) {
  const filtered = objects.flatMap((obj) => obj.textures.map((spec) => [obj, spec]))
    .find(([, spec]) => spec.format === "rgba32f" && spec.filter !== "nearest");
  if (filtered && !renderer.extensions.has("OES_texture_float_linear")) {
    const [obj, spec] = filtered;
    throw new Error(`pyshade_three: ${obj.name}: ${spec.sampler} is a float texture ` +
                    `filtered ${spec.filter}, and this browser cannot filter float ` +
                    "textures (OES_texture_float_linear); use filter = \"nearest\"");
  }
}

// The material uniforms of the object's textures (pyshade.web.textures.bound_textures):
// each sampler with its texture (three chooses the unit), the scale as a Vector2 and
// the mirrored-repeat switch as an int.
function textureUniforms(obj) {
  const uniforms = {};
  for (const spec of obj.textures) {
    uniforms[spec.sampler] = { value: pyshadeTexture(spec) };
    for (const [name, value] of Object.entries(spec.uniforms)) {
      uniforms[name] = { value: Array.isArray(value) ? new THREE.Vector2(...value) : value };
    }
  }
  return uniforms;
}

// The geometry of one object: the per-face vertex buffer, and where the payload has them
// the texture coordinates (in_uv) and vertex colours (in_color) for `shading`.
function pyshadeGeometry(obj, shading) {
  const geometry = new THREE.BufferGeometry();
  const vertices = new THREE.InterleavedBuffer(new Float32Array(bytes(obj.vertices).buffer),
                                               STRIDE);
  let offset = 0;
  for (const [name, size] of LAYOUT) {
    geometry.setAttribute(name, new THREE.InterleavedBufferAttribute(vertices, size, offset));
    offset += size;
  }
  // three counts the vertices it draws from the attribute named "position".
  geometry.setAttribute("position", geometry.getAttribute("in_position"));
  if (obj.uvs) {
    geometry.setAttribute("in_uv", new THREE.BufferAttribute(
      new Float32Array(bytes(obj.uvs).buffer), 2));
  }
  if (obj.colors) {
    const colors = new THREE.InterleavedBuffer(new Float32Array(bytes(obj.colors).buffer),
                                               COLOR_STRIDE);
    geometry.setAttribute("in_color", new THREE.InterleavedBufferAttribute(
      colors, 4, COLOR_OFFSET[shading]));
  }
  return geometry;
}

// The object's mesh drawn with pyshade's program for `shading` ("flat", "gouraud" or
// "phong"; wireframe needs pyshade's two passes, which one material cannot give), with
// the scene's lights and frame blocks shared between objects.
export function pyshadeMesh(obj, shading, viewProjection, sharedBlocks) {
  if (!(shading in obj.variants) || shading === "wireframe") {
    throw new Error(`pyshade_three: ${obj.name}: shading ${shading} is not drawn by this ` +
                    "example; use flat, gouraud or phong");
  }
  const variant = obj.variants[shading];
  const floats = (b64) => Array.from(new Float32Array(bytes(b64).buffer));
  const material = new THREE.RawShaderMaterial({
    glslVersion: THREE.GLSL3,
    vertexShader: withoutVersion(variant.vertex),
    fragmentShader: withoutVersion(variant.fragment),
    uniforms: {
      u_model: { value: new THREE.Matrix4().fromArray(floats(obj.u_model)) },
      u_normal_matrix: { value: new THREE.Matrix3().fromArray(floats(obj.u_normal_matrix)) },
      u_view_projection: { value: viewProjection },
      u_winding_sign: { value: obj.u_winding_sign },
      u_edge_color: { value: new THREE.Vector3(...obj.u_edge_color) },
      // k of rho_s' = rho_s + k (c - 1), read where a metal has vertex colours.
      u_vertex_color_specular: { value: new THREE.Vector3(...obj.u_vertex_color_specular) },
      ...textureUniforms(obj),
    },
    // As `pyshade render` draws: both faces, depth test LESS, no blending.
    side: THREE.DoubleSide,
    depthFunc: THREE.LessDepth,
    blending: THREE.NoBlending,
  });
  material.uniformsGroups = [sharedBlocks.lights, packedBlock("PyshadeMaterial", obj.material),
                             sharedBlocks.frame];
  const mesh = new THREE.Mesh(pyshadeGeometry(obj, shading), material);
  // pyshade's u_model places the mesh; three's own matrices stay identity and unused.
  mesh.frustumCulled = false;
  return mesh;
}

// sRGB output as `pyshade render` writes it (pyshade.web.srgb): the scene goes into a
// linear RGBA32F render target, then pyshade's encode_srgb pass (payload.encode_pass)
// writes encode_srgb(clamp(I, 0, 1)) to the 8-bit canvas, which rounds it as
// pyshade.outputs.encoding.quantize does. three's own outputColorSpace cannot stand in:
// three applies it only inside its built-in shader chunks, never to a RawShaderMaterial,
// and its sRGBTransferOETF is not pyshade's formula (docs/web.md measures the two).
export function srgbOutput(renderer, pass, width, height) {
  if (!renderer.extensions.has("EXT_color_buffer_float")) {
    throw new Error("pyshade_three: this scene is written sRGB and is encoded from a " +
                    "float image, which needs WebGL2's EXT_color_buffer_float; this " +
                    "browser has none (write the scene with output_encoding = \"linear\")");
  }
  const target = new THREE.WebGLRenderTarget(width, height, {
    type: THREE.FloatType, format: THREE.RGBAFormat, colorSpace: THREE.NoColorSpace,
    minFilter: THREE.NearestFilter, magFilter: THREE.NearestFilter, generateMipmaps: false,
    depthBuffer: true, stencilBuffer: false, samples: 0 });
  const material = new THREE.RawShaderMaterial({
    glslVersion: THREE.GLSL3,
    vertexShader: withoutVersion(pass.vertex),
    fragmentShader: withoutVersion(pass.fragment),
    uniforms: { u_linear: { value: target.texture } },
    depthTest: false, depthWrite: false, blending: THREE.NoBlending,
  });
  // encode_srgb.vert makes its one full-screen triangle from gl_VertexID; three still
  // counts the vertices from "position", which the program does not read.
  const triangle = new THREE.BufferGeometry();
  triangle.setAttribute("position", new THREE.BufferAttribute(new Float32Array(9), 3));
  const mesh = new THREE.Mesh(triangle, material);
  mesh.frustumCulled = false;
  const scene = new THREE.Scene();
  scene.add(mesh);
  return { target, scene };
}

// The scene payload drawn into `canvas` by a THREE.WebGLRenderer; returns the interface
// the page puts on window.pyshade (as pyshade's own viewer: gl, readPixels, frames).
export function drawPayload(data, canvas) {
  // pyshade writes linear colour and the payload's background is linear: no conversion.
  THREE.ColorManagement.enabled = false;
  const [width, height] = data.size;
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: false, alpha: true,
                                             premultipliedAlpha: false,
                                             preserveDrawingBuffer: true });
  renderer.outputColorSpace = THREE.LinearSRGBColorSpace;
  renderer.setPixelRatio(1);
  renderer.setSize(width, height, false);
  // Draw calls count over a whole frame (the scene and the sRGB pass), not one render().
  renderer.info.autoReset = false;
  const [r, g, b, a] = data.background;
  renderer.setClearColor(new THREE.Color(r, g, b), a);
  // projection x view in float64 (three's Matrix4), as numpy multiplies them.
  const viewProjection = new THREE.Matrix4().multiplyMatrices(
    new THREE.Matrix4().fromArray(data.camera.projection),
    new THREE.Matrix4().fromArray(data.camera.view));
  const shared = { lights: packedBlock("PyshadeLights", data.blocks.PyshadeLights),
                   frame: packedBlock("PyshadeFrame", data.blocks.PyshadeFrame) };
  checkFloatFiltering(renderer, data.objects);
  const scene = new THREE.Scene();
  data.objects.forEach((obj, i) => {
    scene.add(pyshadeMesh(obj, data.shading[i], viewProjection, shared));
  });
  const encode = data.encode_pass ? srgbOutput(renderer, data.encode_pass, width, height)
                                  : null;
  // The camera only satisfies renderer.render: pyshade's u_view_projection places things.
  const camera = new THREE.Camera();
  // three logs a compile or link failure and draws nothing: make it an error that
  // names the stage instead.
  let failure = null;
  renderer.debug.onShaderError = (gl, program, vertex, fragment) => {
    const logs = [["vertex", gl.getShaderInfoLog(vertex)], ["fragment", gl.getShaderInfoLog(fragment)],
                  ["link", gl.getProgramInfoLog(program)]].filter(([, log]) => log);
    failure = "pyshade_three: the program did not build: " +
      logs.map(([stage, log]) => `${stage}: ${log.trim()}`).join("; ");
  };
  const api = { gl: renderer.getContext(), renderer, frames: 0, encoded: encode !== null };
  api.draw = () => {
    renderer.info.reset();
    renderer.setRenderTarget(encode === null ? null : encode.target);
    renderer.render(scene, camera);
    if (encode !== null) {
      renderer.setRenderTarget(null);
      renderer.render(encode.scene, camera);
    }
    if (failure !== null) throw new Error(failure);
    api.frames += 1;
  };
  // The drawn pixels, RGBA rows from the top, as base64 (readPixels gives the bottom first).
  api.readPixels = () => {
    const gl = api.gl;
    const pixels = new Uint8Array(width * height * 4);
    gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
    let text = "";
    for (let row = height - 1; row >= 0; row--) {
      const line = pixels.subarray(row * width * 4, (row + 1) * width * 4);
      for (let i = 0; i < line.length; i += 0x8000) {
        text += String.fromCharCode.apply(null, line.subarray(i, i + 0x8000));
      }
    }
    return btoa(text);
  };
  api.draw();
  return api;
}
