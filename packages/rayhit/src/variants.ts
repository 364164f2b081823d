import { rounding, type Precision, type Round } from './numeric.js';
import { newSphereSolution } from './kernel/solution.js';
import { solveRaySphere } from './sphere.js';
import {
  REASON_CODE,
  REASONS,
  type Range,
  type Ray,
  type ReasonName,
  type Sphere,
} from './types.js';

/**
 * The formula variants the precision section compares, each one kernel run in float64 or in
 * float32 (Math.fround after every operation). 'rtg' is the library's own kernel.
 *  - textbook: Δ = b² − 4ac, t = (−b ± √Δ)/2a, and the hit is min() of the roots
 *  - halfB:    Δ' = b'² − ac, t = (−b' ± √Δ')/a, smallest root in range
 *  - stable:   Δ' = b'² − ac, q = −(b' + sign(b')√Δ'), t0 = q/a, t1 = c/q
 *  - rtg:      Δ' = a·(r² − |L − (b'/a)D|²) (Ray Tracing Gems ch. 7), stable roots
 */
export type SphereVariantName = 'textbook' | 'halfB' | 'stable' | 'rtg';

export const SPHERE_VARIANTS: readonly SphereVariantName[] = ['textbook', 'halfB', 'stable', 'rtg'];

export interface VariantResult {
  readonly variant: SphereVariantName;
  readonly precision: Precision;
  readonly hit: boolean;
  readonly reason: ReasonName;
  /** The hit's t, NaN on a miss. */
  readonly t: number;
  /** The discriminant as this variant computes it (full Δ for textbook, quarter Δ' otherwise). */
  readonly disc: number;
  /** Both roots, t0 ≤ t1, NaN when the discriminant is negative. */
  readonly t0: number;
  readonly t1: number;
}

interface Inputs {
  lx: number;
  ly: number;
  lz: number;
  dx: number;
  dy: number;
  dz: number;
  r: number;
  tMin: number;
  tMax: number;
}

function inputs(fr: Round, ray: Ray, sphere: Sphere, range?: Range): Inputs | null {
  const o = ray?.origin;
  const d = ray?.direction;
  const c = sphere?.center;
  const vals = [o?.x, o?.y, o?.z, d?.x, d?.y, d?.z, c?.x, c?.y, c?.z, sphere?.radius].map((v) =>
    fr(v as number),
  ) as [number, number, number, number, number, number, number, number, number, number];
  const tMin = fr(range?.tMin ?? 0);
  const tMax = fr(range?.tMax ?? Infinity);
  const [ox, oy, oz, dx, dy, dz, cx, cy, cz, r] = vals;
  if (
    !vals.every(Number.isFinite) ||
    (dx === 0 && dy === 0 && dz === 0) ||
    !(r > 0) ||
    !(tMin <= tMax)
  ) {
    return null;
  }
  return { lx: fr(ox - cx), ly: fr(oy - cy), lz: fr(oz - cz), dx, dy, dz, r, tMin, tMax };
}

function dot(fr: Round, ax: number, ay: number, az: number, bx: number, by: number, bz: number) {
  return fr(fr(fr(ax * bx) + fr(ay * by)) + fr(az * bz));
}

function pick(
  variant: SphereVariantName,
  precision: Precision,
  disc: number,
  t0: number,
  t1: number,
  tMin: number,
  tMax: number,
): VariantResult {
  const base = { variant, precision, disc, t0, t1 };
  if (!(disc >= 0)) return { ...base, hit: false, reason: 'no-real-roots', t: NaN };
  if (t0 >= tMin && t0 <= tMax) return { ...base, hit: true, reason: 'hit', t: t0 };
  if (t1 >= tMin && t1 <= tMax) return { ...base, hit: true, reason: 'hit', t: t1 };
  return { ...base, hit: false, reason: t1 < tMin ? 'behind' : 'beyond', t: NaN };
}

