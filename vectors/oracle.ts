/**
 * The exact oracle: ray–sphere and ray–plane intersection decided on the exact values of the
 * input doubles. Every double is a dyadic rational m·2^e, so L = O − C, a = D·D, b' = D·L,
 * c = L·L − r², the quarter discriminant b'² − a·c, the plane's n·D and n·(P₀ − O) are all exact
 * dyadics (BigInt mantissa, integer exponent). Signs and comparisons are decided exactly;
 * irrational results (roots, points, normals) are rounded to the nearest double (or float32) by
 * bracketing √disc between two BigInt bounds and refining until both ends round the same way.
 *
 * Nothing here uses floating-point arithmetic on the inputs: it is independent of the library.
 */

// ---------------------------------------------------------------------------------------------
// Formats and exact dyadic numbers

/** A binary floating-point format: precision p bits, normal exponent range [emin, emax]. */
export interface Format {
  readonly name: 'f64' | 'f32';
  readonly p: number;
  readonly emin: number;
  readonly emax: number;
}

export const F64: Format = { name: 'f64', p: 53, emin: -1022, emax: 1023 };
export const F32: Format = { name: 'f32', p: 24, emin: -126, emax: 127 };

/** The exact value m·2^e. */
export interface Dy {
  readonly m: bigint;
  readonly e: number;
}

const ZERO: Dy = { m: 0n, e: 0 };

const f64buf = new DataView(new ArrayBuffer(8));

/** The exact value of a finite double. */
export function dy(x: number): Dy {
  if (!Number.isFinite(x)) throw new RangeError(`oracle: not a finite double: ${x}`);
  if (x === 0) return ZERO;
  f64buf.setFloat64(0, x);
  const hi = f64buf.getUint32(0);
  const lo = f64buf.getUint32(4);
  const bexp = (hi >>> 20) & 0x7ff;
  let m = (BigInt(hi & 0xfffff) << 32n) | BigInt(lo);
  let e: number;
  if (bexp === 0) {
    e = -1074; // subnormal
  } else {
    m |= 1n << 52n;
    e = bexp - 1075;
  }
  // Strip trailing zeros so mantissas stay short for round numbers.
  while ((m & 0xffffn) === 0n) {
    m >>= 16n;
    e += 16;
  }
  while ((m & 1n) === 0n) {
    m >>= 1n;
    e += 1;
  }
  return { m: hi >>> 31 ? -m : m, e };
}

export function dyInt(n: number | bigint): Dy {
  return { m: BigInt(n), e: 0 };
}

export function add(a: Dy, b: Dy): Dy {
  if (a.m === 0n) return b;
  if (b.m === 0n) return a;
  if (a.e === b.e) return { m: a.m + b.m, e: a.e };
  if (a.e > b.e) return { m: (a.m << BigInt(a.e - b.e)) + b.m, e: b.e };
  return { m: a.m + (b.m << BigInt(b.e - a.e)), e: a.e };
}

export function neg(a: Dy): Dy {
  return { m: -a.m, e: a.e };
}

export function sub(a: Dy, b: Dy): Dy {
  return add(a, neg(b));
}

export function mul(a: Dy, b: Dy): Dy {
  if (a.m === 0n || b.m === 0n) return ZERO;
  return { m: a.m * b.m, e: a.e + b.e };
}

export function sign(a: Dy): -1 | 0 | 1 {
  return a.m > 0n ? 1 : a.m < 0n ? -1 : 0;
}

export function cmp(a: Dy, b: Dy): -1 | 0 | 1 {
  return sign(sub(a, b));
}

export function abs(a: Dy): Dy {
  return a.m < 0n ? neg(a) : a;
}

export function dot(a: readonly Dy[], b: readonly Dy[]): Dy {
  let s = ZERO;
  for (let i = 0; i < a.length; i++) s = add(s, mul(a[i]!, b[i]!));
  return s;
}

/** floor(log2(x)) for a finite x > 0, read from the bits (no transcendental rounding). */
function exponentOf(x: number): number {
  f64buf.setFloat64(0, x);
  const bexp = (f64buf.getUint32(0) >>> 20) & 0x7ff;
  if (bexp !== 0) return bexp - 1023;
  return exponentOf(x * 2 ** 64) - 64; // subnormal
}

/** Number of bits of |n| (0 for 0). */
export function bitlen(n: bigint): number {
  if (n < 0n) n = -n;
  if (n === 0n) return 0;
  const approx = Number(n);
  if (approx < 2 ** 1000) {
    // Number(n) may round up to the next power of two: check the candidate exactly.
    const b = exponentOf(approx) + 1;
    return n >> BigInt(b - 1) === 0n ? b - 1 : b;
  }
  const hex = n.toString(16);
  return (hex.length - 1) * 4 + (32 - Math.clz32(parseInt(hex[0]!, 16)));
}

// ---------------------------------------------------------------------------------------------
// Rounding an exact rational to a format (round to nearest, ties to even)

/** round(num / den · 2^e) in the format, den > 0; returns a JS number (a float32 value for F32). */
export function roundRational(num: bigint, den: bigint, e: number, fmt: Format): number {
  if (den <= 0n) throw new RangeError('oracle: denominator must be positive');
  if (num === 0n) return 0;
  const negative = num < 0n;
  const n = negative ? -num : num;
  // floor(log2(n/den)) is bl or bl − 1.
  let bl = bitlen(n) - bitlen(den);
  const ge = bl >= 0 ? n >= den << BigInt(bl) : n << BigInt(-bl) >= den;
  if (!ge) bl -= 1;
  const E = bl + e;
  // The result is an integer multiple of 2^qe (subnormals share the smallest quantum).
  const qe = Math.max(E, fmt.emin) - (fmt.p - 1);
  const sh = e - qe;
  const num2 = sh >= 0 ? n << BigInt(sh) : n;
  const den2 = sh >= 0 ? den : den << BigInt(-sh);
  let q = num2 / den2;
  const r2 = (num2 % den2) * 2n;
  if (r2 > den2 || (r2 === den2 && (q & 1n) === 1n)) q += 1n;
  // Overflow: q·2^qe ≥ 2^(emax+1).
  if (bitlen(q) + qe > fmt.emax + 1) return negative ? -Infinity : Infinity;
  const v = Number(q) * 2 ** qe;
  return negative ? -v : v;
}

/** The exact dyadic rounded to the format. */
export function roundDy(a: Dy, fmt: Format = F64): number {
  // Fast path: a mantissa that fits the format and a normal result convert exactly.
  if (a.m === 0n) return 0;
  const bl = bitlen(a.m);
  if (bl <= fmt.p && a.e + bl - 1 >= fmt.emin && a.e + bl - 1 <= fmt.emax && a.e >= -1074) {
    return Number(a.m) * 2 ** a.e;
  }
  return roundRational(a.m, 1n, a.e, fmt);
}

/** round(a / b) for dyadics, b ≠ 0. */
export function roundQuot(a: Dy, b: Dy, fmt: Format = F64): number {
  if (b.m === 0n) throw new RangeError('oracle: division by zero');
  const s = b.m < 0n ? -1n : 1n;
  return roundRational(a.m * s, b.m * s, a.e - b.e, fmt);
}

/** Whether a dyadic is exactly representable in the format. */
export function representable(a: Dy, fmt: Format = F64): boolean {
  const r = roundDy(a, fmt);
  return Number.isFinite(r) && cmp(dy(r), a) === 0;
}

