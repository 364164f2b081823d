// Runs the GLSL kernels of ports/glsl/rayhit.glsl in headless Chromium (WebGL2 on SwiftShader)
// against every case of vectors/rayhit-vectors.json and compares with the float32
// expectations. Prints "N passed, M failed" and exits non-zero on any failure.
//
// Transport is bit exact: inputs are rounded to float32 (Math.fround, as the generator does for
// expected32) and uploaded as their IEEE bits in an RGBA32UI texture; the shader reads them with
// texelFetch + uintBitsToFloat and writes its results back as bits (floatBitsToUint) into
// RGBA32UI colour attachments, which WebGL2 can render to and read without any extension. So
// NaN, ±Infinity and subnormal inputs reach the kernel unchanged and nothing is filtered,
// converted or canonicalised on the way out; only the kernel's own arithmetic runs on the GPU
// (SwiftShader may flush subnormal operands to zero there — a case that depends on it fails
// and is reported, not hidden).
//
// Pass rule per case: the reason code must equal expected32.reason; for a hit also
// |t − t₃₂| ≤ tolerance32.t, every component of point (O + tD, computed in the shader) within
// tolerance32.point and of the normal within tolerance32.normal, and frontFace equal. A case
// flagged `either-acceptable-32` also passes when it matches alternative32 the same way.
// The textbook variant runs on every sphere case too; its failures are reported (it is expected
// to fail the far-sphere family), and at least one must fail when far cases exist, which shows
// that this harness can tell a wrong kernel from a right one. It must pass every other sphere
// case: it takes the smallest root in range, as the library does, so that the precision pair
// shows the textbook discriminant's cancellation alone (the article's min() of the roots, which
// fails 21 near cases with the origin inside or on the sphere, is taught on the page itself).
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { launchChromium } from '../../../scripts/chromium.mjs';

const here = new URL('.', import.meta.url);
// RAYHIT_GLSL: another kernel file, e.g. a deliberately broken copy to see these tests fail.
const glslPath = process.env.RAYHIT_GLSL ?? fileURLToPath(new URL('../rayhit.glsl', here));
const vectorsPath = process.argv[2] ?? fileURLToPath(new URL('../../../vectors/rayhit-vectors.json', here));
const verbose = process.env.VERBOSE === '1';

/** JSON numbers, or the strings "NaN", "Infinity", "-Infinity". */
function num(v, what) {
  if (typeof v === 'number') return v;
  if (v === 'NaN' || v === 'Infinity' || v === '-Infinity') return Number(v);
  throw new RangeError(`${what}: expected a number or a non-finite string, got ${JSON.stringify(v)}`);
}
function vec(v, what) {
  if (!Array.isArray(v) || v.length !== 3) throw new RangeError(`${what}: expected [x, y, z]`);
  return v.map((x, i) => num(x, `${what}[${i}]`));
}

const KERNEL = { plane: 0, sphere: 1, textbook: 2 };
const TEXELS_PER_CASE = 4;
const CASES_PER_ROW = 256;

/** Packs one kernel invocation into 16 float32 slots (4 RGBA texels). */
function pack(c, kernel) {
  const { ray, range = {} } = c.input;
  const o = vec(ray.origin, `${c.id} origin`);
  const d = vec(ray.direction, `${c.id} direction`);
  const tMin = range.tMin === undefined ? 0 : num(range.tMin, `${c.id} tMin`);
  const tMax = range.tMax === undefined ? Infinity : num(range.tMax, `${c.id} tMax`);
  let p;
  let q;
  if (c.primitive === 'plane') {
    p = vec(c.input.plane.point, `${c.id} plane.point`);
    q = vec(c.input.plane.normal, `${c.id} plane.normal`);
  } else {
    p = vec(c.input.sphere.center, `${c.id} sphere.center`);
    q = [num(c.input.sphere.radius, `${c.id} sphere.radius`), 0, 0];
  }
  return [...o, 0, ...d, tMin, ...p, tMax, ...q, 0].map(Math.fround).map((x, i) => (i === 3 ? kernel : x));
}

