import { planeKernel, planeNormal } from './kernel/plane.js';
import { sphereKernel } from './kernel/sphere.js';
import type { Plane, Range, Sphere } from './types.js';
import { isVec3Like } from './vec3.js';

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
  // The sphere's numbers once per batch, as doubles read from a Float64Array: optimised code
  // keeps those in registers, where an object's fields (small integer or boxed number) would be
  // type-checked and converted again for every ray. Anything not a number: all NaN, reason 6.
  const c = sphere?.center;
  const r0 = sphere?.radius;
  const tMin0 = range?.tMin ?? 0;
  const tMax0 = range?.tMax ?? Infinity;
  const ok =
    isVec3Like(c) &&
    typeof r0 === 'number' &&
    typeof tMin0 === 'number' &&
    typeof tMax0 === 'number';
  const k = ok ? Float64Array.of(c.x, c.y, c.z, r0, tMin0, tMax0) : new Float64Array(6).fill(NaN);
  const cx = k[0] as number;
  const cy = k[1] as number;
  const cz = k[2] as number;
  const r = k[3] as number;
  const tMin = k[4] as number;
  const tMax = k[5] as number;
  let hits = 0;
  // Each ray's answer is a fresh object that the optimiser replaces by registers once the
  // kernel is inlined: nothing is allocated per ray. Without normal arrays, no divisions.
  if (nx === undefined && ny === undefined && nz === undefined) {
    for (let i = start; i < end; i++) {
      const s = sphereKernel(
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
      );
      const code = s.code;
      const ti = s.t;
      t[i] = ti;
      reason[i] = code;
      if (code === 0) hits++;
    }
    return hits;
  }
  for (let i = start; i < end; i++) {
    const s = sphereKernel(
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
    );
    const code = s.code;
    t[i] = s.t;
    reason[i] = code;
    if (nx) nx[i] = s.vx / s.len;
    if (ny) ny[i] = s.vy / s.len;
    if (nz) nz[i] = s.vz / s.len;
    if (code === 0) hits++;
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
  const p = plane?.point;
  const n = plane?.normal;
  const tMin0 = range?.tMin ?? 0;
  const tMax0 = range?.tMax ?? Infinity;
  // Doubles read from a Float64Array: see intersectSphereBatch.
  const ok =
    isVec3Like(p) && isVec3Like(n) && typeof tMin0 === 'number' && typeof tMax0 === 'number';
  const k = ok
    ? Float64Array.of(p.x, p.y, p.z, n.x, n.y, n.z, tMin0, tMax0)
    : new Float64Array(8).fill(NaN);
  const px = k[0] as number;
  const py = k[1] as number;
  const pz = k[2] as number;
  const qx = k[3] as number;
  const qy = k[4] as number;
  const qz = k[5] as number;
  const tMin = k[6] as number;
  const tMax = k[7] as number;
  let hits = 0;
  if (nx === undefined && ny === undefined && nz === undefined) {
    for (let i = start; i < end; i++) {
      const s = planeKernel(
        ox[i] as number,
        oy[i] as number,
        oz[i] as number,
        dx[i] as number,
        dy[i] as number,
        dz[i] as number,
        px,
        py,
        pz,
        qx,
        qy,
        qz,
        tMin,
        tMax,
      );
      const code = s.code;
      t[i] = s.t;
      reason[i] = code;
      if (code === 0) hits++;
    }
    return hits;
  }
  // The unit normal is the plane's, the same for every hit: computed once. A miss has none.
  const unit = planeNormal(qx, qy, qz);
  for (let i = start; i < end; i++) {
    const s = planeKernel(
      ox[i] as number,
      oy[i] as number,
      oz[i] as number,
      dx[i] as number,
      dy[i] as number,
      dz[i] as number,
      px,
      py,
      pz,
      qx,
      qy,
      qz,
      tMin,
      tMax,
    );
    const code = s.code;
    t[i] = s.t;
    reason[i] = code;
    const hit = code === 0;
    if (nx) nx[i] = hit ? unit.x : NaN;
    if (ny) ny[i] = hit ? unit.y : NaN;
    if (nz) nz[i] = hit ? unit.z : NaN;
    if (hit) hits++;
  }
  return hits;
}