/** Whether a/b is exactly representable in the format. */
export function quotRepresentable(a: Dy, b: Dy, fmt: Format = F64): boolean {
  const r = roundQuot(a, b, fmt);
  return Number.isFinite(r) && cmp(mul(dy(r), b), a) === 0;
}

// ---------------------------------------------------------------------------------------------
// Square roots

/** floor(√n) for n ≥ 0 (Newton's method from an over-estimate). */
export function isqrt(n: bigint): bigint {
  if (n < 0n) throw new RangeError('oracle: isqrt of a negative number');
  if (n < 2n) return n;
  // Start just above √n from a float estimate of the top bits, then Newton (monotone from above).
  const bl = bitlen(n);
  const k = Math.max(0, (bl - 100) >> 1);
  const top = Number(n >> BigInt(2 * k));
  let x = (BigInt(Math.ceil(Math.sqrt(top))) + 2n) << BigInt(k);
  for (;;) {
    const y = (x + n / x) >> 1n;
    if (y >= x) return x;
    x = y;
  }
}

interface SqrtBounds {
  readonly lo: Dy;
  readonly hi: Dy;
  readonly exact: boolean;
}

/** lo ≤ √s ≤ hi with at least `bits` significant bits; exact when s is a perfect square. */
export function sqrtBounds(s: Dy, bits: number): SqrtBounds {
  if (s.m < 0n) throw new RangeError('oracle: square root of a negative number');
  if (s.m === 0n) return { lo: ZERO, hi: ZERO, exact: true };
  let m = s.m;
  let e = s.e;
  if (e & 1) {
    m <<= 1n;
    e -= 1;
  }
  const k = Math.max(0, Math.ceil((2 * bits - bitlen(m)) / 2));
  const M = m << BigInt(2 * k);
  const r = isqrt(M);
  const exact = r * r === M;
  const ex = e / 2 - k;
  return { lo: { m: r, e: ex }, hi: { m: exact ? r : r + 1n, e: ex }, exact };
}

/** Whether s ≥ 0 is the square of a dyadic; if so, its root. */
export function exactSqrt(s: Dy): Dy | null {
  const b = sqrtBounds(s, 0);
  return b.exact ? b.lo : null;
}

/**
 * round((A + B·√S) / den) in the format, den ≠ 0, S ≥ 0. √S is bracketed with ≥ 100 bits and
 * refined until both ends of the bracket round to the same value (A + B·√S is irrational unless
 * S is a perfect square, so it never lies on a rounding boundary and the loop ends).
 */
export function roundSqrtExpr(A: Dy, B: Dy, S: Dy, den: Dy, fmt: Format = F64): number {
  if (B.m === 0n || S.m === 0n) return roundQuot(A, den, fmt);
  for (let bits = 112; ; bits *= 2) {
    const sb = sqrtBounds(S, bits);
    const x1 = roundQuot(add(A, mul(B, sb.lo)), den, fmt);
    if (sb.exact) return x1;
    const x2 = roundQuot(add(A, mul(B, sb.hi)), den, fmt);
    if (Object.is(x1, x2)) return x1;
    if (bits > 1 << 20) throw new Error('oracle: square-root refinement did not converge');
  }
}

/** sign(A + B·√S), S ≥ 0, decided exactly. */
export function signSqrtExpr(A: Dy, B: Dy, S: Dy): -1 | 0 | 1 {
  const sa = sign(A);
  const sbs = S.m === 0n ? 0 : sign(B);
  if (sbs === 0) return sa;
  if (sa === 0 || sa === sbs) return sbs;
  // Opposite signs: compare A² with B²·S.
  const d = cmp(mul(A, A), mul(mul(B, B), S));
  return d === 0 ? 0 : d > 0 ? sa : sbs;
}

// ---------------------------------------------------------------------------------------------
// Inputs and results

export type V3 = readonly [number, number, number];

export interface SphereInput {
  readonly origin: V3;
  readonly direction: V3;
  readonly center: V3;
  readonly radius: number;
  readonly tMin: number;
  readonly tMax: number;
}

export interface PlaneInput {
  readonly origin: V3;
  readonly direction: V3;
  readonly point: V3;
  readonly normal: V3;
  readonly tMin: number;
  readonly tMax: number;
}

export const REASONS = [
  'hit',
  'parallel',
  'in-plane',
  'no-real-roots',
  'behind',
  'beyond',
  'invalid-input',
] as const;
export type Reason = (typeof REASONS)[number];

export interface HitResult {
  readonly hit: true;
  readonly reason: 'hit';
  readonly t: number;
  readonly point: V3;
  readonly normal: V3;
  readonly frontFace: boolean;
}

export interface MissResult {
  readonly hit: false;
  readonly reason: Exclude<Reason, 'hit'>;
}

export type Result = HitResult | MissResult;

export interface SphereIntermediate {
  readonly a: number;
  readonly halfB: number;
  readonly c: number;
  readonly disc: number;
  readonly t0?: number;
  readonly t1?: number;
}

export interface PlaneIntermediate {
  readonly denom: number;
  readonly numer: number;
  readonly t?: number;
}

/** What to compute: `full` rounds t, point and normal; `t` skips point and normal (NaN). */
export type Detail = 'full' | 't';

const NAN3: V3 = [NaN, NaN, NaN];

/** A root of the sphere quadratic: (−b' + s·√disc)/a, s = −1 for t0 and +1 for t1. */
interface Root {
  readonly s: -1 | 1;
}

/** The exact quantities of a valid sphere scene. */
export interface SphereExact {
  readonly O: readonly Dy[];
  readonly D: readonly Dy[];
  readonly C: readonly Dy[];
  readonly r: Dy;
  readonly L: readonly Dy[];
  readonly a: Dy;
  readonly halfB: Dy;
  readonly c: Dy;
  readonly disc: Dy;
  readonly tMin: number;
  readonly tMax: number;
  /** the (effective) input doubles, for tolerances */
  readonly src: SphereInput;
}

export interface SphereSolution {
  readonly fmt: Format;
  readonly detail?: Detail;
  readonly valid: boolean;
  readonly result: Result;
  readonly intermediate?: SphereIntermediate;
  /**
   * Which root the range picked: for a hit, for the hit whose point overflows, and for a root
   * that rounds to ±∞ (the result is then behind or beyond).
   */
  readonly chosen?: 't0' | 't1';
  /**
   * The hit the range rule chose when its point O + t·D rounds to ±∞ in the format: the
   * result is then invalid-input (point components past the range are clamped to ±max).
   */
  readonly overflowHit?: HitResult;
  /** ρ = disc / (a·r²) = (r² − h²)/r², h the distance from the centre to the line. */
  readonly rho?: number;
  /** |L| + r, the scene's scale. */
  readonly scale?: number;
  /** |D| (rounded). */
  readonly dirLength?: number;
  readonly exact?: SphereExact;
}

export interface PlaneExact {
  readonly O: readonly Dy[];
  readonly D: readonly Dy[];
  readonly P: readonly Dy[];
  readonly n: readonly Dy[];
  readonly denom: Dy;
  readonly numer: Dy;
  readonly tMin: number;
  readonly tMax: number;
  /** the (effective) input doubles, for tolerances */
  readonly src: PlaneInput;
}

