// The CPU path: the same picture as the shader, traced with the library — primary rays through
// its batch kernels (intersectSphereBatch / intersectPlaneBatch), shadow rays through the same
// kernels one at a time (each shadow ray has its own tMin, which a batch's single range cannot
// carry). Pure: runs in a Web Worker (worker.ts) and in tests alike.
import {
  intersectPlaneBatch,
  intersectSphereBatch,
  planeKernel,
  REASON_CODE,
  sphereKernel,
  type BatchOutput,
  type RayBatch,
} from 'rayhit';
import type { Frame } from './frame';
import {
  AMBIENT,
  PRIM_NONE,
  PRIM_PLANE,
  PRIM_SPHERE,
  SPHERE_ALBEDO,
  planeAlbedoInto,
  skyInto,
  spawnTMin,
} from './shading';

/** Rows [y0, y1) of the image (GL order, row 0 at the bottom), every pixel filled. */
export interface Band {
  readonly y0: number;
  readonly y1: number;
  readonly step: number;
  /** RGBA8 per pixel, GL row order within the band. */
  readonly rgba: Uint8ClampedArray;
  readonly t: Float32Array;
  readonly prim: Uint8Array;
  readonly shadowed: Uint8Array;
}

const HIT = REASON_CODE.hit;

function batch(n: number): RayBatch & {
  ox: Float64Array;
  oy: Float64Array;
  oz: Float64Array;
  dx: Float64Array;
  dy: Float64Array;
  dz: Float64Array;
} {
  return {
    ox: new Float64Array(n),
    oy: new Float64Array(n),
    oz: new Float64Array(n),
    dx: new Float64Array(n),
    dy: new Float64Array(n),
    dz: new Float64Array(n),
  };
}

function output(n: number): Required<BatchOutput> & {
  t: Float64Array;
  nx: Float64Array;
  ny: Float64Array;
  nz: Float64Array;
} {
  return {
    t: new Float64Array(n),
    reason: new Uint8Array(n),
    nx: new Float64Array(n),
    ny: new Float64Array(n),
    nz: new Float64Array(n),
  };
}

/** M⁻¹ applied to rays i…: origins as points, directions as vectors (no renormalisation). */
function toObject(m: readonly number[], from: RayBatch, to: ReturnType<typeof batch>): void {
  const g = (k: number): number => m[k] as number;
  for (let i = 0; i < from.ox.length; i++) {
    const ox = from.ox[i] as number;
    const oy = from.oy[i] as number;
    const oz = from.oz[i] as number;
    const dx = from.dx[i] as number;
    const dy = from.dy[i] as number;
    const dz = from.dz[i] as number;
    to.ox[i] = g(0) * ox + g(4) * oy + g(8) * oz + g(12);
    to.oy[i] = g(1) * ox + g(5) * oy + g(9) * oz + g(13);
    to.oz[i] = g(2) * ox + g(6) * oy + g(10) * oz + g(14);
    to.dx[i] = g(0) * dx + g(4) * dy + g(8) * dz;
    to.dy[i] = g(1) * dx + g(5) * dy + g(9) * dz;
    to.dz[i] = g(2) * dx + g(6) * dy + g(10) * dz;
  }
}

/**
 * Whether the shadow ray from p towards the light hits anything in [tMin, +∞): the sphere (or
 * the ellipsoid, in object space) and the plane, through the library's kernels. `sphere` false
 * leaves the sphere out: p is outside the sphere's region (region.ts), where its shadow is not.
 */
function occluded(
  f: Frame,
  px: number,
  py: number,
  pz: number,
  tMin: number,
  sphere: boolean,
): boolean {
  const L = f.light;
  if (sphere && sphereOccludes(f, px, py, pz, tMin)) return true;
  // Where frame.ts proved that no shadow ray can find the plane, the shader skips it too.
  if (!f.plane || !f.shadowPlane) return false;
  const { point: q, normal: n } = f.plane;
  return (
    planeKernel(px, py, pz, L.x, L.y, L.z, q.x, q.y, q.z, n.x, n.y, n.z, tMin, Infinity).code ===
    HIT
  );
}

