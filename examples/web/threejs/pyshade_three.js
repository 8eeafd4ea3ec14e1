// pyshade's gles300 programs as three.js materials: each object of a scene payload
// (pyshade.web.payload.scene_payload) becomes a THREE.Mesh with a RawShaderMaterial
// (GLSL3) whose three std140 blocks are THREE.UniformsGroups holding pyshade's packed
// bytes as they are (pyshade.gpu.std140), so three draws the equation the NumPy twin checks.
import * as THREE from "three";

// The per-face vertex buffer of pyshade.web.payload.face_vertices: 18 floats a vertex.
const LAYOUT = [["in_position", 3], ["in_normal", 3], ["in_corner0", 3],
                ["in_corner1", 3], ["in_corner2", 3], ["in_barycentric", 3]];
const STRIDE = 18;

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

// The object's mesh drawn with pyshade's program for `shading` ("flat", "gouraud" or
// "phong"; wireframe needs pyshade's two passes, which one material cannot give), with
// the scene's lights and frame blocks shared between objects.
export function pyshadeMesh(obj, shading, viewProjection, sharedBlocks) {
  if (!(shading in obj.variants) || shading === "wireframe") {
    throw new Error(`pyshade_three: ${obj.name}: shading ${shading} is not drawn by this ` +
                    "example; use flat, gouraud or phong");
  }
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
    },
    // As `pyshade render` draws: both faces, depth test LESS, no blending.
    side: THREE.DoubleSide,
    depthFunc: THREE.LessDepth,
    blending: THREE.NoBlending,
  });
  material.uniformsGroups = [sharedBlocks.lights, packedBlock("PyshadeMaterial", obj.material),
                             sharedBlocks.frame];
  const mesh = new THREE.Mesh(geometry, material);
  // pyshade's u_model places the mesh; three's own matrices stay identity and unused.
  mesh.frustumCulled = false;
  return mesh;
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
  const [r, g, b, a] = data.background;
  renderer.setClearColor(new THREE.Color(r, g, b), a);
  // projection x view in float64 (three's Matrix4), as numpy multiplies them.
  const viewProjection = new THREE.Matrix4().multiplyMatrices(
    new THREE.Matrix4().fromArray(data.camera.projection),
    new THREE.Matrix4().fromArray(data.camera.view));
  const shared = { lights: packedBlock("PyshadeLights", data.blocks.PyshadeLights),
                   frame: packedBlock("PyshadeFrame", data.blocks.PyshadeFrame) };
  const scene = new THREE.Scene();
  data.objects.forEach((obj, i) => {
    scene.add(pyshadeMesh(obj, data.shading[i], viewProjection, shared));
  });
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
  const api = { gl: renderer.getContext(), renderer, frames: 0 };
  api.draw = () => {
    renderer.render(scene, camera);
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