export interface PlaneSolution {
  readonly fmt: Format;
  readonly detail?: Detail;
  readonly valid: boolean;
  readonly result: Result;
  readonly intermediate?: PlaneIntermediate;
  /** The hit whose point rounds to ±∞ (the result is then invalid-input); see SphereSolution. */
  readonly overflowHit?: HitResult;
  /** κ = |n·D| / (|n||D|), the cosine between ray and normal. */
  readonly kappa?: number;
  /** |O| + |P₀|, the scene's scale. */
  readonly scale?: number;
  readonly dirLength?: number;
  readonly exact?: PlaneExact;
}

const INVALID: MissResult = { hit: false, reason: 'invalid-input' };

const isFiniteV3 = (v: V3): boolean => v.every((x) => Number.isFinite(x));
const isZeroV3 = (v: V3): boolean => v.every((x) => x === 0);

/** Math.fround on every input: the scene a float32 implementation sees. */
export function toF32<T extends SphereInput | PlaneInput>(input: T): T {
  const f = (v: V3): V3 => [Math.fround(v[0]), Math.fround(v[1]), Math.fround(v[2])];
  const out: Record<string, unknown> = {};
  for (const [k, v] of Object.entries(input)) {
    out[k] = Array.isArray(v) ? f(v as unknown as V3) : Math.fround(v as number);
  }
  return out as T;
}

function validRange(tMin: number, tMax: number): boolean {
  // ±Infinity are allowed bounds; NaN and an empty interval are not.
  return !Number.isNaN(tMin) && !Number.isNaN(tMax) && tMin <= tMax;
}

/** t ≥ m exactly, for the root (−b' + s√disc)/a (a > 0) and a bound m (possibly ±∞). */
function rootGe(x: SphereExact, root: Root, m: number): boolean {
  if (m === -Infinity) return true;
  if (m === Infinity) return false;
  // −b' + s√disc ≥ m·a  ⇔  s√disc − (m·a + b') ≥ 0
  const k = add(mul(dy(m), x.a), x.halfB);
  return signSqrtExpr(neg(k), dyInt(root.s), x.disc) >= 0;
}

function rootLe(x: SphereExact, root: Root, m: number): boolean {
  if (m === Infinity) return true;
  if (m === -Infinity) return false;
  const k = add(mul(dy(m), x.a), x.halfB);
  return signSqrtExpr(neg(k), dyInt(root.s), x.disc) <= 0;
}

// Rounded roots, memoised per (b', disc) pair: classification, hit and intermediates share them.
const rootMemo = new WeakMap<Dy, WeakMap<Dy, Map<string, number>>>();

function rootValue(x: SphereExact, root: Root, fmt: Format): number {
  let byDisc = rootMemo.get(x.halfB);
  if (!byDisc) rootMemo.set(x.halfB, (byDisc = new WeakMap()));
  let m = byDisc.get(x.disc);
  if (!m) byDisc.set(x.disc, (m = new Map()));
  const key = `${root.s}${fmt.name}`;
  let v = m.get(key);
  if (v === undefined) {
    v = roundSqrtExpr(neg(x.halfB), dyInt(root.s), x.disc, x.a, fmt);
    m.set(key, v);
  }
  return v;
}

/** x·2^e exactly (two steps, so neither factor over- or underflows on its own). */
function ldexp(x: number, e: number): number {
  const e1 = Math.trunc(e / 2);
  return x * 2 ** e1 * 2 ** (e - e1);
}

/**
 * |v| of a vector of doubles, rescaled by a power of two so the squares neither overflow nor
 * underflow; only + × √ and exact scalings, so every platform gets the same bits.
 */
export function length3(v: readonly number[]): number {
  const m = Math.max(...v.map(Math.abs));
  if (m === 0 || !Number.isFinite(m)) return m;
  const k = exponentOf(m);
  const w = v.map((c) => ldexp(c, -k));
  return ldexp(Math.sqrt(w.reduce((sum, c) => sum + c * c, 0)), k);
}

/** x/|v| without overflowing |v| (a direction near 1e308). */
function divByLength(x: number, v: readonly number[]): number {
  const m = Math.max(...v.map(Math.abs));
  if (!(m > 2 ** 1000)) return x / length3(v);
  return ldexp(x, -600) / length3(v.map((c) => ldexp(c, -600)));
}

/** Σ|a_i·b_i| in doubles: the scale of a dot product's rounding error. */
function absDot(a: readonly number[], b: readonly number[]): number {
  return a.reduce((sum, ai, i) => sum + Math.abs(ai * b[i]!), 0);
}

// ---------------------------------------------------------------------------------------------
// The hit's point and the top of the format's range

/**
 * The smallest magnitude that rounds to ±∞: halfway between the largest finite value and
 * 2^(emax+1), i.e. 2^(emax+1) − 2^(emax−p) (a tie rounds to the even 2^(emax+1), which is ∞).
 */
export function overflowThreshold(fmt: Format): Dy {
  return { m: (1n << BigInt(fmt.p + 1)) - 1n, e: fmt.emax - fmt.p };
}

/** The largest finite value of the format. */
const formatMax = (fmt: Format): number => (2 - 2 ** (1 - fmt.p)) * 2 ** fmt.emax;

/**
 * A point P_i = (A_i + B_i·√S) / den, den > 0, S ≥ 0, held exactly: the plane's
 * (denom·O_i + numer·D_i)/denom has B = 0, the sphere's (a·O_i − b'·D_i ± D_i·√disc)/a does not.
 */
interface ExactPoint {
  readonly A: readonly Dy[];
  readonly B: readonly Dy[];
  readonly S: Dy;
  readonly den: Dy;
}

/** max_i |P_i| ≥ K exactly (K ≥ 0). */
function pointReaches(p: ExactPoint, K: Dy): boolean {
  const kd = mul(K, p.den);
  return p.A.some((A, i) => {
    const B = p.B[i]!;
    // P_i ≥ K ⇔ A − K·den + B√S ≥ 0;  P_i ≤ −K ⇔ A + K·den + B√S ≤ 0
    return signSqrtExpr(sub(A, kd), B, p.S) >= 0 || signSqrtExpr(add(A, kd), B, p.S) <= 0;
  });
}

/**
 * Whether the point O + t·D might come near the top of the format's range (a quick bound in
 * doubles from the rounded t, with a factor-2 margin); only then is it decided exactly.
 */
function pointMayOverflow(src: { origin: V3; direction: V3 }, t: number, fmt: Format): boolean {
  const bound = Math.max(
    ...src.origin.map((o, i) => Math.abs(o) + Math.abs(t) * Math.abs(src.direction[i]!)),
  );
  return !(bound < 2 ** fmt.emax);
}

/** The point's components rounded to the format, those past its range clamped to ±max. */
function clampPoint(point: V3, fmt: Format): V3 {
  const m = formatMax(fmt);
  return point.map((c) => Math.max(-m, Math.min(m, c))) as unknown as V3;
}

export function sphereExact(input: SphereInput): SphereExact | null {
  const { origin, direction, center, radius, tMin, tMax } = input;
  if (!isFiniteV3(origin) || !isFiniteV3(direction) || !isFiniteV3(center)) return null;
  if (!Number.isFinite(radius) || !(radius > 0) || isZeroV3(direction)) return null;
  if (!validRange(tMin, tMax)) return null;
  const O = origin.map(dy);
  const D = direction.map(dy);
  const C = center.map(dy);
  const r = dy(radius);
  const L = O.map((o, i) => sub(o, C[i]!));
  const a = dot(D, D);
  const halfB = dot(D, L);
  const c = sub(dot(L, L), mul(r, r));
  const disc = sub(mul(halfB, halfB), mul(a, c));
  return { O, D, C, r, L, a, halfB, c, disc, tMin, tMax, src: input };
}

