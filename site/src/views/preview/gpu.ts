// The WebGL2 path: one full-screen pass per image, drawn on demand. The colour program draws to
// the canvas; the data program (same tracer, integer output) fills an RGBA32UI target that is
// read back for the precision counts and the tests.
import type { Frame } from './frame';
import { complementOf, type PixelRect } from './region';
import { fragmentSource, programKeyString, vertexSource, type ProgramKey } from './shader';

/** Per pixel, GL row order (row 0 at the bottom): t (0 on a miss), primitive id, shadow flag. */
export interface DataImage {
  readonly width: number;
  readonly height: number;
  readonly t: Float32Array;
  readonly prim: Uint8Array;
  readonly shadowed: Uint8Array;
}

interface Program {
  readonly program: WebGLProgram;
  readonly uniforms: ReadonlyMap<string, WebGLUniformLocation>;
  /** The frame whose uniforms this program holds (uniforms are per program in GL). */
  frame: Frame | null;
}

const UNIFORMS = [
  'uEye',
  'uBase',
  'uDx',
  'uDy',
  'uCenter',
  'uRadius',
  'uWorldToObject',
  'uPlanePoint',
  'uPlaneNormal',
  'uLight',
  'uSphereScale',
  'uPlaneScale',
  'uEyeLength',
  'uPixelSize',
  'uRects',
] as const;

/** Rectangles per draw (uRects in shader.ts): the sphere's region, or the up to 4 around it. */
const MAX_RECTS = 4;

function keyOf(f: Frame, kind: 'colour' | 'data', sphere = true): ProgramKey {
  return {
    sphere,
    kind,
    shape: f.shape,
    variant: f.variant,
    plane: f.plane !== null,
    shadows: f.shadows,
    naiveShadow: f.naiveShadow,
    shadowPlane: f.shadowPlane,
  };
}

function compile(gl: WebGL2RenderingContext, type: number, source: string): WebGLShader {
  const shader = gl.createShader(type);
  if (!shader) throw new Error('WebGL2: createShader failed (context lost?)');
  gl.shaderSource(shader, source);
  gl.compileShader(shader);
  if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS) && !gl.isContextLost()) {
    throw new Error(`WebGL2: shader does not compile: ${gl.getShaderInfoLog(shader) ?? ''}`);
  }
  return shader;
}

function link(gl: WebGL2RenderingContext, k: ProgramKey): Program {
  const program = gl.createProgram();
  if (!program) throw new Error('WebGL2: createProgram failed (context lost?)');
  const vs = compile(gl, gl.VERTEX_SHADER, vertexSource(k));
  const fs = compile(gl, gl.FRAGMENT_SHADER, fragmentSource(k));
  gl.attachShader(program, vs);
  gl.attachShader(program, fs);
  gl.linkProgram(program);
  if (!gl.getProgramParameter(program, gl.LINK_STATUS) && !gl.isContextLost()) {
    throw new Error(`WebGL2: program does not link: ${gl.getProgramInfoLog(program) ?? ''}`);
  }
  gl.deleteShader(vs);
  gl.deleteShader(fs);
  const uniforms = new Map<string, WebGLUniformLocation>();
  for (const name of UNIFORMS) {
    const loc = gl.getUniformLocation(program, name);
    if (loc) uniforms.set(name, loc);
  }
  return { program, uniforms, frame: null };
}

/** Creates a WebGL2 context on the canvas, or null where WebGL2 is unavailable. */
export function createContext(canvas: HTMLCanvasElement): WebGL2RenderingContext | null {
  try {
    return canvas.getContext('webgl2', {
      antialias: false,
      depth: false,
      stencil: false,
      alpha: false,
      premultipliedAlpha: false,
      preserveDrawingBuffer: false,
      powerPreference: 'low-power',
    });
  } catch {
    return null;
  }
}

export class GpuRenderer {
  readonly gl: WebGL2RenderingContext;
  #programs = new Map<string, Program>();
  #vao: WebGLVertexArrayObject | null;
  /** GL state this renderer set last (it owns the context), so a redraw does not repeat it. */
  #used: Program | null = null;
  #viewport: Frame['basis'] | null = null;

