import { POW2_LIMIT } from './kernel/limits.f64.js';
import {
  newPlaneSolution,
  newSphereSolution,
  type PlaneSolution,
  type SphereSolution,
} from './kernel/solution.js';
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

const ZERO: Vec3 = { x: 0, y: 0, z: 0 };

/**
 * x·2^k, in steps whose factors are finite powers of two: exact unless the result leaves the
 * normal range (so one step for every |k| ≤ 1022, the same bits as one multiplication).
 */
function times2(x: number, k: number): number {
  let y = x;
  let e = k;
  for (; e > 1022; e -= 1022) y *= 2 ** 1022;
  for (; e < -1022; e += 1022) y *= 2 ** -1022;
  return y * 2 ** e;
}

/** The exponent of a power of two (rounded against any last-bit error of Math.log2). */
function log2Exact(s: number): number {
  return Math.round(Math.log2(s));
}

/**
 * The plane kernel's power of two for a vector whose largest component is m (kernel/plane.ts,
 * pow2Inverse). The kernel keeps only the product of its two scalings, so the split is re-derived
 * by its rule here, and planeScaled checks it by solving the split problem with the kernel.
 */
function planePow2(m: number): number {
  return 2 ** Math.max(-POW2_LIMIT, Math.min(POW2_LIMIT, -Math.floor(Math.log2(m))));
}

/**
 * The problem the plane kernel solved after scaling, when it scaled: n by 2^scaleN, D and
 * W = P₀ − O by 2^scaleW (exact powers of two), so that every product stays a normal number.
 * Both dot products are multiplied by 2^(scaleN + scaleW) and their quotient t is unchanged.
 */
export interface PlaneScaled {
  /** ñ = 2^scaleN·n. */
  readonly n: Vec3;
  /** D̃ = 2^scaleW·D. */
  readonly D: Vec3;
  /** W̃ = 2^scaleW·(P₀ − O). */
  readonly W: Vec3;
  readonly scaleN: number;
  readonly scaleW: number;
  /** ñ·D̃, the kernel's own. */
  readonly denom: number;
  /** ñ·W̃, the kernel's own. */
  readonly numer: number;
  /** ñ·W̃ / ñ·D̃ unguarded: the same t as the problem as given. */
  readonly tRaw: number;
  /** The kernel's answer to the scaled problem, over the same range. */
  readonly case: ReasonName;
}

function planeScaled(
  ray: Ray,
  plane: Plane,
  range: Range | undefined,
  s: PlaneSolution,
): PlaneScaled | null {
  if (s.sN === 1 || s.denom !== s.denom) return null;
  const { origin: o, direction: d } = ray;
  const { point: p, normal: n } = plane;
  // W as the kernel forms it (P₀ − O, then scaled), so the scaled problem has origin 0.
  const w = { x: p.x - o.x, y: p.y - o.y, z: p.z - o.z };
  const sN = planePow2(Math.max(Math.abs(n.x), Math.abs(n.y), Math.abs(n.z)));
  const sW = planePow2(
    Math.max(
      Math.abs(d.x),
      Math.abs(d.y),
      Math.abs(d.z),
      Math.abs(w.x),
      Math.abs(w.y),
      Math.abs(w.z),
    ),
  );
  const ns = { x: n.x * sN, y: n.y * sN, z: n.z * sN };
  const ds = { x: d.x * sW, y: d.y * sW, z: d.z * sW };
  const ws = { x: w.x * sW, y: w.y * sW, z: w.z * sW };
  const u = newPlaneSolution();
  solveRayPlane('f64', { origin: ZERO, direction: ds }, { point: ws, normal: ns }, range, u);
  // The kernel, given the split problem, needs no scaling and finds the very same dot products.
  const same =
    Object.is(sN * sW, s.sN) &&
    u.sN === 1 &&
    Object.is(u.denom, s.denom) &&
    Object.is(u.numer, s.numer);
  if (!same) return null;
  return {
    n: ns,
    D: ds,
    W: ws,
    scaleN: log2Exact(sN),
    scaleW: log2Exact(sW),
    denom: s.denom,
    numer: s.numer,
    tRaw: s.numer / s.denom,
    case: REASONS[u.code] ?? 'invalid-input',
  };
}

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
  /**
   * The scaled problem the kernel solved, when squaring or multiplying the numbers as given
   * would have overflowed or underflowed (null otherwise): there denom and numer above, divided
   * back to your scale, may show 0 or ∞ where the kernel's did not.
   */
  readonly scaled: PlaneScaled | null;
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
    // The kernel's own quotient: scaling n multiplies both by the same power, so t is the same,
    // while the divided-back pair may have underflowed to 0/0.
    tRaw: valid || overflow ? s.numer / s.denom : NaN,
    t: s.t,
    overflow,
    case: REASONS[s.code] ?? 'invalid-input',
    result: planeIntersection(ray, s),
    scaled: valid || overflow ? planeScaled(ray, plane, range, s) : null,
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