/** The sphere's hit point at a root: P_i = (a·O_i − b'·D_i + s·D_i·√disc) / a. */
function sphereExactPoint(x: SphereExact, root: Root): ExactPoint {
  const s = dyInt(root.s);
  return {
    A: x.O.map((o, i) => sub(mul(x.a, o), mul(x.halfB, x.D[i]!))),
    B: x.D.map((d) => mul(s, d)),
    S: x.disc,
    den: x.a,
  };
}

/** Whether the hit point at a (finite) root rounds to ±∞ in the format. */
function sphereOverflows(x: SphereExact, root: Root, fmt: Format): boolean {
  if (!pointMayOverflow(x.src, rootValue(x, root, fmt), fmt)) return false;
  return pointReaches(sphereExactPoint(x, root), overflowThreshold(fmt));
}

/** The sphere hit at a root, every component computed exactly and then rounded. */
function sphereHit(x: SphereExact, root: Root, fmt: Format, detail: Detail): HitResult {
  const t = rootValue(x, root, fmt);
  const frontFace0 = root.s === -1 && x.disc.m > 0n;
  if (detail === 't') {
    return {
      hit: true,
      reason: 'hit',
      t: clean(t),
      point: NAN3,
      normal: NAN3,
      frontFace: frontFace0,
    };
  }
  const s = dyInt(root.s);
  // P_i = O_i + t·D_i = (a·O_i − b'·D_i + s·D_i·√disc) / a
  const point = x.O.map((o, i) =>
    roundSqrtExpr(sub(mul(x.a, o), mul(x.halfB, x.D[i]!)), mul(s, x.D[i]!), x.disc, x.a, fmt),
  ) as unknown as V3;
  // N_i = (L_i + t·D_i) / r = (a·L_i − b'·D_i + s·D_i·√disc) / (a·r)
  const ar = mul(x.a, x.r);
  const normal = x.L.map((l, i) =>
    roundSqrtExpr(sub(mul(x.a, l), mul(x.halfB, x.D[i]!)), mul(s, x.D[i]!), x.disc, ar, fmt),
  ) as unknown as V3;
  // D·N = (b' + t·a)/r = s·√disc/r: negative (front face) only for t0 with disc > 0.
  const frontFace = root.s === -1 && x.disc.m > 0n;
  return {
    hit: true,
    reason: 'hit',
    t: clean(t),
    point: cleanV(point),
    normal: cleanV(normal),
    frontFace,
  };
}

/** The miss for a chosen root t that rounds to ±∞: behind every finite t, or beyond them. */
const lostT = (t: number): MissResult => ({ hit: false, reason: t < 0 ? 'behind' : 'beyond' });

const clean = (v: number): number => (v === 0 ? 0 : v);
const cleanV = (v: V3): V3 => [clean(v[0]), clean(v[1]), clean(v[2])];

/** Classification of a sphere scene from its exact quantities (disc sign may be overridden). */
export function classifySphere(
  x: SphereExact,
  fmt: Format,
  discSign: -1 | 0 | 1 = sign(x.disc),
  detail: Detail = 'full',
): { result: Result; chosen?: 't0' | 't1'; overflowHit?: HitResult } {
  if (discSign < 0) return { result: { hit: false, reason: 'no-real-roots' } };
  const xx = discSign === 0 && x.disc.m !== 0n ? { ...x, disc: ZERO } : x;
  const r0: Root = { s: -1 };
  const r1: Root = { s: 1 };
  const pick = (root: Root, name: 't0' | 't1') => {
    // The root the range picks rounds to ±∞: no hit (never a non-finite t), and not the other
    // root either (it is not the smallest in range). It lies before or past every finite t.
    const tv = rootValue(xx, root, fmt);
    if (!Number.isFinite(tv)) return { result: lostT(tv), chosen: name };
    const hit = sphereHit(xx, root, fmt, detail);
    // A hit whose point is past the format's range is no usable hit: invalid-input.
    if (sphereOverflows(xx, root, fmt)) {
      const overflowHit = { ...hit, point: clampPoint(hit.point, fmt) };
      return { result: INVALID, chosen: name, overflowHit };
    }
    return { result: hit, chosen: name };
  };
  if (rootGe(xx, r0, x.tMin) && rootLe(xx, r0, x.tMax)) return pick(r0, 't0');
  if (rootGe(xx, r1, x.tMin) && rootLe(xx, r1, x.tMax)) return pick(r1, 't1');
  if (!rootGe(xx, r1, x.tMin)) return { result: { hit: false, reason: 'behind' } };
  return { result: { hit: false, reason: 'beyond' } };
}

/** Solve ray–sphere exactly; `fmt` selects the output rounding (F32 also rounds the inputs). */
export function solveSphere(
  input: SphereInput,
  fmt: Format = F64,
  detail: Detail = 'full',
): SphereSolution {
  const inp = fmt === F32 ? toF32(input) : input;
  const x = sphereExact(inp);
  if (!x) return { fmt, valid: false, result: INVALID };
  const { result, chosen, overflowHit } = classifySphere(x, fmt, sign(x.disc), detail);
  const dsign = sign(x.disc);
  const intermediate: SphereIntermediate = {
    a: roundDy(x.a, fmt),
    halfB: clean(roundDy(x.halfB, fmt)),
    c: clean(roundDy(x.c, fmt)),
    disc: clean(roundDy(x.disc, fmt)),
    ...(dsign >= 0
      ? { t0: clean(rootValue(x, { s: -1 }, fmt)), t1: clean(rootValue(x, { s: 1 }, fmt)) }
      : {}),
  };
  const rsq = mul(x.r, x.r);
  const rho = roundQuot(x.disc, mul(x.a, rsq));
  const src = x.src;
  const Lf = src.origin.map((o, i) => o - src.center[i]!);
  // Capped at the largest double: a scene near the top of the range has a finite scale.
  const scale = Math.min(length3(Lf) + inp.radius, Number.MAX_VALUE);
  return {
    fmt,
    detail,
    valid: true,
    result,
    intermediate,
    ...(chosen ? { chosen } : {}),
    ...(overflowHit ? { overflowHit } : {}),
    rho: clean(rho),
    scale,
    dirLength: length3(src.direction),
    exact: x,
  };
}

export function planeExact(input: PlaneInput): PlaneExact | null {
  const { origin, direction, point, normal, tMin, tMax } = input;
  if (!isFiniteV3(origin) || !isFiniteV3(direction) || !isFiniteV3(point) || !isFiniteV3(normal))
    return null;
  if (isZeroV3(direction) || isZeroV3(normal) || !validRange(tMin, tMax)) return null;
  const O = origin.map(dy);
  const D = direction.map(dy);
  const P = point.map(dy);
  const n = normal.map(dy);
  const denom = dot(n, D);
  const numer = dot(
    n,
    P.map((p, i) => sub(p, O[i]!)),
  );
  return { O, D, P, n, denom, numer, tMin, tMax, src: input };
}

/** t = numer/denom compared exactly with a bound m: sign(numer/denom − m). */
function planeCmp(x: PlaneExact, m: number): -1 | 0 | 1 {
  if (m === Infinity) return -1;
  if (m === -Infinity) return 1;
  const s = sign(sub(x.numer, mul(dy(m), x.denom)));
  return (sign(x.denom) < 0 ? -s : s) as -1 | 0 | 1;
}

