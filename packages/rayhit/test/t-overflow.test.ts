// Issue 2: a sphere root whose t itself overflows. The root the range picks (the smallest in
// [tMin, tMax]) that rounds to −∞ lies before every finite t: behind; to +∞, past them: beyond.
// Never the other root in its place (it is not the smallest in range), never a non-finite t.
// Scenes with a tiny |D| put t = distance/|D| around the top of the format's range; every
// answer is judged against the exact oracle (its t-overflow band included), in float64 and
// float32, and every entry point must give the same answer. The seed is printed; replay with
// RAYHIT_SEED=<seed>.
import fc from 'fast-check';
import { afterAll, describe, expect, it } from 'vitest';
import {
  intersectRaySphere,
  intersectRaySphereF32,
  intersectSphereBatch,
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
  type SphereInput,
  type V3,
} from '../../../vectors/oracle.js';
import { SEED, uniform } from './support/families.js';
import { expectBatchMatchesScalar } from './support/batch.js';
import { answerOf, judgeSphere, sphereArgs } from './support/judge.js';

console.log(`t-overflow.test: fast-check seed ${SEED} (replay with RAYHIT_SEED=${SEED})`);

const MAX = Number.MAX_VALUE;
const F32_MAX = (2 - 2 ** -23) * 2 ** 127;

const unitish = fc
  .tuple(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1))
  .filter(([x, y, z]) => x * x + y * y + z * z > 1e-2) as fc.Arbitrary<V3>;

/**
 * A sphere of unit-ish size seen along a direction of length ~2^-k, k chosen so that the roots
 * (distance·2^k) land on both sides of the format's largest value; the origin inside or out.
 */
function sphereFarT(maxExp: number, fmtMax: number): fc.Arbitrary<SphereInput> {
  return fc
    .record({
      c: unitish,
      r: uniform(0.5, 16),
      off: unitish,
      f: uniform(0, 3),
      d: unitish,
      // distances of 2^-1 … 2^6 over |D| of 2^-(maxExp − 6) … 2^-(maxExp + 1)
      k: fc.integer({ min: maxExp - 6, max: maxExp + 1 }),
      tMin: fc.constantFrom(-Infinity, -Infinity, 0, -fmtMax, -fmtMax / 4),
      tMax: fc.constantFrom(Infinity, Infinity, fmtMax),
    })
    .map(({ c, r, off, f, d, k, tMin, tMax }) => {
      const s = 2 ** -k;
      // aim near the centre so that the line meets the sphere (the oracle decides if it does)
      const o: V3 = [c[0] + off[0] * r * f, c[1] + off[1] * r * f, c[2] + off[2] * r * f];
      const aim: V3 = [c[0] - o[0] + d[0] * r * 0.5, c[1] - o[1] + d[1] * r * 0.5, c[2] - o[2]];
      const m = Math.max(Math.abs(aim[0]), Math.abs(aim[1]), Math.abs(aim[2]), 1e-3);
      const dir: V3 = [(aim[0] / m) * s, (aim[1] / m) * s, (aim[2] / m) * s];
      return { origin: o, direction: dir, center: c, radius: r, tMin, tMax };
    })
    .filter((s) => s.direction.some((x) => x !== 0));
}

/**
 * The same scenes with |D| set so that the range's root lands within a few hundred ulps of the
 * format's largest value, where the oracle's band (t finite or ±∞ is rounding) applies.
 */
function sphereEdgeT(maxExp: number, fmtMax: number, fmt: Format): fc.Arbitrary<SphereInput> {
  return fc
    .tuple(sphereFarT(maxExp, fmtMax), fc.integer({ min: -300, max: 300 }))
    .map(([s, j]) => {
      // the scene's roots at a direction of length ~1, then D shrunk so one of them is ~max
      const d1 = s.direction.map((x) => x * 2 ** (maxExp - 1) * 2) as unknown as V3; // 2^1024 is ∞
      const sol = solveSphere({ ...s, direction: d1, tMin: -Infinity, tMax: Infinity }, F64);
      const t = sol.intermediate?.t0;
      if (t === undefined || t === 0) return s;
      const k = Math.abs(t) / fmtMax / (1 + j * 2 ** -(fmt.p - 1)); // MAX·(1 + ε) would be ∞
      // the scene and D scaled up by an exact 2^g (t unchanged), so D stays clear of the subnormals
      const g = 2 ** Math.round(maxExp / 25);
      const up = (v: V3) => v.map((x) => x * g) as unknown as V3;
      return {
        ...s,
        origin: up(s.origin),
        center: up(s.center),
        radius: s.radius * g,
        direction: d1.map((x) => x * k * g) as unknown as V3,
        tMin: -Infinity,
      };
    })
    .filter((s) => s.direction.every(Number.isFinite) && s.direction.some((x) => x !== 0));
}