/**
 * The problem the sphere kernel solved after scaling, when it scaled: D by 2^scaleD, L and r by
 * 2^scaleL (exact powers of two), so that its squares neither overflow nor underflow. Its roots
 * t̃ are the roots t of the problem as given times 2^−tExp, exactly: t = 2^tExp·t̃.
 */
export interface SphereScaled {
  /** D̃ = 2^scaleD·D. */
  readonly D: Vec3;
  /** L̃ = 2^scaleL·L, formed as the kernel forms it: 2^scaleL·O − 2^scaleL·C. */
  readonly L: Vec3;
  /** r̃ = 2^scaleL·r. */
  readonly r: number;
  /** ã = D̃·D̃, b̃′ = D̃·L̃, b̃ = 2b̃′, c̃ = L̃·L̃ − r̃²: the kernel's own. */
  readonly a: number;
  readonly halfB: number;
  readonly b: number;
  readonly c: number;
  /** b̃² − 4ãc̃ the textbook way, at the scaled numbers. */
  readonly discTextbook: number;
  /** 4Δ̃′, and Δ̃′ = ã·(r̃² − |L̃ − (b̃′/ã)D̃|²), the kernel's own. */
  readonly discRtg: number;
  readonly disc: number;
  /** √Δ̃′ (NaN when Δ̃′ < 0). */
  readonly sqrtDisc: number;
  /** The scaled problem's roots t̃0 ≤ t̃1 (NaN when Δ̃′ < 0). */
  readonly t0: number;
  readonly t1: number;
  /** scaleD − scaleL: t = 2^tExp·t̃ (sphereCareful's t = t̃·sD/sL). */
  readonly tExp: number;
  /**
   * The kernel's answer to the scaled problem over the scaled range [2^−tExp·tMin, 2^−tExp·tMax]:
   * the same as the problem as given unless a root or the hit's point is past the float range
   * at your scale.
   */
  readonly case: ReasonName;
}

function sphereScaled(
  ray: Ray,
  sphere: Sphere,
  range: Range | undefined,
  s: SphereSolution,
): SphereScaled | null {
  const { sD, sL } = s;
  if ((sD === 1 && sL === 1) || s.a !== s.a) return null;
  const { origin: o, direction: d } = ray;
  const ctr = sphere.center;
  const tExp = log2Exact(sD) - log2Exact(sL);
  // The inputs the kernel scaled to (sphereCareful): L̃ as the origin, the centre at 0.
  const scaledRay = {
    origin: { x: o.x * sL - ctr.x * sL, y: o.y * sL - ctr.y * sL, z: o.z * sL - ctr.z * sL },
    direction: { x: d.x * sD, y: d.y * sD, z: d.z * sD },
  };
  const scaledSphere = { center: ZERO, radius: sphere.radius * sL };
  const scaledRange = {
    tMin: times2(range?.tMin ?? 0, -tExp),
    tMax: times2(range?.tMax ?? Infinity, -tExp),
  };
  const u = newSphereSolution();
  solveRaySphere('f64', scaledRay, scaledSphere, scaledRange, u);
  // Given the scaled problem the kernel needs no scaling, finds the very same a, b′, c and Δ′,
  // and its roots, times 2^tExp, are the roots it reported for the problem as given.
  const same =
    u.sD === 1 &&
    u.sL === 1 &&
    Object.is(u.a, s.a) &&
    Object.is(u.halfB, s.halfB) &&
    Object.is(u.c, s.c) &&
    Object.is(u.disc, s.disc) &&
    Object.is(times2(u.t0, tExp), s.t0) &&
    Object.is(times2(u.t1, tExp), s.t1);
  if (!same) return null;
  return {
    D: scaledRay.direction,
    L: scaledRay.origin,
    r: scaledSphere.radius,
    a: s.a,
    halfB: s.halfB,
    b: 2 * s.halfB,
    c: s.c,
    discTextbook: sphereVariant('textbook', 'f64', scaledRay, scaledSphere, scaledRange).disc,
    discRtg: 4 * s.disc,
    disc: s.disc,
    sqrtDisc: s.disc >= 0 ? Math.sqrt(s.disc) : NaN,
    t0: u.t0,
    t1: u.t1,
    tExp,
    case: REASONS[u.code] ?? 'invalid-input',
  };
}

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
  /** The scaled problem itself, with the kernel's own values (null when nothing was scaled). */
  readonly scaled: SphereScaled | null;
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
    scaleD: valid ? log2Exact(sD) : 0,
    scaleL: valid ? log2Exact(sL) : 0,
    scaled: sphereScaled(ray, sphere, range, s),
    t0: s.t0,
    t1: s.t1,
    chosen,
    why,
    case: reason,
    result: sphereIntersection(ray, s),
  };
}
