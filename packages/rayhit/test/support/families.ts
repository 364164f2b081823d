// Scene generators (fast-check arbitraries) for the property, metamorphic and textbook tests:
// one per hard family named in the issue. Every scene is plain doubles; the oracle decides
// what the right answer is, so a generator only has to aim near the interesting region.
import fc from 'fast-check';
import {
  solvePlane,
  solveSphere,
  type PlaneInput,
  type SphereInput,
  type V3,
} from '../../../../vectors/oracle.js';

/** The seed of every random sweep: RAYHIT_SEED to replay, else a fresh one (always printed). */
export const SEED = Number(process.env.RAYHIT_SEED ?? Math.floor(Math.random() * 2 ** 31));

/** 10^k from its decimal text (correctly rounded, unlike Math.pow). */
export const pow10 = (k: number): number => Number(`1e${k}`);

const add3 = (a: V3, b: V3): V3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const sub3 = (a: V3, b: V3): V3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const scale3 = (a: V3, s: number): V3 => [a[0] * s, a[1] * s, a[2] * s];
const dot3 = (a: V3, b: V3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross3 = (a: V3, b: V3): V3 => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
const unit3 = (a: V3): V3 => scale3(a, 1 / Math.sqrt(dot3(a, a)));

/**
 * Uniform in [lo, hi] at 2^-40 resolution, unbiased. fc.double alone is spread evenly over the
 * exponents (most of its values are below 1e-150), so typical scenes need this.
 */
export const uniform = (lo: number, hi: number) =>
  fc.noBias(fc.integer({ min: 0, max: 2 ** 40 })).map((i) => lo + (hi - lo) * (i / 2 ** 40));

/** Mostly uniform coordinates, with a fifth of fast-check's edge-seeking doubles mixed in. */
const coord = (m: number) =>
  fc.oneof(
    { weight: 4, arbitrary: uniform(-m, m) },
    { weight: 1, arbitrary: fc.double({ min: -m, max: m, noNaN: true, noDefaultInfinity: true }) },
  );
const vec = (m: number) => fc.tuple(coord(m), coord(m), coord(m)) as fc.Arbitrary<V3>;

/** A unit vector (from a nonzero cube sample). */
const unit = vec(1)
  .filter((v) => dot3(v, v) > 1e-4)
  .map(unit3);

/** A unit vector perpendicular to w, chosen by a second sample. */
function perpendicular(w: V3, s: V3): V3 {
  let p = cross3(w, s);
  if (dot3(p, p) < 1e-8) p = cross3(w, Math.abs(w[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0]);
  return unit3(p);
}

/** 10^k·m with k an integer in [lo, hi] and m in [1, 10): log-uniform magnitudes. */
const magnitude = (lo: number, hi: number) =>
  fc.tuple(fc.integer({ min: lo, max: hi }), uniform(1, 9.999)).map(([k, m]) => m * pow10(k));

const range0: Pick<SphereInput, 'tMin' | 'tMax'> = { tMin: 0, tMax: Infinity };

export interface Family<T> {
  readonly name: string;
  readonly runs: number;
  readonly arb: fc.Arbitrary<T>;
}

// ---------------------------------------------------------------------------------------------
// Spheres

const sphereRandom: fc.Arbitrary<SphereInput> = fc
  .record({
    o: vec(100),
    d: vec(1).filter((v) => dot3(v, v) > 1e-6),
    c: vec(100),
    r: fc.oneof(uniform(0.01, 60), magnitude(-2, 1)),
    tMin: fc.oneof(fc.constant(0), uniform(-50, 50)),
    tMax: fc.oneof(fc.constant(Infinity), uniform(0, 500)),
    // Half the rays aim at a point within 1.2 r of the centre, so about half of them hit.
    aim: fc.option(vec(1.2), { freq: 2 }),
  })
  .filter((s) => s.tMin <= s.tMax)
  .map((s) => {
    const target = s.aim ? add3(s.c, scale3(s.aim, s.r)) : null;
    const d = target ? sub3(target, s.o) : s.d;
    return {
      origin: s.o,
      direction: dot3(d, d) > 0 ? d : s.d,
      center: s.c,
      radius: s.r,
      tMin: s.tMin,
      tMax: s.tMax,
    };
  });

/** A line at h = r·f from the centre, starting `dist` back along a random direction. */
function aimed(c: V3, r: number, dist: number, w: V3, s: V3, f: number, dScale = 1): SphereInput {
  const p = perpendicular(w, s);
  const origin = add3(sub3(c, scale3(w, dist)), scale3(p, r * f));
  return { origin, direction: scale3(w, dScale), center: c, radius: r, ...range0 };
}

const sphereFar: fc.Arbitrary<SphereInput> = fc
  .record({
    c: vec(1000),
    r: magnitude(-3, 2),
    ratio: magnitude(2, 7), // distance / radius: 1e2 … 1e8
    w: unit,
    s: vec(1),
    f: uniform(0, 1.5),
  })
  .map(({ c, r, ratio, w, s, f }) => aimed(c, r, r * ratio, w, s, f));

const sphereInside: fc.Arbitrary<SphereInput> = fc
  .record({
    c: vec(100),
    r: magnitude(-2, 2),
    u: unit,
    k: uniform(0, 0.999),
    d: vec(1).filter((v) => dot3(v, v) > 1e-6),
  })
  .map(({ c, r, u, k, d }) => ({
    origin: add3(c, scale3(u, r * k)),
    direction: d,
    center: c,
    radius: r,
    ...range0,
  }));

/**
 * Origin exactly on the surface: L is an integer vector with |L| an integer (Euler's
 * parametrisation of Pythagorean quadruples), scaled by a power of two, and the centre has
 * few enough bits that O = C + L is exact.
 */
const sphereOnSurface: fc.Arbitrary<SphereInput> = fc
  .record({
    m: fc.integer({ min: -40, max: 40 }),
    n: fc.integer({ min: -40, max: 40 }),
    p: fc.integer({ min: -40, max: 40 }),
    q: fc.integer({ min: -40, max: 40 }),
    e: fc.integer({ min: -20, max: 20 }),
    c: fc.tuple(
      fc.integer({ min: -1000, max: 1000 }),
      fc.integer({ min: -1000, max: 1000 }),
      fc.integer({ min: -1000, max: 1000 }),
    ),
    d: vec(1).filter((v) => dot3(v, v) > 1e-6),
    tMin: fc.oneof(fc.constant(0), fc.constant(1e-9), magnitude(-12, -3)),
  })
  .filter(({ m, n, p, q }) => m * m + n * n + p * p + q * q > 0)
  .map(({ m, n, p, q, e, c, d, tMin }) => {
    const s = 2 ** e;
    const L: V3 = [
      (m * m + n * n - p * p - q * q) * s,
      2 * (m * q + n * p) * s,
      2 * (n * q - m * p) * s,
    ];
    const r = (m * m + n * n + p * p + q * q) * s;
    const C: V3 = [c[0] * s, c[1] * s, c[2] * s];
    return { origin: add3(C, L), direction: d, center: C, radius: r, tMin, tMax: Infinity };
  });

const sphereGrazing: fc.Arbitrary<SphereInput> = fc
  .record({
    c: vec(100),
    r: magnitude(-2, 2),
    ratio: magnitude(0, 8),
    w: unit,
    s: vec(1),
    k: fc.integer({ min: 1, max: 16 }),
    m: uniform(1, 9.99),
    side: fc.constantFrom(-1, 1),
  })
  .map(({ c, r, ratio, w, s, k, m, side }) =>
    aimed(c, r, r * (1 + ratio), w, s, 1 + side * m * pow10(-k)),
  );

const sphereUnnormalized: fc.Arbitrary<SphereInput> = fc
  .record({ base: sphereRandom, ds: magnitude(-9, 8) })
  .map(({ base, ds }) => ({ ...base, direction: scale3(unit3(base.direction), ds), ...range0 }));

/** Whole scenes at 1e-150 … 1e150; sometimes the direction too, sometimes only it. */
const sphereMagnitudes: fc.Arbitrary<SphereInput> = fc
  .record({
    base: sphereRandom,
    k: fc.integer({ min: -149, max: 148 }),
    mode: fc.constantFrom('scene', 'direction', 'all'),
  })
  .map(({ base, k, mode }) => {
    const s = pow10(k);
    const sc = mode !== 'direction';
    const sd = mode !== 'scene';
    return {
      origin: sc ? scale3(base.origin, s) : base.origin,
      direction: sd ? scale3(base.direction, s) : base.direction,
      center: sc ? scale3(base.center, s) : base.center,
      radius: sc ? base.radius * s : base.radius,
      ...range0,
    };
  });

const buf = new DataView(new ArrayBuffer(8));

/** The adjacent double above (dir = 1) or below (dir = -1) a finite x. */
export function nextAfter(x: number, dir: 1 | -1): number {
  if (x === 0) return dir * Number.MIN_VALUE;
  buf.setFloat64(0, x);
  const bits = buf.getBigUint64(0);
  buf.setBigUint64(0, x > 0 === dir > 0 ? bits + 1n : bits - 1n);
  return buf.getFloat64(0);
}

type EdgeMode =
  | 'tMin=t'
  | 'tMax=t'
  | 'tMin=tMax=t'
  | 'tMin=up(t)'
  | 'tMax=down(t)'
  | 'tMin=down(t)'
  | 'tMax=up(t)';
const EDGE_MODES: readonly EdgeMode[] = [
  'tMin=t',
  'tMax=t',
  'tMin=tMax=t',
  'tMin=up(t)',
  'tMax=down(t)',
  'tMin=down(t)',
  'tMax=up(t)',
];

/** A range with one bound on (or one double next to) the rounded root t. */
function edgeRange(t: number, mode: EdgeMode): { tMin: number; tMax: number } {
  switch (mode) {
    case 'tMin=t':
      return { tMin: t, tMax: Infinity };
    case 'tMax=t':
      return { tMin: -Infinity, tMax: t };
    case 'tMin=tMax=t':
      return { tMin: t, tMax: t };
    case 'tMin=up(t)':
      return { tMin: nextAfter(t, 1), tMax: Infinity };
    case 'tMax=down(t)':
      return { tMin: -Infinity, tMax: nextAfter(t, -1) };
    case 'tMin=down(t)':
      return { tMin: nextAfter(t, -1), tMax: Infinity };
    case 'tMax=up(t)':
      return { tMin: -Infinity, tMax: nextAfter(t, 1) };
  }
}

/** tMin/tMax on a root: the oracle's rounded t0 or t1 (the range rule is closed). */
const sphereEdges: fc.Arbitrary<SphereInput> = fc
  .record({
    base: fc.oneof(sphereRandom, sphereInside, sphereOnSurface),
    which: fc.constantFrom('t0', 't1') as fc.Arbitrary<'t0' | 't1'>,
    mode: fc.constantFrom(...EDGE_MODES),
  })
  .map(({ base: raw, which, mode }) => {
    const base = clampSphere(raw);
    const im = solveSphere({ ...base, ...range0 }, undefined, 't').intermediate;
    const t = im?.[which];
    if (t === undefined || !Number.isFinite(t)) return base;
    return { ...base, ...edgeRange(t, mode) };
  });

const planeEdgesOf = (base: fc.Arbitrary<PlaneInput>): fc.Arbitrary<PlaneInput> =>
  fc.record({ base, mode: fc.constantFrom(...EDGE_MODES) }).map(({ base: raw, mode }) => {
    const base = clampPlane(raw);
    const t = solvePlane({ ...base, ...range0 }, undefined, 't').intermediate?.t;
    if (t === undefined || !Number.isFinite(t)) return base;
    return { ...base, ...edgeRange(t, mode) };
  });

/** The contract's domain: nonzero magnitudes in [1e-150, 1e150] must be exactly right. */
export const DOMAIN_MIN = 1e-150;
export const DOMAIN_MAX = 1e150;

const clampNum = (x: number): number =>
  x === 0 || !Number.isFinite(x)
    ? x
    : Math.abs(x) < DOMAIN_MIN
      ? 0
      : Math.abs(x) > DOMAIN_MAX
        ? Math.sign(x) * DOMAIN_MAX
        : x;
const clampV = (v: V3): V3 => [clampNum(v[0]), clampNum(v[1]), clampNum(v[2])];

/** Moves every input into the domain (tiny → 0, huge → ±1e150). */
export const clampSphere = (s: SphereInput): SphereInput => ({
  ...s,
  origin: clampV(s.origin),
  direction: clampV(s.direction),
  center: clampV(s.center),
  radius: clampNum(s.radius),
});

export const clampPlane = (p: PlaneInput): PlaneInput => ({
  ...p,
  origin: clampV(p.origin),
  direction: clampV(p.direction),
  point: clampV(p.point),
  normal: clampV(p.normal),
});

/** Whether every nonzero input magnitude lies in [1e-150, 1e150]. */
export function inDomain(values: readonly number[]): boolean {
  return values.every((x) => x === 0 || (Math.abs(x) >= DOMAIN_MIN && Math.abs(x) <= DOMAIN_MAX));
}

const anyDouble = fc.double({ noNaN: true, noDefaultInfinity: true });
const anyVec = fc.tuple(anyDouble, anyDouble, anyDouble) as fc.Arbitrary<V3>;

/** Any finite doubles at all, subnormals and 1e308 included: correct or invalid-input there. */
export const sphereAnywhere: fc.Arbitrary<SphereInput> = fc
  .record({ o: anyVec, d: anyVec, c: anyVec, r: anyDouble })
  .map(({ o, d, c, r }) => ({ origin: o, direction: d, center: c, radius: r, ...range0 }));

export const planeAnywhere: fc.Arbitrary<PlaneInput> = fc
  .record({ o: anyVec, d: anyVec, p: anyVec, n: anyVec })
  .map(({ o, d, p, n }) => ({ origin: o, direction: d, point: p, normal: n, ...range0 }));

export const SPHERE_FAMILIES: readonly Family<SphereInput>[] = [
  { name: 'random', runs: 25_000, arb: sphereRandom },
  { name: 'far (d/r 1e2…1e8)', runs: 15_000, arb: sphereFar },
  { name: 'origin inside', runs: 10_000, arb: sphereInside },
  { name: 'origin on surface', runs: 10_000, arb: sphereOnSurface },
  { name: 'grazing', runs: 15_000, arb: sphereGrazing },
  { name: 'unnormalised |D|', runs: 10_000, arb: sphereUnnormalized },
  { name: 'magnitudes 1e±150', runs: 10_000, arb: sphereMagnitudes },
  { name: 'tMin/tMax edges', runs: 10_000, arb: sphereEdges },
].map((f) => ({ ...f, arb: f.arb.map(clampSphere) }));

// ---------------------------------------------------------------------------------------------
// Planes

const planeRandom: fc.Arbitrary<PlaneInput> = fc
  .record({
    o: vec(100),
    d: vec(1).filter((v) => dot3(v, v) > 1e-6),
    p: vec(100),
    n: vec(10).filter((v) => dot3(v, v) > 1e-6),
    tMin: fc.oneof(fc.constant(0), uniform(-50, 50)),
    tMax: fc.oneof(fc.constant(Infinity), uniform(0, 500)),
  })
  .filter((s) => s.tMin <= s.tMax)
  .map((s) => ({
    origin: s.o,
    direction: s.d,
    point: s.p,
    normal: s.n,
    tMin: s.tMin,
    tMax: s.tMax,
  }));

/** Direction q + ε·n with q in the plane: cosine ~ε, ε = 10^-1 … 10^-17, or exactly parallel. */
const planeNearParallel: fc.Arbitrary<PlaneInput> = fc
  .record({
    o: vec(100),
    p: vec(100),
    n: unit,
    s: vec(1),
    k: fc.integer({ min: 1, max: 17 }),
    m: uniform(-9.99, 9.99),
    axis: fc.boolean(),
  })
  .map(({ o, p, n, s, k, m, axis }) => {
    // Axis-aligned normals make n·D exact, so the tiny denominator is known exactly.
    const nn: V3 = axis ? [0, 0, 1] : n;
    const q = perpendicular(nn, s);
    const qq: V3 = axis ? [q[0], q[1], 0] : q;
    return {
      origin: o,
      direction: add3(qq, scale3(nn, m * pow10(-k))),
      point: p,
      normal: nn,
      ...range0,
    };
  });

/** Integer normals with D or (O − P₀) built by cross products: exactly parallel / on the plane. */
const planeExactDegenerate: fc.Arbitrary<PlaneInput> = fc
  .record({
    n: fc.tuple(
      fc.integer({ min: -9, max: 9 }),
      fc.integer({ min: -9, max: 9 }),
      fc.integer({ min: -9, max: 9 }),
    ),
    k1: fc.tuple(
      fc.integer({ min: -9, max: 9 }),
      fc.integer({ min: -9, max: 9 }),
      fc.integer({ min: -9, max: 9 }),
    ),
    k2: fc.tuple(
      fc.integer({ min: -9, max: 9 }),
      fc.integer({ min: -9, max: 9 }),
      fc.integer({ min: -9, max: 9 }),
    ),
    p: fc.tuple(
      fc.integer({ min: -1000, max: 1000 }),
      fc.integer({ min: -1000, max: 1000 }),
      fc.integer({ min: -1000, max: 1000 }),
    ),
    off: fc.integer({ min: -5, max: 5 }),
    mode: fc.constantFrom('parallel', 'on-plane', 'both'),
    d: vec(1).filter((v) => dot3(v, v) > 1e-6),
  })
  .filter(
    ({ n, k1, k2 }) =>
      dot3(n, n) > 0 &&
      dot3(cross3(n, k1), cross3(n, k1)) > 0 &&
      dot3(cross3(n, k2), cross3(n, k2)) > 0,
  )
  .map(({ n, k1, k2, p, off, mode, d }) => {
    const inPlaneD = cross3(n, k1);
    const w = cross3(n, k2);
    const onPlane = mode !== 'parallel';
    const origin = onPlane
      ? add3(p as V3, w)
      : add3(add3(p as V3, w), scale3(n as V3, off === 0 ? 1 : off));
    const direction = mode === 'on-plane' ? d : inPlaneD;
    return { origin, direction, point: p as V3, normal: n as V3, ...range0 };
  });

const planeUnnormalized: fc.Arbitrary<PlaneInput> = fc
  .record({ base: planeRandom, ds: magnitude(-9, 8) })
  .map(({ base, ds }) => ({ ...base, direction: scale3(unit3(base.direction), ds), ...range0 }));

const planeMagnitudes: fc.Arbitrary<PlaneInput> = fc
  .record({
    base: planeRandom,
    k: fc.integer({ min: -149, max: 148 }),
    mode: fc.constantFrom('scene', 'direction', 'normal', 'all'),
  })
  .map(({ base, k, mode }) => {
    const s = pow10(k);
    const sc = mode === 'scene' || mode === 'all';
    return {
      origin: sc ? scale3(base.origin, s) : base.origin,
      direction:
        mode === 'direction' || mode === 'all' ? scale3(base.direction, s) : base.direction,
      point: sc ? scale3(base.point, s) : base.point,
      normal: mode === 'normal' || mode === 'all' ? scale3(base.normal, s) : base.normal,
      ...range0,
    };
  });

export const PLANE_FAMILIES: readonly Family<PlaneInput>[] = [
  { name: 'random', runs: 30_000, arb: planeRandom },
  { name: 'near-parallel', runs: 25_000, arb: planeNearParallel },
  { name: 'parallel / on-plane exact', runs: 10_000, arb: planeExactDegenerate },
  { name: 'unnormalised |D|', runs: 10_000, arb: planeUnnormalized },
  { name: 'magnitudes 1e±150', runs: 10_000, arb: planeMagnitudes },
  { name: 'tMin/tMax edges', runs: 15_000, arb: planeEdgesOf(planeRandom) },
].map((f) => ({ ...f, arb: f.arb.map(clampPlane) }));

export const arbitraries = {
  sphereRandom,
  sphereFar,
  sphereInside,
  sphereOnSurface,
  sphereGrazing,
  sphereUnnormalized,
  sphereMagnitudes,
  sphereEdges,
  planeRandom,
  planeNearParallel,
  planeExactDegenerate,
  planeUnnormalized,
  planeMagnitudes,
};