export function classifyPlane(x: PlaneExact, fmt: Format, detail: Detail = 'full'): Result {
  return classifyPlaneFull(x, fmt, detail).result;
}

/** The plane's hit point: P_i = O_i + (numer/denom)·D_i = (denom·O_i + numer·D_i) / denom. */
function planeExactPoint(x: PlaneExact): ExactPoint {
  const s = x.denom.m < 0n ? dyInt(-1) : dyInt(1);
  return {
    A: x.O.map((o, i) => mul(s, add(mul(x.denom, o), mul(x.numer, x.D[i]!)))),
    B: x.O.map(() => ZERO),
    S: ZERO,
    den: mul(s, x.denom),
  };
}

/** classifyPlane, and the hit whose point rounds to ±∞ when that made it invalid-input. */
function classifyPlaneFull(
  x: PlaneExact,
  fmt: Format,
  detail: Detail,
  clampT = false,
): { result: Result; overflowHit?: HitResult } {
  if (x.denom.m === 0n) {
    return { result: { hit: false, reason: x.numer.m === 0n ? 'in-plane' : 'parallel' } };
  }
  const tq = roundQuot(x.numer, x.denom, fmt);
  // Near-parallel: a t that overflows the format is reported as parallel, never as a hit
  // (clampT: the answer of an implementation whose t rounded to ±max instead, for the band).
  if (!Number.isFinite(tq) && !clampT) return { result: { hit: false, reason: 'parallel' } };
  const t = Number.isFinite(tq) ? tq : Math.sign(tq) * formatMax(fmt);
  if (planeCmp(x, x.tMin) < 0) return { result: { hit: false, reason: 'behind' } };
  if (planeCmp(x, x.tMax) > 0) return { result: { hit: false, reason: 'beyond' } };
  const overflows =
    pointMayOverflow(x.src, t, fmt) && pointReaches(planeExactPoint(x), overflowThreshold(fmt));
  let hit: HitResult;
  if (detail === 't') {
    hit = {
      hit: true,
      reason: 'hit',
      t: clean(t),
      point: NAN3,
      normal: NAN3,
      frontFace: x.denom.m < 0n,
    };
  } else {
    // P_i = O_i + (numer/denom)·D_i = (denom·O_i + numer·D_i) / denom
    const point = x.O.map((o, i) =>
      roundQuot(add(mul(x.denom, o), mul(x.numer, x.D[i]!)), x.denom, fmt),
    ) as unknown as V3;
    const nn = dot(x.n, x.n);
    // N_i = n_i / |n| = n_i·√(n·n) / (n·n)
    const normal = x.n.map((c) => roundSqrtExpr(ZERO, c, nn, nn, fmt)) as unknown as V3;
    hit = {
      hit: true,
      reason: 'hit',
      t: clean(t),
      point: cleanV(point),
      normal: cleanV(normal),
      frontFace: x.denom.m < 0n,
    };
  }
  // A hit whose point is past the format's range is no usable hit: invalid-input.
  if (overflows) {
    return { result: INVALID, overflowHit: { ...hit, point: clampPoint(hit.point, fmt) } };
  }
  return { result: hit };
}

/** Solve ray–plane exactly; `fmt` selects the output rounding (F32 also rounds the inputs). */
export function solvePlane(
  input: PlaneInput,
  fmt: Format = F64,
  detail: Detail = 'full',
): PlaneSolution {
  const inp = fmt === F32 ? toF32(input) : input;
  const x = planeExact(inp);
  if (!x) return { fmt, valid: false, result: INVALID };
  const { result, overflowHit } = classifyPlaneFull(x, fmt, detail);
  const intermediate: PlaneIntermediate = {
    denom: clean(roundDy(x.denom, fmt)),
    numer: clean(roundDy(x.numer, fmt)),
    ...(x.denom.m !== 0n ? { t: clean(roundQuot(x.numer, x.denom, fmt)) } : {}),
  };
  const nl = length3(inp.normal);
  const dl = length3(inp.direction);
  const kappa = Math.abs(roundDy(x.denom)) / nl / dl;
  return {
    fmt,
    detail,
    valid: true,
    result,
    intermediate,
    ...(overflowHit ? { overflowHit } : {}),
    kappa,
    scale: Math.min(length3(inp.origin) + length3(inp.point), Number.MAX_VALUE),
    dirLength: dl,
    exact: x,
  };
}

// ---------------------------------------------------------------------------------------------
// Tolerances (one definition, used by the vectors and by the property tests)

/** The unit in the last place of |x| in the format (the smallest subnormal for 0). */
export function ulp(x: number, fmt: Format = F64): number {
  const ax = Math.abs(x);
  if (!Number.isFinite(ax)) return Infinity;
  const minQ = 2 ** (fmt.emin - fmt.p + 1);
  if (ax === 0) return minQ;
  return Math.max(2 ** (Math.max(exponentOf(ax), fmt.emin) - fmt.p + 1), minQ);
}

/** The unit roundoff 2^-p of the format. */
export const unitRoundoff = (fmt: Format): number => 2 ** -fmt.p;

/** Multiplier on the scene's ulp: the stated bound is 64 ulps of the scale. */
export const ULPS = 64;

export interface Tolerance {
  /** |t − t_exp| ≤ t */
  readonly t: number;
  /** each point component within this */
  readonly point: number;
  /** each normal component within this */
  readonly normal: number;
  /** bound on the position error along the ray, |Δt|·|D| */
  readonly along: number;
}

/**
 * The sphere's grazing band: |ρ| ≤ bandRho means the sign of the discriminant is within what
 * a careful (RTG-form) implementation can resolve: 64·u·(|L| + r)/r, u the unit roundoff.
 */
export function sphereBandRho(sol: SphereSolution): number {
  const x = sol.exact!;
  const r = Math.abs(roundDy(x.r));
  return ULPS * unitRoundoff(sol.fmt) * (sol.scale! / r);
}

/** Per-case tolerance for a sphere solution (the formulas are in vectors/README.md). */
export function sphereTolerance(sol: SphereSolution): Tolerance {
  const x = sol.exact!;
  const fmt = sol.fmt;
  const u = unitRoundoff(fmt);
  const r = roundDy(x.r);
  const S = sol.scale!;
  const band = sphereBandRho(sol);
  const rho = Math.abs(sol.rho!);
  // 64 ulps of the scale, widened as 1/√ρ near grazing (capped at ρ = 0 by the band).
  // r·B/√(ρ + B) written as √(64u·S·r)·√(B/(ρ + B)), which stays finite when B overflows.
  const share = band === Infinity ? 1 : band / (rho + band);
  // √(64u·S)·√r where 64u·S·r itself overflows (a radius near 1e300).
  const su = ULPS * u * S * r;
  const root = Number.isFinite(su) ? Math.sqrt(su) : Math.sqrt(ULPS * u * S) * Math.sqrt(r);
  const along = ULPS * ulp(S, fmt) + root * Math.sqrt(share);
  const hit = sol.result.hit ? sol.result : sol.overflowHit;
  const t = hit ? hit.t : 0;
  const oMax = Math.max(...x.src.origin.map(Math.abs));
  const dMax = Math.max(...x.src.direction.map(Math.abs));
  // Near the top of the range oMax + |t|·dMax itself may overflow: 4 ulps of the largest double.
  const far = Math.min(oMax + Math.abs(t) * dMax, Number.MAX_VALUE);
  const point = Math.min(along + 4 * ulp(far, fmt), Number.MAX_VALUE);
  const normal = (point + 4 * ulp(S, fmt)) / r + 8 * u;
  return { t: divByLength(along, x.src.direction), point, normal, along };
}

