import { f32, f64, pow2Inverse, scaleLimit, type Round } from './numeric.js';
import { miss } from './miss.js';
import { REASON_CODE, type Intersection, type Plane, type Range, type Ray } from './types.js';

const HIT = REASON_CODE.hit;
const PARALLEL = REASON_CODE.parallel;
const IN_PLANE = REASON_CODE['in-plane'];
const BEHIND = REASON_CODE.behind;
const BEYOND = REASON_CODE.beyond;
const INVALID = REASON_CODE['invalid-input'];

/**
 * What the plane kernel found, in a plain object the caller owns. `denom` and `numer` are in
 * the kernel's units: the normal was multiplied by the power of two `sN` (t does not change).
 */
export interface PlaneSolution {
  code: number; // REASON_CODE
  t: number; // the hit's t (NaN on a miss)
  nx: number; // unit normal of the plane
  ny: number;
  nz: number;
  denom: number; // n·D
  numer: number; // n·(P₀ − O)
  sN: number;
}

export function newPlaneSolution(): PlaneSolution {
  return { code: INVALID, t: NaN, nx: NaN, ny: NaN, nz: NaN, denom: NaN, numer: NaN, sN: 1 };
}

/**
 * The ray–plane kernel: t = n·(P₀ − O) / (n·D), every other plane entry point calls this one.
 * D·n = 0 is tested exactly (an epsilon would depend on the scene's scale); a t that is not
 * finite (near-parallel overflow) is a miss, never a hit at infinity.
 */
export function solvePlane(
  fr: Round,
  ox: number,
  oy: number,
  oz: number,
  dx: number,
  dy: number,
  dz: number,
  px: number,
  py: number,
  pz: number,
  nx: number,
  ny: number,
  nz: number,
  tMin: number,
  tMax: number,
  out: PlaneSolution,
): void {
  out.t = out.nx = out.ny = out.nz = out.denom = out.numer = NaN;
  out.sN = 1;
  out.code = INVALID;
  if (
    !(
      Number.isFinite(ox) &&
      Number.isFinite(oy) &&
      Number.isFinite(oz) &&
      Number.isFinite(dx) &&
      Number.isFinite(dy) &&
      Number.isFinite(dz) &&
      Number.isFinite(px) &&
      Number.isFinite(py) &&
      Number.isFinite(pz) &&
      Number.isFinite(nx) &&
      Number.isFinite(ny) &&
      Number.isFinite(nz)
    ) ||
    (dx === 0 && dy === 0 && dz === 0) ||
    (nx === 0 && ny === 0 && nz === 0) ||
    !(tMin <= tMax)
  ) {
    return;
  }
  // t is unchanged when n is scaled; a power of two keeps n·n and n·D in range, exactly.
  const hi = scaleLimit(fr);
  const mN = Math.max(Math.abs(nx), Math.abs(ny), Math.abs(nz));
  if (mN > hi || mN < 1 / hi) {
    const sN = pow2Inverse(mN);
    nx *= sN;
    ny *= sN;
    nz *= sN;
    out.sN = sN;
  }
  const wx = fr(px - ox);
  const wy = fr(py - oy);
  const wz = fr(pz - oz);
  const denom = fr(fr(fr(nx * dx) + fr(ny * dy)) + fr(nz * dz));
  const numer = fr(fr(fr(nx * wx) + fr(ny * wy)) + fr(nz * wz));
  out.denom = denom;
  out.numer = numer;
  if (!(Number.isFinite(denom) && Number.isFinite(numer))) return; // beyond the float range
  const len = fr(Math.sqrt(fr(fr(fr(nx * nx) + fr(ny * ny)) + fr(nz * nz))));
  out.nx = fr(nx / len);
  out.ny = fr(ny / len);
  out.nz = fr(nz / len);
  if (denom === 0) {
    out.code = numer === 0 ? IN_PLANE : PARALLEL;
    return;
  }
  const t = fr(numer / denom);
  if (!Number.isFinite(t)) {
    out.code = PARALLEL; // so nearly parallel that t overflows
    return;
  }
  if (t < tMin) {
    out.code = BEHIND;
    return;
  }
  if (t > tMax) {
    out.code = BEYOND;
    return;
  }
  out.t = t;
  out.code = HIT;
}

/** The kernel on a Ray and a Plane, inputs rounded by `fr` as a float32 program stores them. */
export function solveRayPlane(
  fr: Round,
  ray: Ray,
  plane: Plane,
  range: Range | undefined,
  out: PlaneSolution,
): void {
  const o = ray?.origin;
  const d = ray?.direction;
  const p = plane?.point;
  const n = plane?.normal;
  solvePlane(
    fr,
    fr(o?.x),
    fr(o?.y),
    fr(o?.z),
    fr(d?.x),
    fr(d?.y),
    fr(d?.z),
    fr(p?.x),
    fr(p?.y),
    fr(p?.z),
    fr(n?.x),
    fr(n?.y),
    fr(n?.z),
    fr(range?.tMin ?? 0),
    fr(range?.tMax ?? Infinity),
    out,
  );
}

/** Builds the public result from a kernel solution. */
export function planeIntersection(ray: Ray, s: PlaneSolution, fr: Round = f64): Intersection {
  if (s.code !== HIT) return miss(s.code);
  const o = ray.origin;
  const d = ray.direction;
  const t = s.t;
  return {
    hit: true,
    t,
    point: { x: fr(o.x + fr(t * d.x)), y: fr(o.y + fr(t * d.y)), z: fr(o.z + fr(t * d.z)) },
    normal: { x: s.nx, y: s.ny, z: s.nz },
    frontFace: s.denom < 0,
  };
}

/**
 * The intersection of the ray with the plane in the closed range [tMin, tMax] (default
 * [0, +∞]), or the reason there is none ('parallel', 'in-plane', 'behind', 'beyond',
 * 'invalid-input'). Never throws.
 */
export function intersectRayPlane(ray: Ray, plane: Plane, range?: Range): Intersection {
  const s = newPlaneSolution();
  solveRayPlane(f64, ray, plane, range, s);
  return planeIntersection(ray, s);
}

/** The same contract computed entirely in float32 (inputs and every operation rounded). */
export function intersectRayPlaneF32(ray: Ray, plane: Plane, range?: Range): Intersection {
  const s = newPlaneSolution();
  solveRayPlane(f32, ray, plane, range, s);
  return planeIntersection(ray, s, f32);
}