/** Whether the shadow ray from p hits the sphere (or the ellipsoid, in object space). */
function sphereOccludes(f: Frame, px: number, py: number, pz: number, tMin: number): boolean {
  const L = f.light;
  if (f.shape === 1) {
    const m = f.worldToObject;
    const g = (k: number): number => m[k] as number;
    return (
      sphereKernel(
        g(0) * px + g(4) * py + g(8) * pz + g(12),
        g(1) * px + g(5) * py + g(9) * pz + g(13),
        g(2) * px + g(6) * py + g(10) * pz + g(14),
        g(0) * L.x + g(4) * L.y + g(8) * L.z,
        g(1) * L.x + g(5) * L.y + g(9) * L.z,
        g(2) * L.x + g(6) * L.y + g(10) * L.z,
        0,
        0,
        0,
        1,
        tMin,
        Infinity,
      ).code === HIT
    );
  }
  const c = f.center;
  return (
    sphereKernel(px, py, pz, L.x, L.y, L.z, c.x, c.y, c.z, f.radius, tMin, Infinity).code === HIT
  );
}

/**
 * Traces rows [y0, y1) with one sample per step × step block (its lower-left pixel), the block
 * filled with that sample: step 8 is the coarse first pass, step 1 the full image.
 */
/**
 * Working arrays a caller may keep between bands (a worker keeps one), so that a frame does
 * not allocate its ray and hit arrays anew for every band; they grow to the largest band.
 */
export class BandScratch {
  #n = 0;
  #rays = batch(0);
  #obj = batch(0);
  #sph = output(0);
  #pla = output(0);