interface Tally {
  cases: number;
  lost: number; // the oracle's chosen root rounds to ±∞
  lostBehind: number;
  edge: number; // inside the t-overflow band
  hits: number;
}
const tallies = new Map<string, Tally>();
function tally(name: string): Tally {
  let t = tallies.get(name);
  if (!t) tallies.set(name, (t = { cases: 0, lost: 0, lostBehind: 0, edge: 0, hits: 0 }));
  return t;
}

function checkSphere(input: SphereInput, fmt: Format, name: string): void {
  const [ray, sphere, range] = sphereArgs(input);
  const got: Intersection =
    fmt === F32
      ? intersectRaySphereF32(ray, sphere, range)
      : intersectRaySphere(ray, sphere, range);
  const where = `${name}\n  input: ${JSON.stringify(input)}\n  got: ${JSON.stringify(got)}`;
  if (got.hit && !Number.isFinite(got.t)) throw new Error(`${where}: a hit with a non-finite t`);
  const j = judgeSphere(input, answerOf(got), fmt);
  const sol = j.solution;
  const an = j.analysis;
  const t = tally(name);
  t.cases++;
  if (got.hit) t.hits++;
  if (an?.tEdge) t.edge++;
  // The oracle's chosen root rounds to ±∞ (a chosen root, no hit, no lost point).
  const lost = sol.valid && 'chosen' in sol && sol.chosen && !sol.result.hit && !sol.overflowHit;
  if (lost) {
    t.lost++;
    if (sol.result.reason === 'behind') t.lostBehind++;
    // Outside the band: exactly the oracle's reason (never the other root, never invalid-input).
    if (!an!.tEdge && (got.hit || got.reason !== sol.result.reason)) {
      throw new Error(`${where}: the chosen root overflows, oracle says ${sol.result.reason}`);
    }
  }
  // Past 2^±60 of float32's range invalid-input is allowed there; float64 must be right.
  const lenient = fmt === F32 && !got.hit && got.reason === 'invalid-input';
  if (!lenient && j.verdict.why) throw new Error(`${where}: ${j.verdict.why}`);
}

const RUNS = 3000;