const FRAGMENT = (lib) => `#version 300 es
precision highp float;
precision highp int;
precision highp usampler2D;
uniform usampler2D uIn;
uniform int uCount;
layout(location = 0) out uvec4 outHit;
layout(location = 1) out uvec4 outNormal;
layout(location = 2) out uvec4 outPoint;
${lib}
vec3 fetch3(int i, int k, out uint w) {
  uvec4 u = texelFetch(uIn, ivec2((i % ${CASES_PER_ROW}) * ${TEXELS_PER_CASE} + k, i / ${CASES_PER_ROW}), 0);
  w = u.w;
  return uintBitsToFloat(u.xyz);
}
void main() {
  ivec2 px = ivec2(gl_FragCoord.xy);
  int i = px.y * ${CASES_PER_ROW} + px.x;
  if (i >= uCount) { outHit = uvec4(0u); outNormal = uvec4(0u); outPoint = uvec4(0u); return; }
  uint kernel; uint tMinBits; uint tMaxBits; uint unused;
  vec3 o = fetch3(i, 0, kernel);
  vec3 d = fetch3(i, 1, tMinBits);
  vec3 p = fetch3(i, 2, tMaxBits);
  vec3 q = fetch3(i, 3, unused);
  float tMin = uintBitsToFloat(tMinBits);
  float tMax = uintBitsToFloat(tMaxBits);
  RayHit h;
  if (kernel == 0u) h = rayhitIntersectPlane(o, d, p, q, tMin, tMax);
  else if (kernel == 1u) h = rayhitIntersectSphere(o, d, p, q.x, tMin, tMax);
  else h = rayhitIntersectSphereTextbook(o, d, p, q.x, tMin, tMax);
  vec3 point = o + h.t * d;
  outHit = uvec4(floatBitsToUint(h.t), uint(h.reason), h.hit ? 1u : 0u, h.frontFace ? 1u : 0u);
  outNormal = uvec4(floatBitsToUint(h.normal), 0u);
  outPoint = uvec4(floatBitsToUint(point), 0u);
}
`;

/** In the page: run every packed invocation, return the three output planes as uint arrays. */
function runInPage({ fragment, data, count, perRow, texelsPerCase }) {
  const gl = document.createElement('canvas').getContext('webgl2');
  if (!gl) throw new Error('WebGL2 is not available');
  const compile = (type, src) => {
    const s = gl.createShader(type);
    gl.shaderSource(s, src);
    gl.compileShader(s);
    if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(s) ?? 'compile failed');
    return s;
  };
  const prog = gl.createProgram();
  gl.attachShader(prog, compile(gl.VERTEX_SHADER, '#version 300 es\nvoid main(){vec2 p=vec2(float((gl_VertexID<<1)&2),float(gl_VertexID&2));gl_Position=vec4(p*2.0-1.0,0.0,1.0);}'));
  gl.attachShader(prog, compile(gl.FRAGMENT_SHADER, fragment));
  gl.linkProgram(prog);
  if (!gl.getProgramParameter(prog, gl.LINK_STATUS)) throw new Error(gl.getProgramInfoLog(prog) ?? 'link failed');
  const rows = Math.ceil(count / perRow);
  const input = new Uint32Array(perRow * texelsPerCase * rows * 4);
  input.set(data);
  const tex = gl.createTexture();
  gl.bindTexture(gl.TEXTURE_2D, tex);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32UI, perRow * texelsPerCase, rows, 0, gl.RGBA_INTEGER, gl.UNSIGNED_INT, input);
  const fb = gl.createFramebuffer();
  gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
  const targets = [0, 1, 2].map((k) => {
    const t = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_2D, t);
    gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32UI, perRow, rows);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0 + k, gl.TEXTURE_2D, t, 0);
    return t;
  });
  gl.drawBuffers([gl.COLOR_ATTACHMENT0, gl.COLOR_ATTACHMENT1, gl.COLOR_ATTACHMENT2]);
  if (gl.checkFramebufferStatus(gl.FRAMEBUFFER) !== gl.FRAMEBUFFER_COMPLETE) throw new Error('framebuffer incomplete');
  gl.viewport(0, 0, perRow, rows);
  gl.useProgram(prog);
  gl.activeTexture(gl.TEXTURE0);
  gl.bindTexture(gl.TEXTURE_2D, tex);
  gl.uniform1i(gl.getUniformLocation(prog, 'uIn'), 0);
  gl.uniform1i(gl.getUniformLocation(prog, 'uCount'), count);
  gl.drawArrays(gl.TRIANGLES, 0, 3);
  const out = targets.map((_, k) => {
    gl.readBuffer(gl.COLOR_ATTACHMENT0 + k);
    const px = new Uint32Array(perRow * rows * 4);
    gl.readPixels(0, 0, perRow, rows, gl.RGBA_INTEGER, gl.UNSIGNED_INT, px);
    return Array.from(px.subarray(0, count * 4));
  });
  const err = gl.getError();
  if (err !== gl.NO_ERROR) throw new Error(`WebGL error 0x${err.toString(16)}`);
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  return { out, renderer: info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER) };
}