  /** Arrays of at least n entries (views of exactly n). */
  get(n: number): {
    rays: ReturnType<typeof batch>;
    obj: ReturnType<typeof batch>;
    sph: ReturnType<typeof output>;
    pla: ReturnType<typeof output>;
  } {
    if (n > this.#n) {
      this.#n = n;
      this.#rays = batch(n);
      this.#obj = batch(n);
      this.#sph = output(n);
      this.#pla = output(n);
    }
    const cut = <T extends Float64Array | Uint8Array>(a: T): T => a.subarray(0, n) as T;
    const b = (x: ReturnType<typeof batch>): ReturnType<typeof batch> => ({
      ox: cut(x.ox),
      oy: cut(x.oy),
      oz: cut(x.oz),
      dx: cut(x.dx),
      dy: cut(x.dy),
      dz: cut(x.dz),
    });
    const o = (x: ReturnType<typeof output>): ReturnType<typeof output> => ({
      t: cut(x.t),
      reason: cut(x.reason),
      nx: cut(x.nx),
      ny: cut(x.ny),
      nz: cut(x.nz),
    });
    return { rays: b(this.#rays), obj: b(this.#obj), sph: o(this.#sph), pla: o(this.#pla) };
  }
}

export function renderBand(
  f: Frame,
  y0: number,
  y1: number,
  step: number,
  scratch: BandScratch = new BandScratch(),
): Band {
  const { width } = f.basis;
  if (!(Number.isInteger(step) && step >= 1))
    throw new RangeError(`renderBand: step ${step} must be an integer ≥ 1`);
  if (!(
    Number.isInteger(y0) &&
    Number.isInteger(y1) &&
    0 <= y0 &&
    y0 <= y1 &&
    y1 <= f.basis.height
  )) {
    throw new RangeError(`renderBand: rows [${y0}, ${y1}) are not inside the image`);
  }
  const cols = Math.ceil(width / step);
  const rows = Math.ceil((y1 - y0) / step);
  const n = cols * rows;
  const { eye, base, dx: ex, dy: ey } = f.basis;
  const work = scratch.get(n);
  const rays = work.rays;
  for (let j = 0; j < rows; j++) {
    const y = y0 + j * step + 0.5;
    for (let i = 0; i < cols; i++) {
      const x = i * step + 0.5;
      const k = j * cols + i;
      rays.ox[k] = eye.x;
      rays.oy[k] = eye.y;
      rays.oz[k] = eye.z;
      // The same expression as camera.ts pixelRay and the shader: base + x·dx + y·dy.
      rays.dx[k] = base.x + x * ex.x + y * ey.x;
      rays.dy[k] = base.y + x * ex.y + y * ey.y;
      rays.dz[k] = base.z + x * ex.z + y * ey.z;
    }
  }
  const range = { tMin: 0, tMax: Infinity };
  const sph = work.sph;
  if (f.shape === 1) {
    const obj = work.obj;
    toObject(f.worldToObject, rays, obj);
    intersectSphereBatch(obj, { center: { x: 0, y: 0, z: 0 }, radius: 1 }, range, sph);
    // Object-space normals back to world space with (M⁻¹)ᵀ, normalised.
    const m = f.worldToObject;
    const g = (k: number): number => m[k] as number;
    for (let k = 0; k < n; k++) {
      if (sph.reason[k] !== HIT) continue;
      const ax = sph.nx[k] as number;
      const ay = sph.ny[k] as number;
      const az = sph.nz[k] as number;
      const wx = g(0) * ax + g(1) * ay + g(2) * az;
      const wy = g(4) * ax + g(5) * ay + g(6) * az;
      const wz = g(8) * ax + g(9) * ay + g(10) * az;
      const len = Math.sqrt(wx * wx + wy * wy + wz * wz);
      sph.nx[k] = wx / len;
      sph.ny[k] = wy / len;
      sph.nz[k] = wz / len;
    }
  } else {
    intersectSphereBatch(rays, { center: f.center, radius: f.radius }, range, sph);
  }
  const pla = work.pla;
  if (f.plane) intersectPlaneBatch(rays, f.plane, range, pla);
  else pla.reason.fill(REASON_CODE.parallel);

  const bandRows = y1 - y0;
  const rgba = new Uint8ClampedArray(width * bandRows * 4);
  const tOut = new Float32Array(width * bandRows);
  const primOut = new Uint8Array(width * bandRows);
  const shadowOut = new Uint8Array(width * bandRows);
  const L = f.light;
  // Math.hypot is several times slower than sqrt in V8; these values are far from overflow.
  const pixelSize = Math.hypot(ex.x, ex.y, ex.z);
  const eyeLen = Math.hypot(eye.x, eye.y, eye.z);
  const rgb = new Float64Array(3); // this band's colour scratch

  for (let j = 0; j < rows; j++) {
    for (let i = 0; i < cols; i++) {
      const k = j * cols + i;
      const dx = rays.dx[k] as number;
      const dy = rays.dy[k] as number;
      const dz = rays.dz[k] as number;
      const sHit = sph.reason[k] === HIT;
      const pHit = pla.reason[k] === HIT;
      let prim = PRIM_NONE;
      let t = 0;
      let shadowed = false;
      if (sHit && (!pHit || (sph.t[k] as number) <= (pla.t[k] as number))) prim = PRIM_SPHERE;
      else if (pHit) prim = PRIM_PLANE;
      if (prim === PRIM_NONE) {
        skyInto(rgb, dx, dy, dz);
      } else {
        const hit = prim === PRIM_SPHERE ? sph : pla;
        t = hit.t[k] as number;
        let nx = hit.nx[k] as number;
        let ny = hit.ny[k] as number;
        let nz = hit.nz[k] as number;
        // Shade the side the camera sees (frontFace = d·n < 0).
        if (dx * nx + dy * ny + dz * nz >= 0) {
          nx = -nx;
          ny = -ny;
          nz = -nz;
        }
        const px = eye.x + t * dx;
        const py = eye.y + t * dy;
        const pz = eye.z + t * dz;
        const nDotL = nx * L.x + ny * L.y + nz * L.z;
        const lit = nDotL > 0;
        if (lit && f.shadows) {
          const s =
            eyeLen +
            Math.sqrt(px * px + py * py + pz * pz) +
            (prim === PRIM_SPHERE ? f.sphereScale : f.planeScale);
          const tMin = f.naiveShadow ? 0 : spawnTMin(s, nDotL);
          const col = i * step;
          const row = y0 + j * step;
          const r = f.sphereRegion;
          const inRegion = col >= r.x0 && col < r.x1 && row >= r.y0 && row < r.y1;
          shadowed = occluded(f, px, py, pz, tMin, inRegion);
        }
        const cosView =
          Math.abs(nx * dx + ny * dy + nz * dz) / Math.sqrt(dx * dx + dy * dy + dz * dz);
        if (prim === PRIM_SPHERE) rgb.set(SPHERE_ALBEDO);
        else planeAlbedoInto(rgb, px, py, pz, t * pixelSize, cosView);
        const kd = AMBIENT + (1 - AMBIENT) * (lit && !shadowed ? nDotL : 0);
        rgb[0] = (rgb[0] as number) * kd;
        rgb[1] = (rgb[1] as number) * kd;
        rgb[2] = (rgb[2] as number) * kd;
      }
      const r = (rgb[0] as number) * 255;
      const g = (rgb[1] as number) * 255;
      const b = (rgb[2] as number) * 255;
      // Fill the block this sample stands for.
      const bx1 = Math.min(width, i * step + step);
      const by1 = Math.min(bandRows, j * step + step);
      for (let yy = j * step; yy < by1; yy++) {
        for (let xx = i * step; xx < bx1; xx++) {
          const o = yy * width + xx;
          tOut[o] = t;
          primOut[o] = prim;
          shadowOut[o] = shadowed ? 1 : 0;
          rgba[o * 4] = r;
          rgba[o * 4 + 1] = g;
          rgba[o * 4 + 2] = b;
          rgba[o * 4 + 3] = 255;
        }
      }
    }
  }
  return { y0, y1, step, rgba, t: tOut, prim: primOut, shadowed: shadowOut };
}
