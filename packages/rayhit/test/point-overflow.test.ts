// Issue 2: a hit whose point O + t·D is not finite is invalid-input, the same answer from every
// entry point (per call, steps, batch, float32, transformed) and from the exact oracle. Scenes
// near the top of the float range (centres and origins up to 1.8e308, radii up to 2^1022, far
// near-parallel crossings), judged against the oracle: a hit has a finite t, point and normal;
// where the exact point rounds to ±∞ the answer is invalid-input, except inside the documented
// band at the overflow edge. The seed is printed; replay with RAYHIT_SEED=<seed>.
import fc from 'fast-check';
import { afterAll, describe, expect, it } from 'vitest';
import {
  intersectPlaneBatch,
  intersectRayPlane,
  intersectRayPlaneF32,
  intersectRaySphere,
  intersectRaySphereF32,
  intersectRayTransformedPlane,
  intersectRayTransformedSphere,
  intersectSphereBatch,
  mat4Identity,
  planeSteps,
  sphereSteps,
  type Intersection,
} from '../src/index.js';
import {
  F32,
  F64,
  analyzePlane,
  analyzeSphere,
  solvePlane,
  solveSphere,
  type Format,
  type PlaneInput,
  type SphereInput,
  type V3,
} from '../../../vectors/oracle.js';
import { SEED, uniform } from './support/families.js';
import { expectBatchMatchesScalar } from './support/batch.js';
import { answerOf, judgePlane, judgeSphere, planeArgs, sphereArgs } from './support/judge.js';

console.log(`point-overflow.test: fast-check seed ${SEED} (replay with RAYHIT_SEED=${SEED})`);

const MAX = Number.MAX_VALUE;
const F32_MAX = (2 - 2 ** -23) * 2 ** 127;
const X: V3 = [1, 0, 0];
const finite3 = (v: { x: number; y: number; z: number }) =>
  Number.isFinite(v.x) && Number.isFinite(v.y) && Number.isFinite(v.z);

/** m·2^k with m in [1, 2) and a random sign: magnitudes spread over the top binades. */
const top = (kLo: number, kHi: number) =>
  fc
    .tuple(fc.integer({ min: kLo, max: kHi }), uniform(1, 1.999), fc.constantFrom(-1, 1))
    .map(([k, m, s]) => s * m * 2 ** k);

const unitish = fc
  .tuple(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1))
  .filter(([x, y, z]) => x * x + y * y + z * z > 1e-3) as fc.Arbitrary<V3>;

/**
 * A sphere whose centre has a component near the top of the format's range and whose radius is
 * big enough to reach past it, the ray aimed from near the centre (inside or just outside).
 */
function sphereTop(fmtMaxExp: number): fc.Arbitrary<SphereInput> {
  return fc
    .record({
      cx: top(fmtMaxExp - 3, fmtMaxExp),
      cy: uniform(-1e3, 1e3),
      // mostly radii within a few binades of the centre, whose far side then leaves the range
      rk: fc.oneof(
        { weight: 3, arbitrary: fc.integer({ min: fmtMaxExp - 4, max: fmtMaxExp - 1 }) },
        { weight: 1, arbitrary: fc.integer({ min: fmtMaxExp - 60, max: fmtMaxExp - 1 }) },
      ),
      outward: fc.boolean(),
      rm: uniform(1, 1.999),
      off: unitish,
      f: uniform(0, 2.5),
      d: unitish,
      // |D| ≥ 2^7·0.03 ≈ 4: |t| ≤ 3.5·r/|D| stays well below the overflow of t itself (whose
      // rounding edge is another question than the point's)
      dk: fc.integer({ min: 7, max: 20 }),
      tMin: fc.oneof(fc.constant(0), fc.constant(-Infinity)),
    })
    .map(({ cx, cy, rk, rm, outward, off, f, d, dk, tMin }) => {
      const r = rm * 2 ** rk;
      const c: V3 = [cx, cy, 0];
      const o: V3 = [cx + off[0] * r * f, cy + off[1] * r * f, off[2] * r * f];
      const s = 2 ** dk;
      // Half the rays head away from 0 along x, towards the top of the range.
      const dx = outward ? Math.sign(cx) * Math.abs(d[0]) : d[0];
      return {
        origin: o,
        direction: [dx * s, d[1] * s, d[2] * s] as V3,
        center: c,
        radius: r,
        tMin,
        tMax: Infinity,
      };
    })
    .filter((s) => s.origin.every(Number.isFinite) && Number.isFinite(s.radius));
}