  /**
   * Compiles the default program at once, so a driver that cannot compile the kernels is
   * found here (the constructor throws with its log) rather than at the first frame. Then
   * one pixel is drawn with it: a driver may build the pipeline only at the first draw
   * (SwiftShader compiles the shader to machine code there, a few hundred ms), and this way
   * that happens while the page loads, not when the preview first comes into view.
   */
  constructor(gl: WebGL2RenderingContext, first?: Frame) {
    this.gl = gl;
    this.#vao = gl.createVertexArray();
    gl.bindVertexArray(this.#vao);
    const k: ProgramKey = first
      ? keyOf(first, 'colour')
      : {
          kind: 'colour',
          shape: 0,
          variant: 0,
          plane: true,
          shadows: true,
          naiveShadow: false,
          shadowPlane: false,
          sphere: true,
        };
    // And the program for the pixels around the sphere, unless the first frame does not use it.
    const programs = [this.#program(k)];
    const r = first?.sphereRegion;
    const whole = first && r && r.x0 <= 0 && r.y0 <= 0 && r.x1 >= first.basis.width;
    if (!(whole && r.y1 >= first.basis.height))
      programs.push(this.#program({ ...k, sphere: false }));
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.viewport(0, 0, 1, 1);
    const clip = new Float32Array(4 * MAX_RECTS);
    clip.set([-1, -1, 1, 1]);
    for (const p of programs) {
      gl.useProgram(p.program);
      gl.uniform4fv(p.uniforms.get('uRects') ?? null, clip);
      gl.drawArrays(gl.TRIANGLES, 0, 6);
    }
    this.#used = programs[programs.length - 1] ?? null;
    gl.flush();
  }

  /** Milliseconds the page waited for programs to compile and link, in total. */
  compileMs = 0;

  /** The program for a set of options, compiled on first use and kept. */
  #program(k: ProgramKey): Program {
    const key = programKeyString(k);
    let p = this.#programs.get(key);
    if (!p) {
      const t0 = performance.now();
      p = link(this.gl, k);
      this.compileMs += performance.now() - t0;
      this.#programs.set(key, p);
    }
    return p;
  }

  #setUniforms(p: Program, f: Frame, rects: readonly PixelRect[]): void {
    // A frame is immutable and rebuilt on every change, so the same object means the same
    // values (and the same rectangles for this program): a redraw uploads nothing.
    if (p.frame === f) return;
    p.frame = f;
    const gl = this.gl;
    // Pixel edges to clip space; both programs get the same numbers for a shared edge, so
    // every pixel centre is covered exactly once.
    const { width: w, height: h } = f.basis;
    const clip = new Float32Array(4 * MAX_RECTS);
    rects.forEach((r, i) =>
      clip.set(
        [(2 * r.x0) / w - 1, (2 * r.y0) / h - 1, (2 * r.x1) / w - 1, (2 * r.y1) / h - 1],
        4 * i,
      ),
    );
    gl.uniform4fv(p.uniforms.get('uRects') ?? null, clip);
    const u = (name: (typeof UNIFORMS)[number]): WebGLUniformLocation | null =>
      p.uniforms.get(name) ?? null;
    const b = f.basis;
    gl.uniform3f(u('uEye'), b.eye.x, b.eye.y, b.eye.z);
    gl.uniform3f(u('uBase'), b.base.x, b.base.y, b.base.z);
    gl.uniform3f(u('uDx'), b.dx.x, b.dx.y, b.dx.z);
    gl.uniform3f(u('uDy'), b.dy.x, b.dy.y, b.dy.z);
    gl.uniform3f(u('uCenter'), f.center.x, f.center.y, f.center.z);
    gl.uniform1f(u('uRadius'), f.radius);
    gl.uniformMatrix4fv(u('uWorldToObject'), false, new Float32Array(f.worldToObject));
    const pl = f.plane ?? { point: { x: 0, y: 0, z: 0 }, normal: { x: 0, y: 1, z: 0 } };
    gl.uniform3f(u('uPlanePoint'), pl.point.x, pl.point.y, pl.point.z);
    gl.uniform3f(u('uPlaneNormal'), pl.normal.x, pl.normal.y, pl.normal.z);
    gl.uniform3f(u('uLight'), f.light.x, f.light.y, f.light.z);
    gl.uniform1f(u('uSphereScale'), f.sphereScale);
    gl.uniform1f(u('uPlaneScale'), f.planeScale);
    gl.uniform1f(u('uEyeLength'), f.eyeLength);
    gl.uniform1f(u('uPixelSize'), f.pixelSize);
  }

  /** Draws every pixel of the frame once: its sphere region with the full program, the rest
   * with the sphere-free one (compiled only when some pixels are outside the region). */
  #draw(kind: 'colour' | 'data', f: Frame): void {
    const gl = this.gl;
    if (this.#viewport !== f.basis) {
      gl.viewport(0, 0, f.basis.width, f.basis.height);
      this.#viewport = f.basis;
    }
    const r = f.sphereRegion;
    if (r.x0 < r.x1 && r.y0 < r.y1) this.#drawRects(this.#program(keyOf(f, kind)), f, [r]);
    const rest = complementOf(r, f.basis.width, f.basis.height);
    if (rest.length) this.#drawRects(this.#program(keyOf(f, kind, false)), f, rest);
  }

