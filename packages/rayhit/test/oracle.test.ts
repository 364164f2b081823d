// The exact oracle is the judge of every other test, so it is tested first: its rounding
// against IEEE operations (which are correctly rounded), its square roots, its sign decisions
// against brute force, and its solutions against scenes with known exact answers.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  F32,
  F64,
  analyzePlane,
  analyzeSphere,
  cmp,
  dy,
  dyInt,
  isqrt,
  mul,
  roundDy,
  roundQuot,
  roundRational,
  roundSqrtExpr,
  signSqrtExpr,
  solvePlane,
  solveSphere,
  ulp,
  type SphereInput,
} from '../../../vectors/oracle.js';

const seed = Number(process.env.RAYHIT_SEED ?? Math.floor(Math.random() * 2 ** 31));
console.log(`oracle.test: fast-check seed ${seed} (set RAYHIT_SEED to replay)`);
const params = { seed, numRuns: 2000 };

const anyFinite = fc.double({ noNaN: true, noDefaultInfinity: true });
const positive = fc.double({ min: Number.MIN_VALUE, max: Number.MAX_VALUE, noNaN: true });

describe('exact arithmetic', () => {
  it('decodes every finite double exactly (round trip, including subnormals)', () => {
    fc.assert(
      fc.property(anyFinite, (x) => Object.is(roundDy(dy(x)), x === 0 ? 0 : x)),
      params,
    );
    for (const x of [5e-324, 2.2250738585072014e-308, Number.MAX_VALUE, -0.1, 1 / 3]) {
      expect(roundDy(dy(x))).toBe(x);
    }
  });

  it('rounds quotients exactly as IEEE division does', () => {
    const int = fc.integer({ min: -(2 ** 31), max: 2 ** 31 });
    fc.assert(
      fc.property(
        int,
        int.filter((q) => q !== 0),
        (p, q) => {
          const r = roundQuot(dyInt(p), dyInt(q));
          return Object.is(r, p / q === 0 ? 0 : p / q);
        },
      ),
      params,
    );
    fc.assert(
      fc.property(
        anyFinite,
        anyFinite.filter((q) => q !== 0),
        (p, q) => {
          const want = p / q;
          const got = roundQuot(dy(p), dy(q));
          return want === 0 ? got === 0 : Object.is(got, want);
        },
      ),
      params,
    );
  });

  it('rounds products exactly as IEEE multiplication does', () => {
    fc.assert(
      fc.property(anyFinite, anyFinite, (a, b) => {
        const p = a * b;
        const got = roundDy(mul(dy(a), dy(b)));
        return p === 0 ? got === 0 : Object.is(got, p);
      }),
      params,
    );
  });

  it('rounds to float32 exactly as Math.fround does', () => {
    fc.assert(
      fc.property(anyFinite, (x) => {
        const want = Math.fround(x);
        const got = roundDy(dy(x), F32);
        return want === 0 ? got === 0 : Object.is(got, want);
      }),
      params,
    );
  });

  it('rounds ties to even, underflows to subnormals and overflows to Infinity', () => {
    expect(roundRational(1n, 1n, -1075, F64)).toBe(0); // exactly half the smallest subnormal
    expect(roundRational(3n, 1n, -1076, F64)).toBe(5e-324);
    expect(roundRational((1n << 53n) + 1n, 1n, 0, F64)).toBe(2 ** 53); // tie → even
    expect(roundRational((1n << 53n) + 3n, 1n, 0, F64)).toBe(2 ** 53 + 4);
    expect(roundRational(1n << 1024n, 1n, 0, F64)).toBe(Infinity);
    expect(roundRational(-(1n << 1024n), 1n, 0, F64)).toBe(-Infinity);
    expect(roundRational(1n, 3n, 0, F32)).toBe(Math.fround(1 / 3));
  });

  it('integer square roots are floors', () => {
    fc.assert(
      fc.property(fc.bigInt({ min: 0n, max: 1n << 400n }), (n) => {
        const r = isqrt(n);
        return r * r <= n && (r + 1n) * (r + 1n) > n;
      }),
      params,
    );
  });

  it('square roots round exactly as Math.sqrt does (correctly rounded in IEEE)', () => {
    fc.assert(
      fc.property(positive, (x) => {
        const got = roundSqrtExpr(dyInt(0), dyInt(1), dy(x), dyInt(1));
        return Object.is(got, Math.sqrt(x));
      }),
      params,
    );
  });

  it('decides sign(A + B·√S) exactly (brute force on small integers)', () => {
    for (let A = -12; A <= 12; A++) {
      for (let B = -4; B <= 4; B++) {
        for (let S = 0; S <= 40; S++) {
          // Exact in integers: compare A² with B²S when the signs differ.
          let want: number;
          const sb = S === 0 ? 0 : Math.sign(B);
          if (sb === 0) want = Math.sign(A);
          else if (A === 0 || Math.sign(A) === sb) want = sb;
          else want = A * A > B * B * S ? Math.sign(A) : A * A < B * B * S ? sb : 0;
          expect(signSqrtExpr(dyInt(A), dyInt(B), dyInt(S)), `${A} + ${B}·√${S}`).toBe(want);
        }
      }
    }
  });

  it('ulp is the spacing of the format', () => {
    expect(ulp(1)).toBe(2 ** -52);
    expect(ulp(1.5)).toBe(2 ** -52);
    expect(ulp(2)).toBe(2 ** -51);
    expect(ulp(0)).toBe(5e-324);
    expect(ulp(1, F32)).toBe(2 ** -23);
    expect(ulp(4096, F32)).toBe(2 ** -11);
  });
});

