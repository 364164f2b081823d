import { f32, f64, pow2Inverse, scaleLimit, type Round } from './numeric.js';
import { miss } from './miss.js';
import { REASON_CODE, type Intersection, type Range, type Ray, type Sphere } from './types.js';

const HIT = REASON_CODE.hit;
const NO_REAL_ROOTS = REASON_CODE['no-real-roots'];
const BEHIND = REASON_CODE.behind;
const BEYOND = REASON_CODE.beyond;
const INVALID = REASON_CODE['invalid-input'];

/**
 * What the sphere kernel found, in a plain object the caller owns (one per call or per batch,
 * never shared between callers). Intermediate values are in the kernel's scaled units: divide
 * by the scale factors to get them in the caller's units (see sphereSteps).
 */
export interface SphereSolution {
  code: number; // REASON_CODE
  t: number; // the hit's t (NaN on a miss)
  nx: number; // unit outward normal at the hit
  ny: number;
  nz: number;
  a: number; // D·D
  halfB: number; // b' = D·L
  c: number; // L·L − r²
  disc: number; // Δ' = a·(r² − |L − (b'/a)·D|²) = b'² − a·c
  t0: number; // the roots in the caller's units, t0 ≤ t1 (NaN when Δ' < 0)
  t1: number;
  sD: number; // direction scale (a power of two)
  sL: number; // L and r scale (a power of two)
}

export function newSphereSolution(): SphereSolution {
  return {
    code: INVALID,
    t: NaN,
    nx: NaN,
    ny: NaN,
    nz: NaN,
    a: NaN,
    halfB: NaN,
    c: NaN,
    disc: NaN,
    t0: NaN,
    t1: NaN,
    sD: 1,
    sL: 1,
  };
}

/**
 * The ray–sphere kernel: every other sphere entry point (public, steps, batch, transformed,
 * float32) calls this one. Discriminant after Ray Tracing Gems ch. 7 (Haines, Günther,
 * Akenine-Möller), which does not cancel for a small, distant sphere; roots in the stable
 * form q = −(b' + sign(b')·√Δ'), t0 = q/a, t1 = c/q. `fr` rounds each operation (f64 or f32).
 */
export function solveSphere(
  fr: Round,
  ox: number,
  oy: number,
  oz: number,
  dx: number,
  dy: number,
  dz: number,
  cx: number,
  cy: number,
  cz: number,
  r: number,
  tMin: number,
  tMax: number,
  out: SphereSolution,
): void {
  out.t = out.t0 = out.t1 = out.disc = out.a = out.halfB = out.c = NaN;
  out.nx = out.ny = out.nz = NaN;
  out.sD = out.sL = 1;
  out.code = INVALID;
  if (
    !(
      Number.isFinite(ox) &&
      Number.isFinite(oy) &&
      Number.isFinite(oz) &&
      Number.isFinite(dx) &&
      Number.isFinite(dy) &&
      Number.isFinite(dz) &&
      Number.isFinite(cx) &&
      Number.isFinite(cy) &&
      Number.isFinite(cz) &&
      Number.isFinite(r)
    ) ||
    (dx === 0 && dy === 0 && dz === 0) ||
    !(r > 0) ||
    !(tMin <= tMax) // also rejects NaN
  ) {
    return;
  }
  let lx = fr(ox - cx);
  let ly = fr(oy - cy);
  let lz = fr(oz - cz);
  if (!(Number.isFinite(lx) && Number.isFinite(ly) && Number.isFinite(lz))) return; // |O − C| overflows

  // Exact power-of-two rescaling keeps D·D, L·L and a·r² inside the float range.
  const hi = scaleLimit(fr);
  const mD = Math.max(Math.abs(dx), Math.abs(dy), Math.abs(dz));
  const mL = Math.max(Math.abs(lx), Math.abs(ly), Math.abs(lz), r);
  let sD = 1;
  let sL = 1;
  if (mD > hi || mD < 1 / hi) {
    sD = pow2Inverse(mD);
    dx *= sD;
    dy *= sD;
    dz *= sD;
  }
  if (mL > hi || mL < 1 / hi) {
    sL = pow2Inverse(mL);
    lx *= sL;
    ly *= sL;
    lz *= sL;
    r *= sL;
  }
  out.sD = sD;
  out.sL = sL;

  const a = fr(fr(fr(dx * dx) + fr(dy * dy)) + fr(dz * dz));
  const halfB = fr(fr(fr(dx * lx) + fr(dy * ly)) + fr(dz * lz));
  const r2 = fr(r * r);
  const c = fr(fr(fr(fr(lx * lx) + fr(ly * ly)) + fr(lz * lz)) - r2);
  // f = L − (b'/a)·D is the vector from C to the point of the line closest to C.
  const k = fr(halfB / a);
  const fx = fr(lx - fr(k * dx));
  const fy = fr(ly - fr(k * dy));
  const fz = fr(lz - fr(k * dz));
  const disc = fr(a * fr(r2 - fr(fr(fr(fx * fx) + fr(fy * fy)) + fr(fz * fz))));
  out.a = a;
  out.halfB = halfB;
  out.c = c;
  out.disc = disc;
  if (disc < 0) {
    out.code = NO_REAL_ROOTS;
    return;
  }
  const sq = fr(Math.sqrt(disc));
  const q = halfB >= 0 ? fr(-fr(halfB + sq)) : fr(sq - halfB);
  let s0: number; // roots in scaled units
  let s1: number;
  if (q === 0) {
    s0 = s1 = 0; // b' = 0 and Δ' = 0: the double root −b'/a is 0
  } else {
    s0 = fr(q / a);
    s1 = fr(c / q);
    if (s0 > s1) {
      const tmp = s0;
      s0 = s1;
      s1 = tmp;
    }
  }
  const st = sD === sL ? 1 : sD / sL; // t = t_scaled · sD / sL, exact
  const t0 = st === 1 ? s0 : fr(s0 * st);
  const t1 = st === 1 ? s1 : fr(s1 * st);
  out.t0 = t0;
  out.t1 = t1;

  let ts: number;
  if (t0 >= tMin && t0 <= tMax) {
    out.t = t0;
    ts = s0;
  } else if (t1 >= tMin && t1 <= tMax) {
    out.t = t1;
    ts = s1;
  } else {
    out.code = t1 < tMin ? BEHIND : BEYOND;
    return;
  }
  if (!Number.isFinite(out.t)) {
    // t overflowed while unscaling: no representable hit
    out.code = out.t > 0 ? BEYOND : BEHIND;
    out.t = NaN;
    return;
  }
  // Outward normal from L + t·D (relative to C, scaled), never from P − C, which cancels.
  const px = fr(lx + fr(ts * dx));
  const py = fr(ly + fr(ts * dy));
  const pz = fr(lz + fr(ts * dz));
  const len = fr(Math.sqrt(fr(fr(fr(px * px) + fr(py * py)) + fr(pz * pz))));
  if (len > 0) {
    out.nx = fr(px / len);
    out.ny = fr(py / len);
    out.nz = fr(pz / len);
  } else {
    out.nx = out.ny = out.nz = 0;
  }
  out.code = HIT;
}