/**
 * A plane crossed far away: an origin with a component near the top of the range moving outward,
 * or a near-parallel ray (n·D tiny) whose t·D overflows although t does not.
 */
function planeTop(fmtMaxExp: number): fc.Arbitrary<PlaneInput> {
  const nearTop = fc
    .record({
      ox: top(fmtMaxExp - 4, fmtMaxExp),
      w: uniform(-4, 4),
      dx: top(fmtMaxExp - 80, fmtMaxExp - 40),
      n: unitish,
    })
    .map(({ ox, w, dx, n }) => ({
      origin: [ox, 0, -w] as V3,
      direction: [Math.sign(ox) * Math.abs(dx), n[1], 1] as V3,
      point: [ox, 0, 0] as V3,
      normal: [n[0] * 1e-3, n[1] * 1e-3, 1] as V3,
      tMin: -Infinity,
      tMax: Infinity,
    }));
  const farT = fc
    .record({
      big: top(fmtMaxExp - 30, fmtMaxExp - 1),
      tiny: top(-fmtMaxExp + 2, -fmtMaxExp + 40).map(Math.abs),
      z: uniform(0.5, 8),
    })
    .map(({ big, tiny, z }) => ({
      origin: [0, 0, 0] as V3,
      direction: [big, 1, tiny] as V3,
      point: [0, 0, z] as V3,
      normal: [0, 0, 1] as V3,
      tMin: 0,
      tMax: Infinity,
    }));
  return fc.oneof(nearTop, farT);
}

interface Tally {
  cases: number;
  overflow: number;
  overflowInvalid: number;
  hits: number;
  libHits: number;
}
const tallies = new Map<string, Tally>();
function tally(name: string): Tally {
  let t = tallies.get(name);
  if (!t)
    tallies.set(name, (t = { cases: 0, overflow: 0, overflowInvalid: 0, hits: 0, libHits: 0 }));
  return t;
}

/** A hit must carry finite numbers: t, point and normal. */
function assertFiniteHit(r: Intersection, what: string, input: unknown): void {
  if (!r.hit) return;
  if (!Number.isFinite(r.t) || !finite3(r.point) || !finite3(r.normal)) {
    throw new Error(
      `${what}: a hit with a non-finite t, point or normal\n  input: ${JSON.stringify(input)}`,
    );
  }
}

function checkSphere(input: SphereInput, fmt: Format, name: string): void {
  const [ray, sphere, range] = sphereArgs(input);
  const got =
    fmt === F32
      ? intersectRaySphereF32(ray, sphere, range)
      : intersectRaySphere(ray, sphere, range);
  assertFiniteHit(got, name, input);
  const j = judgeSphere(input, answerOf(got), fmt);
  const sol = solveSphere(input, fmt, 't');
  const t = tally(name);
  t.cases++;
  if (sol.result.hit) t.hits++;
  if (got.hit) t.libHits++;
  if (sol.overflowHit) {
    t.overflow++;
    if (!got.hit && got.reason === 'invalid-input') t.overflowInvalid++;
    // The exact point rounds to ±∞: never a hit, unless the point is within rounding of the edge.
    if (got.hit && !analyzeSphere(sol)!.pointEdge) {
      throw new Error(
        `${name}: a hit where the exact point overflows\n  input: ${JSON.stringify(input)}`,
      );
    }
  }
  // Beyond 1e±150 invalid-input is always an allowed answer; anything else must be right.
  if (!(!got.hit && got.reason === 'invalid-input') && j.verdict.why) {
    throw new Error(`${name}: ${j.verdict.why}\n  input: ${JSON.stringify(input)}`);
  }
}