function textbook(fr: Round, p: Precision, ray: Ray, sphere: Sphere, range?: Range): VariantResult {
  const v = inputs(fr, ray, sphere, range);
  if (!v) return invalid('textbook', p);
  const a = dot(fr, v.dx, v.dy, v.dz, v.dx, v.dy, v.dz);
  const b = fr(2 * dot(fr, v.dx, v.dy, v.dz, v.lx, v.ly, v.lz));
  const c = fr(dot(fr, v.lx, v.ly, v.lz, v.lx, v.ly, v.lz) - fr(v.r * v.r));
  const disc = fr(fr(b * b) - fr(fr(4 * a) * c));
  const base = { variant: 'textbook' as const, precision: p, disc };
  // The article's code: t = min(t0, t1), a hit when it is in range. Wrong when the origin is inside.
  if (!(disc >= 0))
    return { ...base, hit: false, reason: 'no-real-roots', t: NaN, t0: NaN, t1: NaN };
  const sq = fr(Math.sqrt(disc));
  const t0 = fr(fr(-b - sq) / fr(2 * a));
  const t1 = fr(fr(-b + sq) / fr(2 * a));
  const t = Math.min(t0, t1);
  if (t >= v.tMin && t <= v.tMax) return { ...base, hit: true, reason: 'hit', t, t0, t1 };
  return { ...base, hit: false, reason: t < v.tMin ? 'behind' : 'beyond', t: NaN, t0, t1 };
}

function halfB(fr: Round, p: Precision, ray: Ray, sphere: Sphere, range?: Range): VariantResult {
  const v = inputs(fr, ray, sphere, range);
  if (!v) return invalid('halfB', p);
  const a = dot(fr, v.dx, v.dy, v.dz, v.dx, v.dy, v.dz);
  const hb = dot(fr, v.dx, v.dy, v.dz, v.lx, v.ly, v.lz);
  const c = fr(dot(fr, v.lx, v.ly, v.lz, v.lx, v.ly, v.lz) - fr(v.r * v.r));
  const disc = fr(fr(hb * hb) - fr(a * c));
  if (!(disc >= 0)) return pick('halfB', p, disc, NaN, NaN, v.tMin, v.tMax);
  const sq = fr(Math.sqrt(disc));
  return pick('halfB', p, disc, fr(fr(-hb - sq) / a), fr(fr(-hb + sq) / a), v.tMin, v.tMax);
}

function stable(fr: Round, p: Precision, ray: Ray, sphere: Sphere, range?: Range): VariantResult {
  const v = inputs(fr, ray, sphere, range);
  if (!v) return invalid('stable', p);
  const a = dot(fr, v.dx, v.dy, v.dz, v.dx, v.dy, v.dz);
  const hb = dot(fr, v.dx, v.dy, v.dz, v.lx, v.ly, v.lz);
  const c = fr(dot(fr, v.lx, v.ly, v.lz, v.lx, v.ly, v.lz) - fr(v.r * v.r));
  const disc = fr(fr(hb * hb) - fr(a * c));
  if (!(disc >= 0)) return pick('stable', p, disc, NaN, NaN, v.tMin, v.tMax);
  const sq = fr(Math.sqrt(disc));
  const q = hb >= 0 ? fr(-fr(hb + sq)) : fr(sq - hb);
  if (q === 0) return pick('stable', p, disc, 0, 0, v.tMin, v.tMax);
  const r0 = fr(q / a);
  const r1 = fr(c / q);
  return pick('stable', p, disc, Math.min(r0, r1), Math.max(r0, r1), v.tMin, v.tMax);
}

function rtg(fr: Round, p: Precision, ray: Ray, sphere: Sphere, range?: Range): VariantResult {
  const s = newSphereSolution();
  solveRaySphere(p, ray, sphere, range, s);
  const reason = REASONS[s.code] ?? 'invalid-input';
  // The kernel's Δ' is in scaled units; report it in the caller's.
  const disc = s.disc / (s.sD * s.sD * s.sL * s.sL);
  return {
    variant: 'rtg',
    precision: p,
    hit: s.code === REASON_CODE.hit,
    reason,
    t: s.t,
    disc,
    t0: s.t0,
    t1: s.t1,
  };
}

function invalid(variant: SphereVariantName, precision: Precision): VariantResult {
  return {
    variant,
    precision,
    hit: false,
    reason: 'invalid-input',
    t: NaN,
    disc: NaN,
    t0: NaN,
    t1: NaN,
  };
}

const KERNELS = { textbook, halfB, stable, rtg } as const;

/** Runs one formula variant in one precision. Never throws; unknown names are invalid input. */
export function sphereVariant(
  variant: SphereVariantName,
  precision: Precision,
  ray: Ray,
  sphere: Sphere,
  range?: Range,
): VariantResult {
  const kernel = Object.hasOwn(KERNELS, variant) ? KERNELS[variant] : undefined;
  if (!kernel || (precision !== 'f64' && precision !== 'f32')) return invalid(variant, precision);
  return kernel(rounding(precision), precision, ray, sphere, range);
}