function solveRaySphere(
  fr: Round,
  ray: Ray,
  sphere: Sphere,
  range: Range | undefined,
  out: SphereSolution,
): void {
  const o = ray?.origin;
  const d = ray?.direction;
  const c = sphere?.center;
  // Inputs are rounded too (a no-op in float64), as a float32 program would store them.
  solveSphere(
    fr,
    fr(o?.x),
    fr(o?.y),
    fr(o?.z),
    fr(d?.x),
    fr(d?.y),
    fr(d?.z),
    fr(c?.x),
    fr(c?.y),
    fr(c?.z),
    fr(sphere?.radius),
    fr(range?.tMin ?? 0),
    fr(range?.tMax ?? Infinity),
    out,
  );
}

/** Builds the public result from a kernel solution (the point in the ray's own coordinates). */
export function sphereIntersection(ray: Ray, s: SphereSolution, fr: Round = f64): Intersection {
  if (s.code !== HIT) return miss(s.code);
  const o = ray.origin;
  const d = ray.direction;
  const t = s.t;
  return {
    hit: true,
    t,
    point: { x: fr(o.x + fr(t * d.x)), y: fr(o.y + fr(t * d.y)), z: fr(o.z + fr(t * d.z)) },
    normal: { x: s.nx, y: s.ny, z: s.nz },
    frontFace: d.x * s.nx + d.y * s.ny + d.z * s.nz < 0,
  };
}

/**
 * The nearest intersection of the ray with the sphere in the closed range [tMin, tMax]
 * (default [0, +∞]), or the reason there is none. Never throws.
 */
export function intersectRaySphere(ray: Ray, sphere: Sphere, range?: Range): Intersection {
  const s = newSphereSolution();
  solveRaySphere(f64, ray, sphere, range, s);
  return sphereIntersection(ray, s);
}

/** The same kernel with every operation rounded by `fr` (float32 for the GPU comparison). */
export function solveRaySphereRounded(
  fr: Round,
  ray: Ray,
  sphere: Sphere,
  range: Range | undefined,
  out: SphereSolution,
): void {
  solveRaySphere(fr, ray, sphere, range, out);
}

/** The same contract computed entirely in float32 (inputs and every operation rounded). */
export function intersectRaySphereF32(ray: Ray, sphere: Sphere, range?: Range): Intersection {
  const s = newSphereSolution();
  solveRaySphere(f32, ray, sphere, range, s);
  return sphereIntersection(ray, s, f32);
}