const f32 = new Float32Array(1);
const u32 = new Uint32Array(f32.buffer);
const bitsToFloat = (b) => ((u32[0] = b), f32[0]);

function decode(out, i) {
  const [hitPlane, normalPlane, pointPlane] = out;
  const h = hitPlane.slice(i * 4, i * 4 + 4);
  return {
    t: bitsToFloat(h[0]),
    reasonCode: h[1],
    hit: h[2] === 1,
    frontFace: h[3] === 1,
    normal: [0, 1, 2].map((k) => bitsToFloat(normalPlane[i * 4 + k])),
    point: [0, 1, 2].map((k) => bitsToFloat(pointPlane[i * 4 + k])),
  };
}

/** Why `got` does not match `exp` (null when it does); frontFace is skipped when `anyFace`. */
function mismatch(got, exp, tol, reasons, anyFace = false) {
  const reason = reasons[got.reasonCode] ?? `code ${got.reasonCode}`;
  if (reason !== exp.reason) return `reason ${reason}, expected ${exp.reason}`;
  if (got.hit !== (exp.reason === 'hit')) return `hit flag ${got.hit} disagrees with reason ${reason}`;
  if (!got.hit) return null;
  const t = num(exp.t, 't');
  if (!(Math.abs(got.t - t) <= num(tol.t, 'tol.t'))) return `t ${got.t}, expected ${t} ± ${tol.t}`;
  const p = vec(exp.point, 'point');
  const n = vec(exp.normal, 'normal');
  for (let k = 0; k < 3; k++) {
    if (!(Math.abs(got.point[k] - p[k]) <= num(tol.point, 'tol.point')))
      return `point[${k}] ${got.point[k]}, expected ${p[k]} ± ${tol.point}`;
    if (!(Math.abs(got.normal[k] - n[k]) <= num(tol.normal, 'tol.normal')))
      return `normal[${k}] ${got.normal[k]}, expected ${n[k]} ± ${tol.normal}`;
  }
  if (!anyFace && got.frontFace !== exp.frontFace) return `frontFace ${got.frontFace}, expected ${exp.frontFace}`;
  return null;
}

/**
 * null when the case passes, else why not. Beside expected32, vectors/README.md allows:
 * alternative32 for `either-acceptable-32` and `f32-unsafe` (there it is invalid-input), any
 * valid answer for `any-acceptable-32` (parallel, behind, beyond, or a hit with a finite t),
 * and either frontFace for `front-face-either-32`. Returns which rule passed it, too.
 */
function judge(c, got, reasons) {
  const flags = c.flags ?? [];
  const anyFace = flags.includes('front-face-either-32');
  const first = mismatch(got, c.expected32, c.tolerance32, reasons, anyFace);
  if (first === null) return { why: null, rule: 'expected32' };
  if ((flags.includes('either-acceptable-32') || flags.includes('f32-unsafe')) && c.alternative32) {
    if (mismatch(got, c.alternative32, c.tolerance32, reasons, anyFace) === null) {
      return { why: null, rule: 'alternative32' };
    }
  }
  if (flags.includes('any-acceptable-32')) {
    const reason = reasons[got.reasonCode];
    const ok =
      ['parallel', 'behind', 'beyond'].includes(reason) ||
      (reason === 'hit' && got.hit && Number.isFinite(got.t));
    if (ok) return { why: null, rule: 'any-acceptable-32' };
  }
  return { why: first, rule: null };
}