  #drawRects(p: Program, f: Frame, rects: readonly PixelRect[]): void {
    const gl = this.gl;
    if (this.#used !== p) {
      gl.useProgram(p.program);
      this.#used = p;
    }
    this.#setUniforms(p, f, rects);
    gl.drawArrays(gl.TRIANGLES, 0, 6 * rects.length);
  }

  /**
   * Resolves with performance.now() once the GPU has finished everything submitted so far (a
   * fence, polled without blocking the page): when an image really exists, not when its draw
   * call was queued.
   */
  whenFinished(): Promise<number> {
    const gl = this.gl;
    const sync = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
    gl.flush();
    return new Promise((resolve) => {
      const poll = (): void => {
        const status = sync ? gl.clientWaitSync(sync, 0, 0) : gl.WAIT_FAILED;
        if (status === gl.TIMEOUT_EXPIRED && !gl.isContextLost()) {
          setTimeout(poll, 1);
          return;
        }
        if (sync) gl.deleteSync(sync);
        resolve(performance.now());
      };
      poll();
    });
  }

  /** Draws the shaded image into the canvas's drawing buffer (sized by the caller). */
  render(f: Frame): void {
    this.gl.bindFramebuffer(this.gl.FRAMEBUFFER, null);
    this.#draw('colour', f);
  }

  /** Renders the shaded image and reads it back at once (RGBA8, GL row order). */
  readColour(f: Frame): Uint8Array {
    this.render(f);
    const gl = this.gl;
    const px = new Uint8Array(f.basis.width * f.basis.height * 4);
    gl.readPixels(0, 0, f.basis.width, f.basis.height, gl.RGBA, gl.UNSIGNED_BYTE, px);
    return px;
  }

  /** Renders the data image (t, primitive, shadow) off screen and reads it back, bit exact. */
  readData(f: Frame): DataImage {
    const gl = this.gl;
    const { width, height } = f.basis;
    const tex = gl.createTexture();
    const fb = gl.createFramebuffer();
    try {
      gl.bindTexture(gl.TEXTURE_2D, tex);
      gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32UI, width, height);
      gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 0);
      if (gl.checkFramebufferStatus(gl.FRAMEBUFFER) !== gl.FRAMEBUFFER_COMPLETE) {
        throw new Error('WebGL2: the RGBA32UI data target is incomplete');
      }
      this.#draw('data', f);
      const raw = new Uint32Array(width * height * 4);
      gl.readPixels(0, 0, width, height, gl.RGBA_INTEGER, gl.UNSIGNED_INT, raw);
      const n = width * height;
      const tBits = new Uint32Array(n);
      const prim = new Uint8Array(n);
      const shadowed = new Uint8Array(n);
      for (let i = 0; i < n; i++) {
        tBits[i] = raw[i * 4] as number;
        prim[i] = raw[i * 4 + 1] as number;
        shadowed[i] = raw[i * 4 + 2] as number;
      }
      return { width, height, t: new Float32Array(tBits.buffer), prim, shadowed };
    } finally {
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      gl.deleteFramebuffer(fb);
      gl.deleteTexture(tex);
    }
  }

  dispose(): void {
    const gl = this.gl;
    if (gl.isContextLost()) return;
    for (const p of this.#programs.values()) gl.deleteProgram(p.program);
    this.#programs.clear();
    gl.deleteVertexArray(this.#vao);
  }
}