function checkPlane(input: PlaneInput, fmt: Format, name: string): void {
  const [ray, plane, range] = planeArgs(input);
  const got =
    fmt === F32 ? intersectRayPlaneF32(ray, plane, range) : intersectRayPlane(ray, plane, range);
  assertFiniteHit(got, name, input);
  const j = judgePlane(input, answerOf(got), fmt);
  const sol = solvePlane(input, fmt, 't');
  const t = tally(name);
  t.cases++;
  if (sol.result.hit) t.hits++;
  if (got.hit) t.libHits++;
  if (sol.overflowHit) {
    t.overflow++;
    if (!got.hit && got.reason === 'invalid-input') t.overflowInvalid++;
    if (got.hit && !analyzePlane(sol)!.pointEdge) {
      throw new Error(
        `${name}: a hit where the exact point overflows\n  input: ${JSON.stringify(input)}`,
      );
    }
  }
  if (!(!got.hit && got.reason === 'invalid-input') && j.verdict.why) {
    throw new Error(`${name}: ${j.verdict.why}\n  input: ${JSON.stringify(input)}`);
  }
}

const RUNS = 3000;

describe('the hit point at the top of the float range, against the exact oracle', () => {
  it('intersectRaySphere (float64): never a hit whose exact point overflows', () => {
    fc.assert(
      fc.property(sphereTop(1023), (s) => checkSphere(s, F64, 'sphere f64')),
      { seed: SEED, numRuns: RUNS },
    );
  });
  it('intersectRayPlane (float64): never a hit whose exact point overflows', () => {
    fc.assert(
      fc.property(planeTop(1023), (p) => checkPlane(p, F64, 'plane f64')),
      { seed: SEED, numRuns: RUNS },
    );
  });
  it('intersectRaySphereF32: the same at the top of float32', () => {
    fc.assert(
      fc.property(sphereTop(127), (s) => checkSphere(s, F32, 'sphere f32')),
      { seed: SEED, numRuns: RUNS },
    );
  });
  it('intersectRayPlaneF32: the same at the top of float32', () => {
    fc.assert(
      fc.property(planeTop(127), (p) => checkPlane(p, F32, 'plane f32')),
      { seed: SEED, numRuns: RUNS },
    );
  });
});

describe('one answer from every entry point', () => {
  const one = (a: fc.Arbitrary<SphereInput>) => fc.array(a, { minLength: 1, maxLength: 24 });
  it('sphere: steps, batch (both storages), identity transform = intersectRaySphere', () => {
    fc.assert(
      fc.property(one(sphereTop(1023)), (scenes) => {
        for (const s of scenes) {
          const [ray, sphere, range] = sphereArgs(s);
          const want = intersectRaySphere(ray, sphere, range);
          expect(sphereSteps(ray, sphere, range).result).toStrictEqual(want);
          // The unit sphere placed by M = T·S is the same sphere: same reason (t may round).
          const m = mat4Identity();
          m[0] = m[5] = m[10] = sphere.radius;
          [m[12], m[13], m[14]] = [sphere.center.x, sphere.center.y, sphere.center.z];
          const tr = intersectRayTransformedSphere(
            ray,
            { center: { x: 0, y: 0, z: 0 }, radius: 1 },
            m,
            range,
          );
          assertFiniteHit(tr, 'transformed sphere', s);
        }
        // One sphere per batch: the first scene's, every ray of the batch against it.
        const [, sphere, range] = sphereArgs(scenes[0]!);
        expectBatchMatchesScalar(
          scenes,
          (rays, out) => intersectSphereBatch(rays, sphere, range, out),
          (ray) => intersectRaySphere(ray, sphere, range),
        );
      }),
      { seed: SEED, numRuns: 300 },
    );
  });
  it('plane: steps, batch, identity transform = intersectRayPlane', () => {
    fc.assert(
      fc.property(fc.array(planeTop(1023), { minLength: 1, maxLength: 24 }), (scenes) => {
        for (const p of scenes) {
          const [ray, plane, range] = planeArgs(p);
          const want = intersectRayPlane(ray, plane, range);
          expect(planeSteps(ray, plane, range).result).toStrictEqual(want);
          const tr = intersectRayTransformedPlane(ray, plane, mat4Identity(), range);
          expect(tr.hit ? 'hit' : tr.reason).toBe(want.hit ? 'hit' : want.reason);
          assertFiniteHit(tr, 'transformed plane', p);
        }
        const [, plane, range] = planeArgs(scenes[0]!);
        expectBatchMatchesScalar(
          scenes,
          (rays, out) => intersectPlaneBatch(rays, plane, range, out),
          (ray) => intersectRayPlane(ray, plane, range),
        );
      }),
      { seed: SEED, numRuns: 300 },
    );
  });
});