/**
 * Per-case tolerance for a plane solution. First-order error of t = numer/denom:
 * |Δnumer| ≲ u·Σ|n_i|(|P_i| + |O_i|), |Δdenom| ≲ u·Σ|n_i·D_i|, so
 * along = 64·(2u·Σ|n_i|(|P_i| + |O_i|) + 4·2^-1074 + |t|·(2u·Σ|n_i·D_i| + 4·2^-1074))·|D| / |n·D|
 * — 64 ulps of the scale for a ray that meets the plane squarely, widening as the dot products
 * cancel (near-parallel with an inexact n·D).
 */
export function planeTolerance(sol: PlaneSolution, tAbs?: number): Tolerance {
  const x = sol.exact!;
  const fmt = sol.fmt;
  const u = unitRoundoff(fmt);
  const dl = sol.dirLength!;
  // A nonzero n·D that rounds to 0 still bounds t: floor it at the smallest subnormal.
  const denom = x.denom.m === 0n ? 0 : Math.max(Math.abs(roundDy(x.denom)), Number.MIN_VALUE);
  // tAbs: the bound for a t of that size (the band at the top of t's range asks about ±max).
  // A t that rounds to ∞ is bounded as ±max (its band asks whether it is finite).
  const t =
    tAbs ??
    (x.denom.m === 0n ? 0 : Math.min(Math.abs(roundQuot(x.numer, x.denom)), Number.MAX_VALUE));
  const { normal: n, point: P, origin: O, direction: D } = x.src;
  // A zero n_i contributes nothing (also when |P_i| + |O_i| overflows: no 0·∞).
  const spread = n.reduce(
    (sum, ni, i) => (ni === 0 ? sum : sum + Math.abs(ni) * (Math.abs(P[i]!) + Math.abs(O[i]!))),
    0,
  );
  // Plus the underflow floor: each of the ~4 roundings may lose half the smallest subnormal.
  const tiny = 4 * Number.MIN_VALUE;
  const err = 2 * u * spread + tiny + t * (2 * u * absDot(n, D) + tiny);
  // t's bound first (|D| cancels from err·|D|/|n·D|, so it overflows only when t itself is huge).
  const rawT = denom > 0 ? (ULPS * err) / denom : 0;
  const tolT = Number.isFinite(rawT) ? rawT : Number.MAX_VALUE;
  const along = Math.min(tolT * dl, Number.MAX_VALUE);
  const oMax = Math.max(...x.src.origin.map(Math.abs));
  const dMax = Math.max(...x.src.direction.map(Math.abs));
  const far = Math.min(oMax + t * dMax, Number.MAX_VALUE);
  const point = Math.min(along + 4 * ulp(far, fmt), Number.MAX_VALUE);
  return { t: tolT, point, normal: 8 * u, along };
}

/**
 * Whether a plain float32 kernel (no rescaling) can be held to a scene: every nonzero finite
 * input magnitude in [2^-60, 2^60] (`inputs`: the scene's numbers before rounding to float32)
 * and, on the float32-rounded scene `sol`, the products a, b', c, r², a·r², |L|², |D|²·|L|²
 * in [2^-100, 2^100]. Outside, such a kernel may fairly answer invalid-input.
 */
export function float32Safe(
  inputs: readonly number[],
  sol: SphereSolution | PlaneSolution,
): boolean {
  const outside = (x: number): boolean =>
    Number.isFinite(x) && x !== 0 && (Math.abs(x) < 2 ** -60 || Math.abs(x) > 2 ** 60);
  if (inputs.some(outside)) return false;
  if (!sol.valid) return true;
  const inRange = (v: number): boolean =>
    v === 0 || (Math.abs(v) >= 2 ** -100 && Math.abs(v) <= 2 ** 100);
  if ('rho' in sol) {
    const x = sol.exact!;
    const q = [x.a, x.halfB, x.c, mul(x.r, x.r), mul(x.a, mul(x.r, x.r))].map((v) => roundDy(v));
    const S = sol.scale!;
    return [...q, S ** 2, sol.dirLength! ** 2 * S ** 2, roundDy(x.r)].every(inRange);
  }
  const p = sol as PlaneSolution;
  const im = p.intermediate!;
  return [im.denom, im.numer, p.scale! * p.dirLength!].every(inRange);
}

// ---------------------------------------------------------------------------------------------
// Ambiguity: where rounding may honestly decide either way

function allRepresentable(xs: readonly Dy[], fmt: Format): boolean {
  return xs.every((v) => representable(v, fmt));
}

/** Partial sums of a 3-term dot product (what an implementation rounds). */
function dotPartials(a: readonly Dy[], b: readonly Dy[]): Dy[] {
  const p0 = mul(a[0]!, b[0]!);
  const p1 = mul(a[1]!, b[1]!);
  const p2 = mul(a[2]!, b[2]!);
  return [p0, p1, p2, add(p0, p1), add(add(p0, p1), p2)];
}

/**
 * Whether every quantity the RTG and half-b formulas round is exactly representable, so any
 * careful implementation computes the classification-relevant values without error.
 */
export function sphereExactChain(x: SphereExact, fmt: Format): boolean {
  const base = [
    ...x.L,
    ...dotPartials(x.D, x.D),
    ...dotPartials(x.D, x.L),
    ...dotPartials(x.L, x.L),
    mul(x.r, x.r),
    x.c,
    mul(x.halfB, x.halfB),
    mul(x.a, x.c),
    x.disc,
  ];
  if (!allRepresentable(base, fmt)) return false;
  if (!quotRepresentable(x.halfB, x.a, fmt)) return false;
  const f = dy(roundQuot(x.halfB, x.a, fmt));
  const fD = x.D.map((d) => mul(f, d));
  const Lp = x.L.map((l, i) => sub(l, fD[i]!));
  const lp2 = dot(Lp, Lp);
  const rtg = [...fD, ...Lp, ...dotPartials(Lp, Lp), sub(mul(x.r, x.r), lp2)];
  if (!allRepresentable(rtg, fmt)) return false;
  if (x.disc.m < 0n) return true;
  const sq = exactSqrt(x.disc);
  if (!sq || !representable(sq, fmt)) return false;
  // q = −(b' + sign(b')·√disc); t0, t1 = q/a and c/q.
  const q = neg(add(x.halfB, x.halfB.m < 0n ? neg(sq) : sq));
  if (!representable(q, fmt)) return false;
  const roots = [add(neg(x.halfB), neg(sq)), add(neg(x.halfB), sq)];
  return roots.every((rt) => quotRepresentable(rt, x.a, fmt));
}

/**
 * sphereExactChain for the scene an implementation's rescaling computes: L and r divided by the
 * power of two near max(|L|, r), D by the one near |D| (exact), so a scene whose squares leave
 * the format's range (a radius of 2^969) is still judged on what the scaled arithmetic rounds.
 */