async function main() {
  const lib = readFileSync(glslPath, 'utf8');
  const doc = JSON.parse(readFileSync(vectorsPath, 'utf8'));
  if (doc.format !== 'rayhit-vectors') throw new Error(`${vectorsPath}: not a rayhit-vectors file`);
  const reasons = doc.reasons;
  const expectedOrder = ['hit', 'parallel', 'in-plane', 'no-real-roots', 'behind', 'beyond', 'invalid-input'];
  if (JSON.stringify(reasons) !== JSON.stringify(expectedOrder)) throw new Error(`reason order differs from the shader's: ${reasons}`);
  const cases = doc.cases;
  const jobs = [];
  for (const c of cases) jobs.push({ c, kernel: KERNEL[c.primitive], textbook: false });
  for (const c of cases) if (c.primitive === 'sphere') jobs.push({ c, kernel: KERNEL.textbook, textbook: true });
  const data = jobs.flatMap((j) => pack(j.c, j.kernel));
  const f = new Float32Array(data.length);
  data.forEach((x, i) => (f[i] = x));
  const bits = new Uint32Array(f.buffer);
  // The kernel id sits in slot 3 as an integer, not as float bits.
  jobs.forEach((j, i) => (bits[i * 16 + 3] = j.kernel));

  const browser = await launchChromium();
  let result;
  try {
    const page = await browser.newPage();
    await page.setContent('<!doctype html><link rel="icon" href="data:,"><title>rayhit glsl</title>');
    result = await page.evaluate(runInPage, {
      fragment: FRAGMENT(lib),
      data: Array.from(bits),
      count: jobs.length,
      perRow: CASES_PER_ROW,
      texelsPerCase: TEXELS_PER_CASE,
    });
  } finally {
    await browser.close();
  }

  let passed = 0;
  let failed = 0;
  const byRule = { expected32: 0, alternative32: 0, 'any-acceptable-32': 0 };
  let textbookFailed = 0;
  let textbookFarFailed = 0;
  let farCases = 0;
  jobs.forEach((j, i) => {
    const got = decode(result.out, i);
    const { why, rule } = judge(j.c, got, reasons);
    if (j.textbook) {
      const far = (j.c.flags ?? []).includes('far');
      if (far) farCases++;
      if (why !== null) {
        textbookFailed++;
        if (far) textbookFarFailed++;
        if (verbose) console.log(`  textbook ${j.c.id}: ${why}`);
      }
      return;
    }
    if (why === null) {
      passed++;
      byRule[rule]++;
    } else {
      failed++;
      console.log(`FAIL ${j.c.id}: ${why}`);
    }
  });
  const sphereCases = cases.filter((c) => c.primitive === 'sphere').length;
  console.log(`renderer: ${result.renderer} · vectors: ${vectorsPath}`);
  console.log(
    `GLSL rtg/plane kernels: ${cases.length} cases run; passed by expected32 ${byRule.expected32}, ` +
      `by alternative32 ${byRule.alternative32}, by any-acceptable-32 ${byRule['any-acceptable-32']}`,
  );
  console.log(`GLSL textbook variant (wrong only where far, by design): ${textbookFailed} of ${sphereCases} sphere cases wrong, ${textbookFarFailed} of ${farCases} far-sphere cases`);
  const textbookNearFailed = textbookFailed - textbookFarFailed;
  if (textbookNearFailed > 0) {
    console.log(
      `FAIL textbook range rule: ${textbookNearFailed} sphere cases that are not far failed ` +
        '(the variant must differ from the kernel only in its discriminant; VERBOSE=1 lists them)',
    );
    failed++;
  }
  if (farCases > 0 && textbookFarFailed === 0) {
    console.log('FAIL harness: the textbook variant passed every far-sphere case, so these tests cannot tell a wrong kernel');
    failed++;
  }
  console.log(`vectors: ${passed} passed, ${failed} failed`);
  process.exitCode = failed === 0 ? 0 : 1;
}

await main();
