// pyshade's web viewer: a WebGL2 host of the gles300 target (pyshade.variant.gles).
// pyshadeViewer(data, canvas, overlay, keys) draws the scene payload (pyshade.web.payload)
// into the canvas as `pyshade render` does (depth test LESS; wireframe: a depth-only
// fill pushed back by polygon offset, then the edges with depth test LEQUAL; opaque and
// masked objects first, then blended ones back to front, viewer_order.js; the shadow
// maps once at load, viewer_shadows.js; the planar mirror's reflection pass before the
// main pass, viewer_mirror.js) and answers keys (from `keys`, the window or the
// widget's element) and the mouse as `pyshade view` does (H draws every object with its
// variants without shadow lookups, `unshadowed`, as controls.apply turns casts_shadows off). It returns the interface the
// page puts on window.pyshade and the notebook widget keeps; onCamera(camera), when set,
// hears every camera change.
function pyshadeViewer(data, canvas, overlay, keys) {
  "use strict";
  const api = { ready: false, error: null, frames: 0, onCamera: null, encode: null };
  const SHADING_KEYS = { "1": "wireframe", "2": "flat", "3": "gouraud", "4": "phong" };
  const BINDINGS = { PyshadeLights: 0, PyshadeMaterial: 1, PyshadeFrame: 2 };
  const LAYOUT = [["in_position", 3], ["in_normal", 3], ["in_corner0", 3],
                  ["in_corner1", 3], ["in_corner2", 3], ["in_barycentric", 3]];
  const STRIDE = 18 * 4;
  const PITCH_LIMIT = 1.5, ORBIT_PER_PIXEL = 0.01, ZOOM_PER_STEP = 0.9;

  function bytes(b64) {
    const raw = atob(b64);
    const out = new Uint8Array(raw.length);
    for (let i = 0; i < raw.length; i++) out[i] = raw.charCodeAt(i);
    return out;
  }
  function floats(b64) { return new Float32Array(bytes(b64).buffer); }

  // Vector helpers for the orbit camera (the view matrix is look-at, as pyrr builds it).
  const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
  const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
  const scale = (a, s) => [a[0] * s, a[1] * s, a[2] * s];
  const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                           a[0] * b[1] - a[1] * b[0]];
  const unit = (a) => { const n = Math.hypot(a[0], a[1], a[2]); return n > 0 ? scale(a, 1 / n) : a; };
  function lookAt(eye, target, up) {  // column-major 4 x 4, world to eye
    const f = unit(sub(target, eye)), s = unit(cross(f, up)), u = cross(s, f);
    return new Float32Array([s[0], u[0], -f[0], 0, s[1], u[1], -f[1], 0,
                             s[2], u[2], -f[2], 0, -dot(s, eye), -dot(u, eye), dot(f, eye), 1]);
  }
  function multiply(a, b) {  // column-major a x b, in float64 as numpy multiplies them
    const out = new Float64Array(16);
    for (let c = 0; c < 4; c++) for (let r = 0; r < 4; r++) {
      let sum = 0;
      for (let k = 0; k < 4; k++) sum += a[k * 4 + r] * b[c * 4 + k];
      out[c * 4 + r] = sum;
    }
    return new Float32Array(out);
  }

  let gl = null;
  const programs = new Map();  // vertex + fragment source -> WebGLProgram
  const state = { shading: null, lightsOff: new Set(), orbit: null, shadows: true };

  function compile(vertex, fragment) {
    const key = vertex + "\u0000" + fragment;
    if (programs.has(key)) return programs.get(key);
    const program = gl.createProgram();
    for (const [type, text, stage] of [[gl.VERTEX_SHADER, vertex, "vertex"],
                                       [gl.FRAGMENT_SHADER, fragment, "fragment"]]) {
      const shader = gl.createShader(type);
      gl.shaderSource(shader, text);
      gl.compileShader(shader);
      if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) {
        throw new Error("pyshade: the " + stage + " stage did not compile: " +
                        gl.getShaderInfoLog(shader));
      }
      gl.attachShader(program, shader);
    }
    gl.linkProgram(program);
    if (!gl.getProgramParameter(program, gl.LINK_STATUS)) {
      throw new Error("pyshade: the program did not link: " + gl.getProgramInfoLog(program));
    }
    // ES 3.00 can set no binding in the source: bind each block by name, as GL 3.30 does.
    for (const [name, binding] of Object.entries(BINDINGS)) {
      const index = gl.getUniformBlockIndex(program, name);
      if (index !== gl.INVALID_INDEX) gl.uniformBlockBinding(program, index, binding);
    }
    programs.set(key, program);
    return program;
  }

  // Every shading model's program; null where no light casts shadows (none to drop).
  function compileVariants(sources) {
    if (!sources) return null;
    const variants = {};
    for (const [shading, source] of Object.entries(sources)) {
      variants[shading] = compile(source.vertex, source.fragment);
    }
    return variants;
  }

  // The program an item is drawn with in `shading`: with shadows off (H), the variant
  // without shadow lookups, as `pyshade view` draws the scene controls.apply makes.
  function programFor(item, shading) {
    const variants = state.shadows || !item.unshadowed ? item.variants : item.unshadowed;
    return variants[shading];
  }

  function uniformBuffer(data) {
    const buffer = gl.createBuffer();
    gl.bindBuffer(gl.UNIFORM_BUFFER, buffer);
    gl.bufferData(gl.UNIFORM_BUFFER, data, gl.DYNAMIC_DRAW);
    return buffer;
  }

  function setup() {
    const [width, height] = data.size;
    canvas.width = width;
    canvas.height = height;
    gl = canvas.getContext("webgl2", { antialias: false, preserveDrawingBuffer: true,
                                       alpha: true, premultipliedAlpha: false, depth: true });
    if (!gl) throw new Error("pyshade: this browser gives no WebGL2 context");
    api.gl = gl;
    api.lightBlock = bytes(data.blocks.PyshadeLights);
    api.frameBlock = bytes(data.blocks.PyshadeFrame);
    api.lights = uniformBuffer(api.lightBlock);
    api.frame = uniformBuffer(api.frameBlock);
    api.objects = data.objects.map((obj, source) => {
      const vbo = gl.createBuffer();
      gl.bindBuffer(gl.ARRAY_BUFFER, vbo);
      gl.bufferData(gl.ARRAY_BUFFER, bytes(obj.vertices), gl.STATIC_DRAW);
      let colors = null;  // vertex colours: corner RGBA, face mean RGBA (payload.COLOR_LAYOUT)
      if (obj.colors) {
        colors = gl.createBuffer();
        gl.bindBuffer(gl.ARRAY_BUFFER, colors);
        gl.bufferData(gl.ARRAY_BUFFER, bytes(obj.colors), gl.STATIC_DRAW);
      }
      const variants = compileVariants(obj.variants);
      const unshadowed = compileVariants(obj.unshadowed);
      let uvs = null;  // texture coordinates, one (u, v) per per-face vertex
      if (obj.uvs) {
        uvs = gl.createBuffer();
        gl.bindBuffer(gl.ARRAY_BUFFER, uvs);
        gl.bufferData(gl.ARRAY_BUFFER, bytes(obj.uvs), gl.STATIC_DRAW);
      }
      const textures = obj.textures.map(createTexture);
      // A blended object's faces are drawn far to near through an index buffer sorted
      // per frame (viewer_order.js) from its corners' world positions.
      const corners = obj.world_corners ? new Float64Array(bytes(obj.world_corners).buffer) : null;
      return { obj, source, vbo, colors, uvs, textures, variants, unshadowed, vaos: new Map(),
               material: uniformBuffer(bytes(obj.material)),
               model: floats(obj.u_model), normal: floats(obj.u_normal_matrix),
               corners, order: corners ? gl.createBuffer() : null };
    });
    if (data.encode_pass) setupEncodePass(width, height);
    api.shadowMaps = data.shadows ? pyshadeDrawShadowMaps(gl, data.shadows, api.objects, compile, floats) : [];
    api.environment = data.environment ? pyshadeEnvironment(gl, data.environment, bytes) : null;
    api.mirror = data.mirror ? pyshadeMirrorSetup(gl, data.mirror, api.objects, data.size,
                                                  compileVariants, bytes, floats) : null;
  }

  // sRGB output (pyshade.web.srgb): the scene is drawn into a linear RGBA32F target with
  // its own depth buffer, then encode_srgb runs over it into the 8-bit canvas.
  function setupEncodePass(width, height) {
    if (!gl.getExtension("EXT_color_buffer_float")) {
      throw new Error("pyshade: this scene is written sRGB and the page encodes it from a " +
                      "float image, which needs WebGL2's EXT_color_buffer_float; this " +
                      "browser has none (export the scene with output_encoding = \"linear\")");
    }
    // Blending into a float32 target is an extension of its own in WebGL2.
    if (data.objects.some((obj) => obj.alpha_mode === "blend") && !gl.getExtension("EXT_float_blend")) {
      throw new Error("pyshade: this scene blends transparent objects into the float image " +
                      "its sRGB output is encoded from, which needs WebGL2's EXT_float_blend; " +
                      "this browser has none (export the scene with output_encoding = \"linear\")");
    }
    const { texture: linear, framebuffer } = pyshadeFloatTarget(
      gl, width, height, "the float target of the sRGB pass");
    const program = compile(data.encode_pass.vertex, data.encode_pass.fragment);
    api.encode = { linear, framebuffer, program, vao: gl.createVertexArray() };
  }

  function encodeToCanvas() {
    const pass = api.encode;
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.disable(gl.DEPTH_TEST);
    gl.disable(gl.BLEND);
    gl.useProgram(pass.program);
    gl.activeTexture(gl.TEXTURE0);
    gl.bindTexture(gl.TEXTURE_2D, pass.linear);
    gl.uniform1i(gl.getUniformLocation(pass.program, "u_linear"), 0);
    gl.bindVertexArray(pass.vao);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
  }

  // A texture as pyshade.gpu.textures uploads it (pyshade.web.textures): 8-bit texels
  // (SRGB8_ALPHA8 when sRGB, decoded before filtering) or float32 ones; mipmaps for
  // trilinear; "mirror" is clamped here and folded in GLSL.
  function createTexture(spec) {
    const texture = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_2D, texture);
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
    const raw = bytes(spec.texels);
    if (spec.format === "rgba32f") {
      if (spec.filter !== "nearest" && !gl.getExtension("OES_texture_float_linear")) {
        throw new Error("pyshade: a float texture is filtered " + spec.filter + " and this " +
                        "browser cannot filter float textures (OES_texture_float_linear)");
      }
      if (spec.filter === "trilinear") gl.getExtension("EXT_color_buffer_float");
      gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, spec.width, spec.height, 0, gl.RGBA,
                    gl.FLOAT, new Float32Array(raw.buffer));
    } else {
      gl.texImage2D(gl.TEXTURE_2D, 0, spec.format === "srgb8_alpha8" ? gl.SRGB8_ALPHA8 : gl.RGBA8,
                    spec.width, spec.height, 0, gl.RGBA, gl.UNSIGNED_BYTE, raw);
    }
    const min = { nearest: gl.NEAREST, bilinear: gl.LINEAR, trilinear: gl.LINEAR_MIPMAP_LINEAR };
    if (spec.filter === "trilinear") gl.generateMipmap(gl.TEXTURE_2D);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, min[spec.filter]);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER,
                     spec.filter === "nearest" ? gl.NEAREST : gl.LINEAR);
    const wrap = spec.repeat ? gl.REPEAT : gl.CLAMP_TO_EDGE;
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, wrap);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, wrap);
    return { spec, texture };
  }

  function bindTextures(program, item) {
    for (const { spec, texture } of item.textures) {
      gl.activeTexture(gl.TEXTURE0 + spec.unit);
      gl.bindTexture(gl.TEXTURE_2D, texture);
      const sampler = gl.getUniformLocation(program, spec.sampler);
      if (sampler) gl.uniform1i(sampler, spec.unit);
      for (const [name, value] of Object.entries(spec.uniforms)) {
        const at = gl.getUniformLocation(program, name);
        if (!at) continue;
        if (Array.isArray(value)) gl.uniform2fv(at, value);
        else gl.uniform1i(at, value);  // a bool: mirrored repeat
      }
    }
  }

  function vertexArray(item, program, shading) {
    if (item.vaos.has(program)) return item.vaos.get(program);
    const vao = gl.createVertexArray();
    gl.bindVertexArray(vao);
    gl.bindBuffer(gl.ARRAY_BUFFER, item.vbo);
    let offset = 0;
    for (const [name, size] of LAYOUT) {
      const location = gl.getAttribLocation(program, name);
      if (location >= 0) {
        gl.enableVertexAttribArray(location);
        gl.vertexAttribPointer(location, size, gl.FLOAT, false, STRIDE, offset);
      }
      offset += size * 4;
    }
    const uv = gl.getAttribLocation(program, "in_uv");
    if (item.uvs !== null && uv >= 0) {
      gl.bindBuffer(gl.ARRAY_BUFFER, item.uvs);
      gl.enableVertexAttribArray(uv);
      gl.vertexAttribPointer(uv, 2, gl.FLOAT, false, 8, 0);
    }
    const color = gl.getAttribLocation(program, "in_color");
    if (item.colors !== null && color >= 0) {
      // Flat shading lights each face with its corners' mean, as flat_shading.geom does.
      gl.bindBuffer(gl.ARRAY_BUFFER, item.colors);
      gl.enableVertexAttribArray(color);
      gl.vertexAttribPointer(color, 4, gl.FLOAT, false, 32, shading === "flat" ? 16 : 0);
    }
    item.vaos.set(program, vao);
    return vao;
  }

  function cameraMatrices() {
    const cam = data.camera;
    if (state.orbit === null) {
      return { eye: cam.eye, target: cam.target,
               viewProjection: multiply(cam.projection, cam.view) };
    }
    const o = state.orbit, c = Math.cos(o.pitch);
    const eye = add(o.target, scale([c * Math.sin(o.yaw), Math.sin(o.pitch),
                                     c * Math.cos(o.yaw)], o.distance));
    // As pyshade.viewer.controls.apply: an orbiting camera's up is +y.
    return { eye, target: o.target,
             viewProjection: multiply(cam.projection, lookAt(eye, o.target, [0, 1, 0])) };
  }

  function uploadBlocks(camera) {
    // PyshadeFrame: u_eye (0), u_view_direction (16); u_global_ambient (32) as packed.
    const frame = new Float32Array(api.frameBlock.slice().buffer);
    const view = unit(sub(camera.eye, camera.target));
    frame.set(camera.eye, 0);
    frame.set(view, 4);
    data.lights.forEach((light, i) => {  // an ambient light's La leaves u_global_ambient
      if (light.type === "ambient" && state.lightsOff.has(i)) {
        for (let c = 0; c < 3; c++) frame[8 + c] -= light.ambient[c];
      }
    });
    gl.bindBuffer(gl.UNIFORM_BUFFER, api.frame);
    gl.bufferSubData(gl.UNIFORM_BUFFER, 0, frame);
    gl.bindBuffer(gl.UNIFORM_BUFFER, api.lights);
    gl.bufferSubData(gl.UNIFORM_BUFFER, 0, switchedLights(api.lightBlock, view));
    if (api.mirror) {  // the reflected lights, in the same order and slots
      gl.bindBuffer(gl.UNIFORM_BUFFER, api.mirror.lights);
      gl.bufferSubData(gl.UNIFORM_BUFFER, 0, switchedLights(api.mirror.lightBlock, view));
    }
  }

  // PyshadeLights, 128 bytes (32 floats) per light: a light switched off has no
  // ambient (8), diffuse (12) or specular (16); an infinite viewer's directional light
  // carries its halfway vector (28) for the current view direction.
  function switchedLights(block, view) {
    const lights = new Float32Array(block.slice().buffer);
    data.lights.forEach((light, i) => {
      if (light.type === "ambient") return;
      const at = 32 * light.slot;
      if (state.lightsOff.has(i)) {
        for (const field of [8, 12, 16]) lights.fill(0, at + field, at + field + 3);
      }
      if (data.infinite_viewer && light.type === "directional") {
        const direction = Array.from(lights.subarray(at + 24, at + 27));
        lights.set(unit(add(direction, view)), at + 28);
      }
    });
    return lights;
  }

  // pass: what differs in the mirror's reflection pass (clip plane, shadow lookups and
  // environment through the reflection) or the main pass (the mirror's image).
  function setUniforms(program, item, camera, pass) {
    const viewProjection = camera.viewProjection;
    gl.useProgram(program);
    const set = (name, apply) => { const at = gl.getUniformLocation(program, name); if (at) apply(at); };
    set("u_model", (at) => gl.uniformMatrix4fv(at, false, item.model));
    set("u_normal_matrix", (at) => gl.uniformMatrix3fv(at, false, item.normal));
    set("u_view_projection", (at) => gl.uniformMatrix4fv(at, false, viewProjection));
    set("u_winding_sign", (at) => gl.uniform1f(at, item.obj.u_winding_sign));
    set("u_edge_color", (at) => gl.uniform3fv(at, item.obj.u_edge_color));
    set("u_alpha", (at) => gl.uniform1f(at, item.obj.u_alpha));
    set("u_alpha_cutoff", (at) => gl.uniform1f(at, item.obj.u_alpha_cutoff));
    set("u_reflectivity", (at) => gl.uniform1f(at, item.obj.u_reflectivity));
    set("u_vertex_color_specular", (at) => gl.uniform3fv(at, item.obj.u_vertex_color_specular));
    bindTextures(program, item);
    const reflection = pass.reflection;
    pyshadeBindShadowMaps(gl, program, api.shadowMaps, reflection ? reflection.shadowLookups : null);
    pyshadeBindEnvironment(gl, program, api.environment,
                           reflection ? reflection.environmentOrientation : null);
    if (reflection) {
      set("u_clip_plane", (at) => gl.uniform4fv(at, pyshadeMirrorPlane(reflection.spec.plane, camera.eye)));
    }
    if (pass.mirrorImage) {
      set("u_mirror_image", (at) => {
        gl.activeTexture(gl.TEXTURE0 + data.mirror.unit);
        gl.bindTexture(gl.TEXTURE_2D, pass.mirrorImage);
        gl.uniform1i(at, data.mirror.unit);
      });
    }
  }

  // A blended object (pyshade.render.draw.blend): every face (none culled), far to near,
  // C = a C_src + (1 - a) C_dst and A = a + (1 - a) A_dst, depth tested, not written.
  function drawBlended(item, program, shading, camera, pass) {
    setUniforms(program, item, camera, pass);
    gl.bindVertexArray(vertexArray(item, program, shading));
    const indices = pyshadeBackToFront(item.corners, camera.eye,
                                       pyshadeForward(camera.eye, camera.target));
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, item.order);  // held by the vertex array
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, indices, gl.DYNAMIC_DRAW);
    gl.enable(gl.BLEND);
    gl.blendFuncSeparate(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA, gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
    gl.depthMask(false);
    gl.depthFunc(gl.LESS);
    gl.drawElements(gl.TRIANGLES, indices.length, gl.UNSIGNED_INT, 0);
    gl.depthMask(true);
    gl.disable(gl.BLEND);
  }

  function draw() {
    const camera = cameraMatrices();
    uploadBlocks(camera);
    const shadings = api.objects.map((item, i) => state.shading || data.shading[i]);
    // The reflection pass first (pyshade.render.draw.mirror), where the mirror is drawn
    // Phong (`pyshade view`'s other shading keys drop its reflection).
    const mirror = api.mirror && shadings[api.mirror.spec.mirror] === "phong" ? api.mirror : null;
    if (mirror) {
      gl.activeTexture(gl.TEXTURE0 + data.mirror.unit);
      gl.bindTexture(gl.TEXTURE_2D, null);  // no feedback from last frame's image
      gl.enable(mirror.clip.CLIP_DISTANCE0_WEBGL);
      drawPass(mirror.items, shadings, camera, mirror.framebuffer, mirror.lights,
               { reflection: mirror });
      gl.disable(mirror.clip.CLIP_DISTANCE0_WEBGL);
    }
    drawPass(api.objects, shadings, camera, api.encode ? api.encode.framebuffer : null,
             api.lights, { mirrorImage: mirror ? mirror.image : null });
    if (api.encode) encodeToCanvas();
    gl.bindVertexArray(null);
    api.frames += 1;
    if (api.onCamera !== null) api.onCamera(api.camera());
  }

  // One surface pass: clear, then the items in pyshade.plan.draw_order's order, each
  // shaded as its scene object (item.source) is.
  function drawPass(items, shadings, camera, framebuffer, lights, pass) {
    const [width, height] = data.size;
    gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
    gl.viewport(0, 0, width, height);
    gl.disable(gl.BLEND);
    gl.disable(gl.CULL_FACE);
    gl.enable(gl.DEPTH_TEST);
    gl.depthMask(true);
    gl.colorMask(true, true, true, true);
    gl.clearColor(...data.background);
    gl.clearDepth(1.0);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    gl.bindBufferBase(gl.UNIFORM_BUFFER, BINDINGS.PyshadeLights, lights);
    gl.bindBufferBase(gl.UNIFORM_BUFFER, BINDINGS.PyshadeFrame, api.frame);
    // Wireframe edges are drawn opaque whatever the material (draw_order.alpha_mode).
    const blended = items.map((item) =>
      item.obj.alpha_mode === "blend" && shadings[item.source] !== "wireframe");
    const order = pyshadeDrawOrder(blended, items.map((item) => item.obj.centre), camera.eye);
    for (const i of order) {
      const item = items[i], shading = shadings[item.source];
      gl.bindBufferBase(gl.UNIFORM_BUFFER, BINDINGS.PyshadeMaterial, item.material);
      if (blended[i]) {
        drawBlended(item, programFor(item, shading), shading, camera, pass);
        continue;
      }
      if (shading === "wireframe") {
        // Depth only, pushed back, so the edges drawn next pass LEQUAL over their faces.
        const fill = programFor(item, "phong");
        setUniforms(fill, item, camera, pass);
        gl.bindVertexArray(vertexArray(item, fill, "phong"));
        gl.colorMask(false, false, false, false);
        gl.enable(gl.POLYGON_OFFSET_FILL);
        gl.polygonOffset(1.0, 1.0);
        gl.depthFunc(gl.LESS);
        gl.drawArrays(gl.TRIANGLES, 0, item.obj.count);
        gl.disable(gl.POLYGON_OFFSET_FILL);
        gl.colorMask(true, true, true, true);
        gl.depthFunc(gl.LEQUAL);
      } else {
        gl.depthFunc(gl.LESS);
      }
      const program = programFor(item, shading);
      setUniforms(program, item, camera, pass);
      gl.bindVertexArray(vertexArray(item, program, shading));
      gl.drawArrays(gl.TRIANGLES, 0, item.obj.count);
    }
  }

  function orbitOf() {
    const cam = data.camera, offset = sub(cam.eye, cam.target);
    const distance = Math.hypot(...offset) || 1.0;
    const pitch = Math.asin(Math.max(-1, Math.min(1, offset[1] / distance)));
    return { target: cam.target.slice(), distance, yaw: Math.atan2(offset[0], offset[2]),
             pitch: Math.max(-PITCH_LIMIT, Math.min(PITCH_LIMIT, pitch)) };
  }

  // Keys as in `pyshade view`: 1-4 the shading model, 0 the scene's, F1..F12 a light
  // on/off, H shadows on/off, R reset; ? shows or hides the key help (the first frame
  // has no overlay).
  function press(key) {
    const name = key.toUpperCase();
    if (name in SHADING_KEYS) state.shading = SHADING_KEYS[name];
    else if (name === "0") state.shading = null;
    else if (/^F([1-9]|1[0-2])$/.test(name)) {
      const index = Number(name.slice(1)) - 1;
      if (index < data.lights.length) {
        if (state.lightsOff.has(index)) state.lightsOff.delete(index);
        else state.lightsOff.add(index);
      }
    } else if (name === "H") state.shadows = !state.shadows;
    else if (name === "R") {
      state.shading = null; state.lightsOff.clear(); state.orbit = null; state.shadows = true;
    }
    else if (name === "?") { overlay.hidden = !overlay.hidden; return true; }
    else return false;
    draw();
    return true;
  }

  function installControls() {
    keys.addEventListener("keydown", (event) => { if (press(event.key)) event.preventDefault(); });
    let drag = null;
    canvas.addEventListener("contextmenu", (event) => event.preventDefault());
    canvas.addEventListener("mousedown", (event) => { drag = { x: event.clientX, y: event.clientY, button: event.button }; });
    window.addEventListener("mouseup", () => { drag = null; });
    window.addEventListener("mousemove", (event) => {
      if (drag === null) return;
      const dx = event.clientX - drag.x, dy = event.clientY - drag.y;
      drag.x = event.clientX; drag.y = event.clientY;
      const o = state.orbit || (state.orbit = orbitOf());
      if (drag.button === 0) {
        o.yaw -= dx * ORBIT_PER_PIXEL;
        o.pitch = Math.max(-PITCH_LIMIT, Math.min(PITCH_LIMIT, o.pitch + dy * ORBIT_PER_PIXEL));
      } else {  // pan_by: the point under the cursor at the target's depth follows it
        const eye = cameraMatrices().eye, forward = unit(sub(o.target, eye));
        const right = unit(cross(forward, [0, 1, 0])), up = cross(right, forward);
        const step = 2 * o.distance * Math.tan(data.camera.fov_y * Math.PI / 360) / data.size[1];
        o.target = add(o.target, add(scale(right, -dx * step), scale(up, dy * step)));
      }
      draw();
    });
    canvas.addEventListener("wheel", (event) => {
      event.preventDefault();
      const o = state.orbit || (state.orbit = orbitOf());
      // zoom_by: a step up (deltaY < 0) brings the eye 10 % closer, kept beyond 2 near.
      const steps = -Math.sign(event.deltaY);
      o.distance = Math.max(o.distance * Math.pow(ZOOM_PER_STEP, steps), 2 * data.camera.near);
      draw();
    }, { passive: false });
  }

  api.press = press;
  api.draw = draw;
  // The current camera, for a notebook to render the same view headless.
  api.camera = () => {
    const c = cameraMatrices();
    return { eye: c.eye, target: c.target, up: state.orbit === null ? data.camera.up : [0, 1, 0] };
  };
  // The drawn pixels, RGBA rows from the top, as base64 (readPixels gives the bottom first).
  api.readPixels = () => {
    const [width, height] = data.size;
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
  try {
    setup();
    draw();
    installControls();
    api.ready = true;
  } catch (error) {
    api.error = String(error && error.message ? error.message : error);
    console.error(api.error);
  }
  return api;
}
