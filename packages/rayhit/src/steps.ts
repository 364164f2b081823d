import { newPlaneSolution, newSphereSolution } from './kernel/solution.js';
import { planeIntersection, solveRayPlane } from './plane.js';
import { solveRaySphere, sphereIntersection } from './sphere.js';
import {
  REASONS,
  type Intersection,
  type Plane,
  type Range,
  type Ray,
  type ReasonName,
  type Sphere,
  type Vec3,
} from './types.js';
import { sphereVariant } from './variants.js';

// The intermediate values the page shows, each read off the one kernel (never recomputed).

export interface PlaneSteps {
  /** False when the input is invalid; then every number below is NaN (but see `overflow`). */
  readonly valid: boolean;
  /** n·D: zero means the ray is parallel to the plane. */
  readonly denom: number;
  /** n·(P₀ − O): zero means the origin lies on the plane. */
  readonly numer: number;
  /** numer / denom exactly as an unguarded program divides: ±Infinity or NaN when denom = 0. */
  readonly tRaw: number;
  /** The hit's t, NaN on a miss. */
  readonly t: number;
  /**
   * The inputs are fine and t is finite, but the hit's point O + tD is past the float range: the
   * answer is invalid-input because of where the hit is, not because of what was given.
   */
  readonly overflow: boolean;
  readonly case: ReasonName;
  readonly result: Intersection;
}

export function planeSteps(ray: Ray, plane: Plane, range?: Range): PlaneSteps {
  const s = newPlaneSolution();
  solveRayPlane('f64', ray, plane, range, s);
  const valid = s.code !== REASONS.indexOf('invalid-input');
  // The kernel keeps n·D of a point-overflow answer; every other invalid-input has none.
  const overflow = !valid && s.denom === s.denom;
  // Undo the kernel's exact power-of-two scaling of n for display.
  const denom = valid || overflow ? s.denom / s.sN : NaN;
  const numer = valid || overflow ? s.numer / s.sN : NaN;
  return {
    valid,
    denom,
    numer,
    tRaw: valid || overflow ? numer / denom : NaN,
    t: s.t,
    overflow,
    case: REASONS[s.code] ?? 'invalid-input',
    result: planeIntersection(ray, s),
  };
}

/** Why the kernel chose the root it chose (or none). */
export type RootChoice =
  | 'invalid-input'
  | 'no-real-roots'
  | 'tangent' // Δ = 0: the double root is in range
  | 'nearer-root' // t0 is in range: the entry point
  | 'far-root' // t0 < tMin ≤ t1 ≤ tMax: the origin is inside (or t0 is cut off by tMin)
  | 'both-behind' // t1 < tMin
  | 'overflow' // the root the range picks rounds to ±∞ (behind / beyond), or its hit's point does (invalid-input)
  | 'beyond'; // no root in range, some ≥ tMin, or the picked root's t rounds to +∞

export interface SphereSteps {
  readonly valid: boolean;
  /** L = O − C. */
  readonly L: Vec3;
  /** a = D·D. */
  readonly a: number;
  /** b' = D·L (half of b). */
  readonly halfB: number;
  /** b = 2·D·L. */
  readonly b: number;
  /** c = L·L − r². Zero: the origin is on the sphere; negative: inside. */
  readonly c: number;
  /** b² − 4ac, computed the textbook way (cancels for a small, distant sphere). */
  readonly discTextbook: number;
  /** The same discriminant the RTG way: 4·a·(r² − |L − (b'/a)D|²). */
  readonly discRtg: number;
  /** The quarter discriminant Δ' = b'² − ac (RTG form) that the kernel's roots use. */
  readonly disc: number;
  /**
   * The sign of Δ' as the kernel computed it (−1, 0, 1; NaN when invalid). The same as the sign
   * of `disc` unless the value written out at your scale underflowed to 0 or overflowed.
   */
  readonly discSign: number;
  /**
   * The exact powers of two the kernel scaled by before squaring (D by 2^scaleD, L and r by
   * 2^scaleL; both 0 when the numbers were squarable as given): at other scales the values
   * above are the kernel's divided back, and may show 0 or ∞ where the kernel's did not.
   */
  readonly scaleD: number;
  readonly scaleL: number;
  /** √Δ' (NaN when Δ' < 0). */
  readonly sqrtDisc: number;
  /** The roots, t0 ≤ t1 (NaN when Δ' < 0). */
  readonly t0: number;
  readonly t1: number;
  readonly chosen: 't0' | 't1' | null;
  readonly why: RootChoice;
  readonly case: ReasonName;
  readonly result: Intersection;
}

export function sphereSteps(ray: Ray, sphere: Sphere, range?: Range): SphereSteps {
  const s = newSphereSolution();
  solveRaySphere('f64', ray, sphere, range, s);
  const reason: ReasonName = REASONS[s.code] ?? 'invalid-input';
  const valid = reason !== 'invalid-input';
  // Undo the kernel's exact power-of-two scaling for display (may overflow: shown as ∞).
  const { sD, sL } = s;
  const a = s.a / (sD * sD);
  const halfB = s.halfB / (sD * sL);
  const c = s.c / (sL * sL);
  const disc = s.disc / (sD * sD * sL * sL);
  const o = ray?.origin;
  const ctr = sphere?.center;
  const L = valid ? { x: o.x - ctr.x, y: o.y - ctr.y, z: o.z - ctr.z } : { x: NaN, y: NaN, z: NaN };
  const textbook = sphereVariant('textbook', 'f64', ray, sphere, range);
  let chosen: 't0' | 't1' | null = null;
  let why: RootChoice;
  // Past the float range: with tMin = −∞ no finite root is behind, with tMax = +∞ none is beyond,
  // and an invalid-input with its roots kept is a hit whose point overflowed.
  const tMin = range?.tMin ?? 0;
  const tMax = range?.tMax ?? Infinity;
  if (!valid) why = s.t0 === s.t0 ? 'overflow' : 'invalid-input';
  else if (reason === 'no-real-roots') why = 'no-real-roots';
  else if (reason === 'behind') why = tMin === -Infinity ? 'overflow' : 'both-behind';
  else if (reason === 'beyond') why = tMax === Infinity ? 'overflow' : 'beyond';
  else if (s.t === s.t0) {
    chosen = 't0';
    why = s.t0 === s.t1 ? 'tangent' : 'nearer-root';
  } else {
    chosen = 't1';
    why = 'far-root';
  }
  return {
    valid,
    L,
    a: valid ? a : NaN,
    halfB: valid ? halfB : NaN,
    b: valid ? 2 * halfB : NaN,
    c: valid ? c : NaN,
    discTextbook: textbook.disc,
    discRtg: valid ? 4 * disc : NaN,
    disc: valid ? disc : NaN,
    sqrtDisc: valid && disc >= 0 ? Math.sqrt(disc) : NaN,
    discSign: valid ? Math.sign(s.disc) : NaN,
    // sD, sL are powers of two: their log2 is an integer (rounded against any last-bit error).
    scaleD: valid ? Math.round(Math.log2(sD)) : 0,
    scaleL: valid ? Math.round(Math.log2(sL)) : 0,
    t0: s.t0,
    t1: s.t1,
    chosen,
    why,
    case: reason,
    result: sphereIntersection(ray, s),
  };
}