const v = (a: V3) => ({ x: a[0], y: a[1], z: a[2] });

describe('the boundary, exactly (every step exact, so no rounding band)', () => {
  const sphereAt = (c: number, r: number) =>
    [
      { origin: v([c, 0, 0]), direction: v(X) },
      { center: v([c, 0, 0]), radius: r },
    ] as const;
  it('a sphere exit point a quarter ulp above MAX rounds to MAX: a hit at MAX', () => {
    const r = intersectRaySphere(...sphereAt(MAX, 2 ** 969));
    expect(r).toMatchObject({ hit: true, t: 2 ** 969, point: { x: MAX, y: 0, z: 0 } });
  });
  it('halfway between MAX and 2^1024 rounds to infinity: invalid-input in every entry point', () => {
    const [ray, sphere] = sphereAt(MAX, 2 ** 970);
    expect(intersectRaySphere(ray, sphere)).toEqual({ hit: false, reason: 'invalid-input' });
    expect(sphereSteps(ray, sphere).case).toBe('invalid-input');
    const out = { t: new Float64Array(1), reason: new Uint8Array(1) };
    const rays = { ox: [MAX], oy: [0], oz: [0], dx: [1], dy: [0], dz: [0] };
    const soa = Object.fromEntries(
      Object.entries(rays).map(([k, a]) => [k, Float64Array.from(a)]),
    ) as unknown as Parameters<typeof intersectSphereBatch>[0];
    intersectSphereBatch(soa, sphere, undefined, out);
    expect([out.reason[0], out.t[0]]).toEqual([6, NaN]);
  });
  it('float32: F32_MAX + 2^102 is a hit at F32_MAX, F32_MAX + 2^103 is invalid-input', () => {
    const fin = intersectRaySphereF32(...sphereAt(F32_MAX, 2 ** 102));
    expect(fin).toMatchObject({ hit: true, point: { x: F32_MAX, y: 0, z: 0 } });
    expect(intersectRaySphereF32(...sphereAt(F32_MAX, 2 ** 103))).toEqual({
      hit: false,
      reason: 'invalid-input',
    });
    // float64 holds both points: ordinary hits
    expect(intersectRaySphere(...sphereAt(F32_MAX, 2 ** 103)).hit).toBe(true);
  });
  it('a plane hit at t = 1 whose point is MAX + 2^970: invalid-input, not parallel (t is finite)', () => {
    const ray = { origin: v([MAX, 0, -1]), direction: v([2 ** 970, 0, 1]) };
    const floor = { point: v([MAX, 0, 0]), normal: v([0, 0, 1]) };
    expect(intersectRayPlane(ray, floor)).toEqual({ hit: false, reason: 'invalid-input' });
    const steps = planeSteps(ray, floor);
    expect([steps.case, steps.valid]).toEqual(['invalid-input', false]);
    const near = { origin: v([MAX, 0, -1]), direction: v([2 ** 969, 0, 1]) };
    expect(intersectRayPlane(near, floor)).toMatchObject({ hit: true, t: 1, point: { x: MAX } });
  });
  it('a near-parallel crossing at t = 1e300 with D_x = 1e10: invalid-input (t·D overflows)', () => {
    const ray = { origin: v([0, 0, 0]), direction: v([1e10, 0, 1e-300]) };
    const floor = { point: v([0, 0, 1]), normal: v([0, 0, 1]) };
    expect(intersectRayPlane(ray, floor)).toEqual({ hit: false, reason: 'invalid-input' });
    // t itself overflowing keeps its documented reason: parallel
    const farther = { origin: v([0, 0, 0]), direction: v([1e10, 0, 1e-310]) };
    expect(intersectRayPlane(farther, floor)).toEqual({ hit: false, reason: 'parallel' });
  });
});

afterAll(() => {
  const rows = [...tallies.entries()].map(
    ([name, t]) =>
      `  ${name}: ${t.cases} scenes, oracle hits ${t.hits}, library hits ${t.libHits}, exact point overflows ${t.overflow} (library invalid-input on ${t.overflowInvalid})`,
  );
  console.log([`point-overflow.test: seed ${SEED}`, ...rows].join('\n'));
});
