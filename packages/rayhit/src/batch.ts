import { solvePlane } from './kernel/plane.js';
import { newPlaneSolution, newSphereSolution } from './kernel/solution.js';
import { solveSphere } from './kernel/sphere.js';
import { REASON_CODE, type Plane, type Range, type Sphere } from './types.js';

/** Many rays as a structure of arrays (all six the same length, Float64Array or Float32Array). */
export interface RayBatch {
  readonly ox: Float64Array | Float32Array;
  readonly oy: Float64Array | Float32Array;
  readonly oz: Float64Array | Float32Array;
  readonly dx: Float64Array | Float32Array;
  readonly dy: Float64Array | Float32Array;
  readonly dz: Float64Array | Float32Array;
}

/**
 * Where the batch writes: t per ray (NaN on a miss), the reason code per ray (REASON_CODE,
 * 0 = hit), and optionally the unit normal per ray (NaN on a miss).
 */
export interface BatchOutput {
  readonly t: Float64Array | Float32Array;
  readonly reason: Uint8Array;
  readonly nx?: Float64Array | Float32Array;
  readonly ny?: Float64Array | Float32Array;
  readonly nz?: Float64Array | Float32Array;
}

function checkBatch(rays: RayBatch, out: BatchOutput, start: number, end: number): void {
  const n = rays.ox.length;
  for (const key of ['oy', 'oz', 'dx', 'dy', 'dz'] as const) {
    if (rays[key].length !== n)
      throw new RangeError(`rayhit: rays.${key} has length ${rays[key].length}, expected ${n}`);
  }
  if (!Number.isInteger(start) || !Number.isInteger(end) || start < 0 || end > n || start > end) {
    throw new RangeError(`rayhit: batch range [${start}, ${end}) is not inside [0, ${n})`);
  }
  for (const key of ['t', 'reason', 'nx', 'ny', 'nz'] as const) {
    const a = out[key];
    if (a !== undefined && a.length < end)
      throw new RangeError(`rayhit: out.${key} has length ${a.length}, needs ${end}`);
  }
}

/**
 * Intersects rays[start…end) with one sphere: the same kernel as intersectRaySphere, computed
 * in float64 whatever the storage type. No allocation per ray. Returns the number of hits.
 * Throws a RangeError only for mismatched array lengths; bad numbers give reason 6.
 */
export function intersectSphereBatch(
  rays: RayBatch,
  sphere: Sphere,
  range: Range | undefined,
  out: BatchOutput,
  start = 0,
  end = rays.ox.length,
): number {
  checkBatch(rays, out, start, end);
  const { ox, oy, oz, dx, dy, dz } = rays;
  const { t, reason, nx, ny, nz } = out;
  // Locals, not property loads: the kernel's stores into the solution inside the loop would
  // otherwise make the optimiser reload the sphere's fields for every ray.
  const { x: cx, y: cy, z: cz } = sphere.center;
  const r = sphere.radius;
  const tMin = range?.tMin ?? 0;
  const tMax = range?.tMax ?? Infinity;
  const s = newSphereSolution();
  let hits = 0;
  for (let i = start; i < end; i++) {
    solveSphere(
      ox[i] as number,
      oy[i] as number,
      oz[i] as number,
      dx[i] as number,
      dy[i] as number,
      dz[i] as number,
      cx,
      cy,
      cz,
      r,
      tMin,
      tMax,
      s,
    );
    t[i] = s.t;
    reason[i] = s.code;
    if (nx) nx[i] = s.nx;
    if (ny) ny[i] = s.ny;
    if (nz) nz[i] = s.nz;
    if (s.code === REASON_CODE.hit) hits++;
  }
  return hits;
}

/** Intersects rays[start…end) with one plane; see intersectSphereBatch. */
export function intersectPlaneBatch(
  rays: RayBatch,
  plane: Plane,
  range: Range | undefined,
  out: BatchOutput,
  start = 0,
  end = rays.ox.length,
): number {
  checkBatch(rays, out, start, end);
  const { ox, oy, oz, dx, dy, dz } = rays;
  const { t, reason, nx, ny, nz } = out;
  const { x: px, y: py, z: pz } = plane.point; // locals: see intersectSphereBatch
  const { x: nx0, y: ny0, z: nz0 } = plane.normal;
  const tMin = range?.tMin ?? 0;
  const tMax = range?.tMax ?? Infinity;
  const s = newPlaneSolution();
  let hits = 0;
  for (let i = start; i < end; i++) {
    solvePlane(
      ox[i] as number,
      oy[i] as number,
      oz[i] as number,
      dx[i] as number,
      dy[i] as number,
      dz[i] as number,
      px,
      py,
      pz,
      nx0,
      ny0,
      nz0,
      tMin,
      tMax,
      s,
    );
    t[i] = s.t;
    reason[i] = s.code;
    // The plane kernel reports the plane's normal for every outcome; a batch miss has none.
    const hit = s.code === REASON_CODE.hit;
    if (nx) nx[i] = hit ? s.nx : NaN;
    if (ny) ny[i] = hit ? s.ny : NaN;
    if (nz) nz[i] = hit ? s.nz : NaN;
    if (hit) hits++;
  }
  return hits;
}