export function sphereScaledExactChain(x: SphereExact, fmt: Format): boolean {
  if (!allRepresentable(x.L, fmt)) return false;
  const L = x.L.map((l) => roundDy(l, fmt));
  const r = roundDy(x.r, fmt);
  const eL = exponentOf(Math.max(r, ...L.map(Math.abs)));
  const eD = exponentOf(Math.max(...x.src.direction.map(Math.abs)));
  const origin = L.map((l) => ldexp(l, -eL));
  const direction = x.src.direction.map((d) => ldexp(d, -eD));
  const radius = ldexp(r, -eL);
  // The scaling must itself be exact (no component scaled into the subnormals).
  const back = [...origin.map((l) => ldexp(l, eL)), ...direction.map((d) => ldexp(d, eD))];
  if (!back.every((v, i) => v === [...L, ...x.src.direction][i]) || ldexp(radius, eL) !== r) {
    return false;
  }
  const scaled = sphereExact({
    origin: origin as unknown as V3,
    direction: direction as unknown as V3,
    center: [0, 0, 0],
    radius,
    tMin: 0,
    tMax: Infinity,
  });
  return scaled !== null && sphereExactChain(scaled, fmt);
}

export function planeExactChain(x: PlaneExact, fmt: Format): boolean {
  const d = x.P.map((p, i) => sub(p, x.O[i]!));
  const qs = [...d, ...dotPartials(x.n, d), ...dotPartials(x.n, x.D)];
  if (!allRepresentable(qs, fmt)) return false;
  return x.denom.m === 0n || quotRepresentable(x.numer, x.denom, fmt);
}

export interface Analysis {
  readonly tolerance: Tolerance;
  /**
   * every rounded quantity is exact, so no rounding can change the classification (computed
   * only when a band, edge or frontFace question arose; undefined otherwise)
   */
  readonly exactChain: boolean | undefined;
  /** within the grazing band (sphere) or the near-parallel band (plane) */
  readonly band: boolean;
  /**
   * the classification itself is rounding noise (plane: inside the near-parallel band, where
   * the sign of n·D is not resolved): any valid result passes
   */
  readonly anyAcceptable: boolean;
  /** a root within the t tolerance of tMin or tMax */
  readonly rangeEdge: boolean;
  /** the other result a correct implementation may return, if any */
  readonly alternative?: Result;
  /** frontFace of the hit is within rounding of 0 = D·N */
  readonly frontFaceEither: boolean;
  /**
   * the hit's point lies within its tolerance of the top of the format's range (and is not
   * computed exactly): whether it overflows is rounding, so the hit and invalid-input both pass
   */
  readonly pointEdge: boolean;
  /**
   * sphere: the chosen root lies within its t tolerance of the format's overflow threshold (and
   * is not computed exactly): whether t rounds to ±∞ (behind / beyond) or stays finite (a hit
   * near ±max) is rounding, so both pass
   */
  readonly tEdge: boolean;
}

/**
 * Whether the hit's point may round either side of the format's overflow threshold in a careful
 * implementation: max_i |P_i| within the point tolerance of it, unless t and every t·D_i are
 * exact (then the computed O_i + t·D_i is one correctly rounded addition, as the oracle's).
 */
function pointEdge(
  p: ExactPoint,
  t: number,
  src: { origin: V3; direction: V3 },
  tolPoint: number,
  fmt: Format,
  tExact: () => boolean,
): boolean {
  const T = overflowThreshold(fmt);
  const bound = Math.max(
    ...src.origin.map((o, i) => Math.abs(o) + Math.abs(t) * Math.abs(src.direction[i]!)),
  );
  // The quick bound is within a factor 2 of max|P_i|: far below the threshold, nothing to ask.
  if (bound + 2 * tolPoint < 2 ** fmt.emax) return false;
  const tol = dy(tolPoint);
  const lo = cmp(T, tol) > 0 ? sub(T, tol) : ZERO;
  if (!pointReaches(p, lo) || pointReaches(p, add(T, tol))) return false;
  const tD = src.direction.map((d) => mul(dy(t), dy(d)));
  return !(tExact() && allRepresentable(tD, fmt));
}

/** sign(root − K) exactly, for the root (−b' + s√disc)/a (a > 0) and an exact K. */
function rootCmp(x: SphereExact, root: Root, K: Dy): -1 | 0 | 1 {
  return signSqrtExpr(sub(neg(x.halfB), mul(K, x.a)), dyInt(root.s), x.disc);
}

/**
 * The low end of the window T − tol at the top of t's range, but no lower than T/2: a bound
 * that wide says nothing about overflow (t = 1e6 is not near it).
 */
function edgeFloor(T: Dy, tol: Dy): Dy {
  const half: Dy = { m: T.m, e: T.e - 1 };
  const lo = sub(T, tol);
  return cmp(lo, half) > 0 ? lo : half;
}

/** Whether |root| lies within tol of the format's overflow threshold T (where t rounds to ±∞). */
function rootNearOverflow(x: SphereExact, root: Root, tol: number, fmt: Format): boolean {
  const tv = rootValue(x, root, fmt);
  // Far below the threshold (the quick test in doubles, with a factor-2 margin): nothing to ask.
  if (Math.abs(tv) + 2 * tol < 2 ** fmt.emax) return false;
  const T = overflowThreshold(fmt);
  const d = dy(Math.min(tol, Number.MAX_VALUE));
  const lo = edgeFloor(T, d);
  const hi = add(T, d);
  const up = rootCmp(x, root, lo) >= 0 && rootCmp(x, root, hi) <= 0;
  return up || (rootCmp(x, root, neg(lo)) <= 0 && rootCmp(x, root, neg(hi)) >= 0);
}

/**
 * The other answer at the edge where the chosen root's t overflows: for a finite t (a hit, or
 * invalid-input for its point) the miss an overflowing t gives; for that miss, the hit at ±max
 * (invalid-input if its point rounds to ±∞).
 */
function tEdgeAlternative(sol: SphereSolution, x: SphereExact, root: Root): Result {
  const hit = sol.result.hit ? sol.result : sol.overflowHit;
  if (hit) return lostT(hit.t);
  const fmt = sol.fmt;
  if (sphereOverflows(x, root, fmt)) return INVALID;
  const t = sol.result.reason === 'behind' ? -formatMax(fmt) : formatMax(fmt);
  return { ...sphereHit(x, root, fmt, sol.detail ?? 'full'), t };
}

/** The other answer at the overflow edge: invalid-input for a hit, the hit for invalid-input. */
function pointEdgeAlternative(sol: SphereSolution | PlaneSolution): Result {
  return sol.result.hit ? INVALID : sol.overflowHit!;
}

const sameResult = (a: Result, b: Result): boolean =>
  a.reason === b.reason && (!a.hit || !b.hit || Object.is(a.t, b.t));

/** Ranges with one bound moved just past a nearby root, so that root changes sides. */
function shiftedRanges(
  tMin: number,
  tMax: number,
  roots: readonly number[],
  tolT: number,
): { tMin: number; tMax: number }[] {
  const out: { tMin: number; tMax: number }[] = [];
  // Both directions: the rounded root may sit exactly on the bound.
  for (const t of roots) {
    if (Number.isFinite(tMin) && Math.abs(t - tMin) <= tolT) {
      out.push({ tMin: t + 2 * tolT, tMax }, { tMin: t - 2 * tolT, tMax });
    }
    if (Number.isFinite(tMax) && Math.abs(t - tMax) <= tolT) {
      out.push({ tMin, tMax: t - 2 * tolT }, { tMin, tMax: t + 2 * tolT });
    }
  }
  return out.filter((r) => r.tMin <= r.tMax);
}