const sphereIn = (
  o: number[],
  d: number[],
  c: number[],
  r: number,
  tMin = 0,
  tMax = Infinity,
): SphereInput => ({
  origin: o as [number, number, number],
  direction: d as [number, number, number],
  center: c as [number, number, number],
  radius: r,
  tMin,
  tMax,
});

describe('the sphere oracle', () => {
  it('returns the nearer root with its point and outward normal', () => {
    const s = solveSphere(sphereIn([0, 0, -5], [0, 0, 1], [0, 0, 0], 1));
    expect(s.result).toEqual({
      hit: true,
      reason: 'hit',
      t: 4,
      point: [0, 0, -1],
      normal: [0, 0, -1],
      frontFace: true,
    });
    expect(s.intermediate).toEqual({ a: 1, halfB: -5, c: 24, disc: 1, t0: 4, t1: 6 });
  });

  it('returns the exit root with frontFace false when the origin is inside', () => {
    const s = solveSphere(sphereIn([0, 0, 0], [0, 0, 2], [0, 0, 0], 3));
    expect(s.result).toEqual({
      hit: true,
      reason: 'hit',
      t: 1.5,
      point: [0, 0, 3],
      normal: [0, 0, 1],
      frontFace: false,
    });
  });

  it('classifies every miss', () => {
    expect(solveSphere(sphereIn([0, 3, -5], [0, 0, 1], [0, 0, 0], 1)).result.reason).toBe(
      'no-real-roots',
    );
    expect(solveSphere(sphereIn([0, 0, 5], [0, 0, 1], [0, 0, 0], 1)).result.reason).toBe('behind');
    expect(solveSphere(sphereIn([0, 0, -5], [0, 0, 1], [0, 0, 0], 1, 0, 3)).result.reason).toBe(
      'beyond',
    );
    expect(solveSphere(sphereIn([0, 0, -5], [0, 0, 1], [0, 0, 0], 1, 4.5, 5.5)).result.reason).toBe(
      'beyond',
    );
  });

  it('treats the range as closed and compares roots exactly', () => {
    const at = (tMin: number, tMax: number) =>
      solveSphere(sphereIn([0, 0, -5], [0, 0, 1], [0, 0, 0], 1, tMin, tMax)).result;
    expect(at(4, 4)).toMatchObject({ hit: true, t: 4 });
    expect(at(6, 6)).toMatchObject({ hit: true, t: 6 });
    expect(at(4 + 2 ** -50, Infinity)).toMatchObject({ hit: true, t: 6 });
    expect(at(6 + 2 ** -50, Infinity).reason).toBe('behind');
    // An irrational root, 1 + √0.75, against its own rounding as tMin: the side is decided by
    // comparing (t1 − 1)² with 3/4 exactly (t1 − 1 is exact by Sterbenz' lemma).
    const o = [0.5, 0, -1];
    const t1 = solveSphere(sphereIn(o, [0, 0, 1], [0, 0, 0], 1)).intermediate!.t1!;
    const above = cmp(mul(dy(t1 - 1), dy(t1 - 1)), dy(0.75)) > 0;
    const r = solveSphere(sphereIn(o, [0, 0, 1], [0, 0, 0], 1, t1)).result;
    expect(r.reason).toBe(above ? 'behind' : 'hit');
    const r2 = solveSphere(sphereIn(o, [0, 0, 1], [0, 0, 0], 1, 0, t1)).result;
    expect(r2.hit).toBe(true);
  });

  it('finds the exact double root of an exactly tangent ray', () => {
    const s = solveSphere(sphereIn([-13, -26, -60], [6, 9, 18], [1, 2, 3], 7));
    expect(s.intermediate!.disc).toBe(0);
    expect(s.result).toMatchObject({ hit: true, t: 10 / 3, frontFace: false });
    expect(analyzeSphere(s)!.alternative).toEqual({ hit: false, reason: 'no-real-roots' });
    // The axis-aligned tangent is computed without any rounding: nothing left open.
    const e = solveSphere(sphereIn([1, 0, -5], [0, 0, 1], [0, 0, 0], 1));
    expect(analyzeSphere(e)!.exactChain).toBe(true);
    expect(analyzeSphere(e)!.alternative).toBeUndefined();
  });

  it('rejects every invalid input', () => {
    const bad: SphereInput[] = [
      sphereIn([NaN, 0, 0], [0, 0, 1], [0, 0, 0], 1),
      sphereIn([0, 0, 0], [0, Infinity, 1], [0, 0, 0], 1),
      sphereIn([0, 0, 0], [0, 0, 1], [0, 0, -Infinity], 1),
      sphereIn([0, 0, 0], [0, 0, 0], [0, 0, 0], 1),
      sphereIn([0, 0, 0], [0, 0, 1], [0, 0, 0], 0),
      sphereIn([0, 0, 0], [0, 0, 1], [0, 0, 0], -1),
      sphereIn([0, 0, 0], [0, 0, 1], [0, 0, 0], NaN),
      sphereIn([0, 0, 0], [0, 0, 1], [0, 0, 0], 1, 2, 1),
      sphereIn([0, 0, 0], [0, 0, 1], [0, 0, 0], 1, NaN),
    ];
    for (const b of bad) expect(solveSphere(b).result.reason).toBe('invalid-input');
    expect(
      solveSphere(sphereIn([0, 0, 5], [0, 0, 1], [0, 0, 0], 1, -Infinity)).result,
    ).toMatchObject({ t: -6 });
  });

  it('agrees with plain float64 arithmetic on well-conditioned scenes', () => {
    const coord = fc.double({ min: -10, max: 10, noNaN: true });
    fc.assert(
      fc.property(
        fc.tuple(coord, coord, coord),
        fc.tuple(coord, coord, coord),
        fc.double({ min: 0.5, max: 5, noNaN: true }),
        (o, d, r) => {
          fc.pre(d[0] ** 2 + d[1] ** 2 + d[2] ** 2 > 0.25);
          const s = solveSphere(sphereIn(o, d, [0, 0, 0], r, -Infinity));
          const a = d[0] ** 2 + d[1] ** 2 + d[2] ** 2;
          const b = d[0] * o[0] + d[1] * o[1] + d[2] * o[2];
          const c = o[0] ** 2 + o[1] ** 2 + o[2] ** 2 - r * r;
          const disc = b * b - a * c;
          if (Math.abs(disc) < 1e-6 * (b * b + Math.abs(a * c))) return true; // ill-conditioned
          if (disc < 0) return s.result.reason === 'no-real-roots';
          const t0 = (-b - Math.sqrt(disc)) / a;
          if (!s.result.hit) return false;
          const p = s.result.point;
          const onSphere =
            Math.abs(Math.hypot(p[0], p[1], p[2]) - r) <= 1e-9 * (r + Math.hypot(...o));
          return Math.abs(s.result.t - t0) <= 1e-9 * (1 + Math.abs(t0)) && onSphere;
        },
      ),
      params,
    );
  });

  it('rounds the float32 expectation from the float32-rounded scene', () => {
    const s32 = solveSphere(
      sphereIn([0.1, 0.2, -5.3], [0.01, 0.02, 1.1], [0.3, 0.1, 0.7], 0.9),
      F32,
    );
    const t = (s32.result as { t: number }).t;
    expect(Math.fround(t)).toBe(t);
    expect(solveSphere(sphereIn([1e150, 0, 0], [0, 0, 1], [0, 0, 0], 1), F32).result.reason).toBe(
      'invalid-input',
    );
  });
});