describe('a root whose t overflows, against the exact oracle', () => {
  it('intersectRaySphere (float64): behind at −∞, beyond at +∞, never the other root', () => {
    fc.assert(
      fc.property(sphereFarT(1024, MAX), (s) => checkSphere(s, F64, 'sphere f64')),
      { seed: SEED, numRuns: RUNS },
    );
  });
  it('intersectRaySphereF32: the same at the top of float32', () => {
    fc.assert(
      fc.property(sphereFarT(128, F32_MAX), (s) => checkSphere(s, F32, 'sphere f32')),
      { seed: SEED, numRuns: RUNS },
    );
  });
  it('float64 at the edge: t0 within 300 ulps of MAX (the band)', () => {
    fc.assert(
      fc.property(sphereEdgeT(1024, MAX, F64), (s) => checkSphere(s, F64, 'sphere f64 edge')),
      { seed: SEED, numRuns: 1000 },
    );
  });
  it('float32 at the edge: t0 within 300 ulps of F32_MAX (the band)', () => {
    fc.assert(
      fc.property(sphereEdgeT(128, F32_MAX, F32), (s) => checkSphere(s, F32, 'sphere f32 edge')),
      { seed: SEED, numRuns: 1000 },
    );
  });
  it('steps and batch give intersectRaySphere’s answer', () => {
    fc.assert(
      fc.property(fc.array(sphereFarT(1024, MAX), { minLength: 1, maxLength: 24 }), (scenes) => {
        for (const s of scenes) {
          const [ray, sphere, range] = sphereArgs(s);
          expect(sphereSteps(ray, sphere, range).result).toStrictEqual(
            intersectRaySphere(ray, sphere, range),
          );
        }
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
});

describe('the rule, case by case (|D| = 2^-1020: t = distance·2^1020)', () => {
  const at = (o: V3, d: V3, c: V3, r: number, tMin: number, tMax = Infinity): SphereInput => ({
    origin: o,
    direction: d,
    center: c,
    radius: r,
    tMin,
    tMax,
  });
  const D: V3 = [2 ** -1020, 0, 0];
  const inside = at([16 - 2 ** -7, 0, 0], D, [0, 0, 0], 16, -Infinity);
  const run = (s: SphereInput) => intersectRaySphere(...sphereArgs(s));
  it('tMin = −∞ and an entry t0 that rounds to −∞: behind, not the exit t1 = 2^1013', () => {
    expect(solveSphere(inside, F64).result).toEqual({ hit: false, reason: 'behind' });
    expect(run(inside)).toEqual({ hit: false, reason: 'behind' });
    expect(sphereSteps(...sphereArgs(inside))).toMatchObject({ case: 'behind', t0: -Infinity });
  });
  it('tMin = −MAX: the exact entry is before tMin, so the exit is the hit', () => {
    const s = { ...inside, tMin: -MAX };
    expect(solveSphere(s, F64).result).toMatchObject({ hit: true, t: 2 ** 1013 });
    expect(run(s)).toMatchObject({ hit: true, t: 2 ** 1013, point: { x: 16, y: 0, z: 0 } });
  });
  it('both roots at −∞ are behind; both at +∞ are beyond', () => {
    const behind = at([40, 0, 0], D, [0, 0, 0], 8, -Infinity);
    expect([solveSphere(behind, F64).result, run(behind)]).toEqual([
      { hit: false, reason: 'behind' },
      { hit: false, reason: 'behind' },
    ]);
    const beyond = at([-32, 0, 0], D, [0, 0, 0], 8, 0);
    expect([solveSphere(beyond, F64).result, run(beyond)]).toEqual([
      { hit: false, reason: 'beyond' },
      { hit: false, reason: 'beyond' },
    ]);
  });
  it('the exact entry −MAX is a hit, −(2^1024 − 2^970) rounds to −∞; both inside the band', () => {
    const atMax = at([8 - 2 ** -49, 0, 0], D, [0, 0, 0], 8, -Infinity);
    const sol = solveSphere(atMax, F64);
    expect(sol.result).toMatchObject({ hit: true, t: -MAX, point: [-8, 0, 0] });
    expect(analyzeSphere(sol)).toMatchObject({ tEdge: true, alternative: { reason: 'behind' } });
    const halfway = at([8 - 2 ** -50, 0, 0], D, [0, 0, 0], 8, -Infinity);
    const sol2 = solveSphere(halfway, F64);
    expect(sol2.result).toEqual({ hit: false, reason: 'behind' });
    expect(analyzeSphere(sol2)).toMatchObject({ tEdge: true, alternative: { hit: true, t: -MAX } });
    for (const s of [atMax, halfway]) {
      const got = run(s);
      expect(got.hit ? got.t : got.reason).toBeOneOf([-MAX, 'behind']);
    }
  });
  it('float32: the entry −(32 − 2^-7)·2^124 overflows float32 (behind); float64 holds it', () => {
    const s = at([16 - 2 ** -7, 0, 0], [2 ** -124, 0, 0], [0, 0, 0], 16, -Infinity);
    expect(intersectRaySphereF32(...sphereArgs(s))).toEqual({ hit: false, reason: 'behind' });
    expect(solveSphere(s, F32).result).toEqual({ hit: false, reason: 'behind' });
    expect(run(s)).toMatchObject({ hit: true, t: -(32 - 2 ** -7) * 2 ** 124 });
  });
});

describe('the plane at the top of t (oracle): t = MAX exact is a hit, 2^1024 parallel in a band', () => {
  const plane = (z: number) => ({
    origin: [0, 0, 0] as V3,
    direction: [0, 0, 2 ** -1020] as V3,
    point: [0, 0, z] as V3,
    normal: [0, 0, 1] as V3,
    tMin: 0,
    tMax: Infinity,
  });
  it('every step exact at t = MAX: a hit, no band', () => {
    const sol = solvePlane(plane(16 - 2 ** -49), F64);
    expect(sol.result).toMatchObject({ hit: true, t: MAX });
    expect(analyzePlane(sol)).toMatchObject({ tEdge: false });
  });
  it('t = 2^1024 rounds to ∞: parallel, with the hit at MAX as the alternative', () => {
    const sol = solvePlane(plane(16), F64);
    expect(sol.result).toEqual({ hit: false, reason: 'parallel' });
    const an = analyzePlane(sol)!;
    expect(an).toMatchObject({ tEdge: true, alternative: { hit: true, t: MAX } });
    // its bound is the one at |t| = MAX (64 ulps of it), not the whole range
    expect(an.tolerance.t).toBeLessThan(MAX * 2 ** -40);
  });
});

afterAll(() => {
  const rows = [...tallies.entries()].map(
    ([name, t]) =>
      `  ${name}: ${t.cases} scenes, library hits ${t.hits}, oracle's chosen root at ±∞ ${t.lost} (behind ${t.lostBehind}), inside the t-overflow band ${t.edge}`,
  );
  console.log([`t-overflow.test: seed ${SEED}`, ...rows].join('\n'));
});