export function analyzeSphere(sol: SphereSolution): Analysis | null {
  if (!sol.valid) return null;
  const x = sol.exact!;
  const fmt = sol.fmt;
  const tolerance = sphereTolerance(sol);
  const bandRho = sphereBandRho(sol);
  const rho = Math.abs(sol.rho!);
  // The roots (the double root −b'/a when grazing below zero) that sit near a bound.
  const nearBand = rho <= bandRho;
  const roots: number[] = [];
  if (sign(x.disc) >= 0) roots.push(sol.intermediate!.t0!, sol.intermediate!.t1!);
  else if (nearBand) roots.push(roundQuot(neg(x.halfB), x.a));
  // A root that rounds to ±∞ may still lie within the tolerance of a bound near ±max: decided
  // exactly, and then it counts as on that bound.
  const tolDy = dy(Math.min(tolerance.t, Number.MAX_VALUE));
  const near = roots.map((t, i) => {
    if (Number.isFinite(t) || sign(x.disc) < 0) return t;
    const root: Root = { s: i === 0 ? -1 : 1 };
    const bound = [x.tMin, x.tMax].find(
      (m) =>
        Number.isFinite(m) &&
        rootCmp(x, root, sub(dy(m), tolDy)) >= 0 &&
        rootCmp(x, root, add(dy(m), tolDy)) <= 0,
    );
    return bound ?? t;
  });
  const edges = shiftedRanges(x.tMin, x.tMax, near, tolerance.t);
  const ffNear = sol.result.hit && Math.sqrt(rho) <= 2 * tolerance.normal;
  // The exact-chain test is costly: only run it when some rounding question arose.
  const exactChain = nearBand || edges.length > 0 || ffNear ? sphereExactChain(x, fmt) : undefined;
  const band = !exactChain && nearBand;
  let alternative: Result | undefined;
  if (band) {
    alternative = classifySphere(x, fmt, sign(x.disc) >= 0 ? -1 : 0, sol.detail).result;
  }
  let rangeEdge = false;
  if (!exactChain) {
    for (const nr of edges) {
      rangeEdge = true;
      if (!alternative) {
        const alt = classifySphere({ ...x, ...nr }, fmt, sign(x.disc), sol.detail).result;
        if (!sameResult(alt, sol.result)) alternative = alt;
      }
    }
  }
  if (alternative && sameResult(alternative, sol.result)) alternative = undefined;
  const hit = sol.result.hit ? sol.result : sol.overflowHit;
  const chosen: Root = { s: sol.chosen === 't0' ? -1 : 1 };
  let exact: boolean | undefined;
  const exactOnce = () =>
    (exact ??= (exactChain ?? sphereExactChain(x, fmt)) || sphereScaledExactChain(x, fmt));
  const edge =
    hit !== undefined &&
    pointEdge(sphereExactPoint(x, chosen), hit.t, x.src, tolerance.point, fmt, exactOnce);
  if (edge && !alternative) alternative = pointEdgeAlternative(sol);
  // The chosen root at the top of the range of t: finite or ±∞ is rounding, unless exact.
  const tEdge =
    sol.chosen !== undefined && rootNearOverflow(x, chosen, tolerance.t, fmt) && !exactOnce();
  if (tEdge && !alternative) alternative = tEdgeAlternative(sol, x, chosen);
  // A grazing hit (expected or alternative) has D·N near 0: its frontFace is rounding.
  const frontFaceEither = (ffNear && !exactChain) || (band && alternative?.hit === true);
  return {
    tolerance,
    exactChain,
    band,
    anyAcceptable: false,
    rangeEdge,
    ...(alternative ? { alternative } : {}),
    frontFaceEither,
    pointEdge: edge,
    tEdge,
  };
}

export function analyzePlane(sol: PlaneSolution): Analysis | null {
  if (!sol.valid) return null;
  const x = sol.exact!;
  const fmt = sol.fmt;
  const tolerance = planeTolerance(sol);
  const u = unitRoundoff(fmt);
  // n·D is computed with error ≲ 3u·Σ|n_i·D_i|: below 8u of that its sign is rounding.
  const nearBand = Math.abs(roundDy(x.denom)) <= 8 * u * absDot(x.src.normal, x.src.direction);
  const denomExact = nearBand ? allRepresentable(dotPartials(x.n, x.D), fmt) : true;
  const band = nearBand && !denomExact;
  let alternative: Result | undefined;
  // Inside the band the sign of n·D is noise: parallel is the contract's near-parallel answer.
  if (band && sol.result.reason !== 'parallel') {
    alternative = { hit: false, reason: 'parallel' };
  }
  const t = sol.intermediate!.t;
  const edges =
    t !== undefined && Number.isFinite(t) ? shiftedRanges(x.tMin, x.tMax, [t], tolerance.t) : [];
  // The exact-chain test is costly: only run it when some rounding question arose.
  const exactChain = edges.length > 0 || band ? planeExactChain(x, fmt) : undefined;
  let rangeEdge = false;
  if (!exactChain) {
    for (const nr of edges) {
      rangeEdge = true;
      if (!alternative) {
        const alt = classifyPlane({ ...x, ...nr }, fmt, sol.detail);
        if (!sameResult(alt, sol.result)) alternative = alt;
      }
    }
  }
  const hit = sol.result.hit ? sol.result : sol.overflowHit;
  const edge =
    hit !== undefined &&
    pointEdge(
      planeExactPoint(x),
      hit.t,
      x.src,
      tolerance.point,
      fmt,
      () => exactChain ?? planeExactChain(x, fmt),
    );
  if (edge && !alternative) alternative = pointEdgeAlternative(sol);
  // t within its tolerance (taken at |t| = max) of the overflow threshold: finite or ±∞, and so
  // a finite-t answer or parallel, is rounding, unless every step is exact.
  const tEdge =
    x.denom.m !== 0n &&
    planeNearOverflow(x, planeTolerance(sol, formatMax(fmt)).t, fmt) &&
    !(exactChain ?? planeExactChain(x, fmt));
  if (tEdge && !alternative) {
    const lost = !Number.isFinite(roundQuot(x.numer, x.denom, fmt));
    alternative = lost
      ? classifyPlaneFull(x, fmt, sol.detail ?? 'full', true).result
      : { hit: false, reason: 'parallel' };
  }
  const frontFaceEither = sol.result.hit && band;
  return {
    tolerance,
    exactChain,
    band,
    anyAcceptable: band,
    rangeEdge,
    ...(alternative ? { alternative } : {}),
    frontFaceEither,
    pointEdge: edge,
    tEdge,
  };
}

/** Whether |numer/denom| lies within tol of the format's overflow threshold, decided exactly. */
function planeNearOverflow(x: PlaneExact, tol: number, fmt: Format): boolean {
  const tv = roundQuot(x.numer, x.denom, fmt);
  if (Math.abs(tv) + 2 * tol < 2 ** fmt.emax) return false;
  const T = overflowThreshold(fmt);
  const d = dy(Math.min(tol, Number.MAX_VALUE));
  const lo = edgeFloor(T, d);
  const hi = add(T, d);
  // sign(numer/denom − K) = sign(denom)·sign(numer − K·denom)
  const s = sign(x.denom);
  const above = (K: Dy) => s * sign(sub(x.numer, mul(K, x.denom)));
  return (above(lo) >= 0 && above(hi) <= 0) || (above(neg(lo)) <= 0 && above(neg(hi)) >= 0);
}