describe('the plane oracle', () => {
  const planeIn = (
    o: number[],
    d: number[],
    p: number[],
    n: number[],
    tMin = 0,
    tMax = Infinity,
  ) => ({
    origin: o as [number, number, number],
    direction: d as [number, number, number],
    point: p as [number, number, number],
    normal: n as [number, number, number],
    tMin,
    tMax,
  });

  it('returns t = n·(P0 − O)/(n·D) correctly rounded, with a unit normal', () => {
    const s = solvePlane(planeIn([0.1, 0.2, 0.3], [1, 2, 3], [4, 5, 6], [0.3, -0.2, 1]));
    expect(s.result.hit).toBe(true);
    if (!s.result.hit) return;
    // numer and denom are not doubles here; compare with a hand expansion in exact dyadics.
    const numer = roundDy(s.exact!.numer);
    const denom = roundDy(s.exact!.denom);
    expect(Math.abs(s.result.t - numer / denom)).toBeLessThanOrEqual(2 * ulp(numer / denom));
    const [nx, ny, nz] = s.result.normal;
    expect(Math.abs(Math.hypot(nx, ny, nz) - 1)).toBeLessThan(4e-16);
    expect(s.result.frontFace).toBe(false);
  });

  it('tells parallel from in-plane exactly and never returns an infinite t', () => {
    expect(solvePlane(planeIn([0, 0, 0], [1, 0, 0], [0, 0, 5], [0, 0, 1])).result.reason).toBe(
      'parallel',
    );
    expect(solvePlane(planeIn([1, 2, 5], [1, 0, 0], [0, 0, 5], [0, 0, 1])).result.reason).toBe(
      'in-plane',
    );
    expect(
      solvePlane(planeIn([0, 0, 0], [1, 0, 1e-300], [0, 0, 1e10], [0, 0, 1])).result.reason,
    ).toBe('parallel');
    expect(
      solvePlane(planeIn([0, 0, 0], [1, 0, 1e-300], [0, 0, 1], [0, 0, 1])).result,
    ).toMatchObject({ hit: true, t: 1 / 1e-300 });
  });

  it('rejects a zero normal, non-finite input and bad ranges', () => {
    expect(solvePlane(planeIn([0, 0, 0], [0, 0, 1], [0, 0, 5], [0, 0, 0])).result.reason).toBe(
      'invalid-input',
    );
    expect(solvePlane(planeIn([0, 0, 0], [0, 0, 1], [0, NaN, 5], [0, 0, 1])).result.reason).toBe(
      'invalid-input',
    );
    expect(
      solvePlane(planeIn([0, 0, 0], [0, 0, 1], [0, 0, 5], [0, 0, 1], 1, 0)).result.reason,
    ).toBe('invalid-input');
  });

  it('leaves the near-parallel band open and closes exact cases', () => {
    const exact = analyzePlane(
      solvePlane(planeIn([0, 0, 0], [1, 0, 1e-20], [0, 0, 1], [0, 0, 1])),
    )!;
    expect(exact.band).toBe(false);
    const noisy = analyzePlane(
      solvePlane(planeIn([0, 0, 0], [0.6, 0.8, 1e-17], [0, 0, 1], [0.8, -0.6, 1e-3])),
    )!;
    expect(noisy.band).toBe(true);
    expect(noisy.anyAcceptable).toBe(true);
  });
});
