// The scaled problem the kernels solve at extreme scales, as the steps report it: its values are
// the kernel's own (finite where the divided-back ones are 0 or ∞) and its roots map back exactly.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  planeSteps,
  sphereSteps,
  type Plane,
  type Range,
  type Ray,
  type Sphere,
} from '../src/index.js';
import { SEED } from './support/families.js';

console.log(`steps-scaled.test: fast-check seed ${SEED} (replay with RAYHIT_SEED=${SEED})`);

const v = (x: number, y: number, z: number) => ({ x, y, z });
const times = (p: { x: number; y: number; z: number }, s: number) => v(p.x * s, p.y * s, p.z * s);

/** x·2^k one power at a time (2 ** 1100 alone would be +∞). */
function pow2(x: number, k: number): number {
  let y = x;
  for (let e = k; e !== 0;) {
    const step = Math.max(-1000, Math.min(1000, e));
    y *= 2 ** step;
    e -= step;
  }
  return y;
}

// The default scene's sphere (roots 2 and 3.6), its direction or its distances made extreme.
const O = v(-3, 2, 0.5);
const D = v(1, -0.5, 0);
const C = v(0, 1, 0.5);
type SphereCase = [string, Ray, Sphere, Range?];
const EXTREME_SPHERES: SphereCase[] = [
  [
    '|D| ~ 1e-160 (a = D·D underflows)',
    { origin: O, direction: times(D, 1e-160) },
    { center: C, radius: 1 },
  ],
  [
    '|D| ~ 1e160 (a overflows)',
    { origin: O, direction: times(D, 1e160) },
    { center: C, radius: 1 },
  ],
  [
    '|L| and r ~ 1e-160 (c underflows)',
    { origin: times(O, 1e-160), direction: D },
    { center: times(C, 1e-160), radius: 1e-160 },
  ],
  [
    '|L| and r ~ 1e160 (c overflows)',
    { origin: times(O, 1e160), direction: D },
    { center: times(C, 1e160), radius: 1e160 },
  ],
  [
    'D, L and r all ~ 1e-160 (every product underflows)',
    { origin: times(O, 1e-160), direction: times(D, 1e-160) },
    { center: times(C, 1e-160), radius: 1e-160 },
  ],
  [
    'the origin inside, |D| ~ 1e-200',
    { origin: v(0, 1, 0.5), direction: times(D, 1e-200) },
    { center: C, radius: 1 },
  ],
  [
    'a miss, |D| ~ 1e-170',
    { origin: O, direction: times(v(1, 0.5, 0), 1e-170) },
    { center: C, radius: 1 },
  ],
];

describe('the sphere steps at extreme scales', () => {
  it('show the scaled problem finite and nonzero where a = D·D and Δ′ divided back are 0', () => {
    const [, ray, sphere] = EXTREME_SPHERES[0]!;
    const s = sphereSteps(ray, sphere);
    expect([s.a, s.disc, s.discRtg]).toEqual([0, 0, 0]);
    expect(s.discSign).toBe(1);
    const z = s.scaled!;
    for (const x of [
      z.a,
      z.halfB,
      z.b,
      z.c,
      z.disc,
      z.discRtg,
      z.discTextbook,
      z.sqrtDisc,
      z.t0,
      z.t1,
    ]) {
      expect(Number.isFinite(x) && x !== 0, String(x)).toBe(true);
    }
    // D̃ = 2^scaleD·D and L̃ = 2^scaleL·L exactly; ã = D̃·D̃ near 1, as the scaling intends.
    expect(z.D).toEqual(times(ray.direction, 2 ** s.scaleD));
    expect(z.L).toEqual(times(s.L, 2 ** s.scaleL));
    expect(z.r).toBe(2 ** s.scaleL);
    expect(z.a).toBeGreaterThanOrEqual(1);
    expect(z.a).toBeLessThan(12);
    expect(z.tExp).toBe(s.scaleD - s.scaleL);
    expect([s.t0, s.t1]).toEqual([2e160, 3.6e160]);
  });

  it('show c̃ finite where c = L·L − r² divided back overflows to ∞', () => {
    const [, ray, sphere] = EXTREME_SPHERES[3]!;
    const s = sphereSteps(ray, sphere);
    expect(s.c).toBe(Infinity);
    expect(Number.isFinite(s.scaled!.c) && s.scaled!.c > 0).toBe(true);
    expect(s.result).toMatchObject({ hit: true, t: 2e160 });
  });

  for (const [what, ray, sphere, range] of EXTREME_SPHERES) {
    it(`map the scaled roots back bit for bit and keep the case: ${what}`, () => {
      const s = sphereSteps(ray, sphere, range);
      const z = s.scaled!;
      expect(z).not.toBeNull();
      expect(Object.is(pow2(z.t0, z.tExp), s.t0)).toBe(true);
      expect(Object.is(pow2(z.t1, z.tExp), s.t1)).toBe(true);
      expect(z.case).toBe(s.case);
      expect(Math.sign(z.disc)).toBe(s.discSign);
      if (s.result.hit) expect(s.result.t).toBe(s.chosen === 't0' ? s.t0 : s.t1);
    });
  }

  it('read the scaled values off the kernel: solving the scaled problem directly gives the same bits', () => {
    for (const [, ray, sphere, range] of EXTREME_SPHERES) {
      const z = sphereSteps(ray, sphere, range).scaled!;
      const direct = sphereSteps(
        { origin: z.L, direction: z.D },
        { center: v(0, 0, 0), radius: z.r },
        { tMin: pow2(range?.tMin ?? 0, -z.tExp), tMax: pow2(range?.tMax ?? Infinity, -z.tExp) },
      );
      expect(direct.scaled).toBeNull();
      expect([direct.a, direct.halfB, direct.c, direct.disc, direct.discTextbook]).toEqual([
        z.a,
        z.halfB,
        z.c,
        z.disc,
        z.discTextbook,
      ]);
      expect([direct.t0, direct.t1, direct.case]).toEqual([z.t0, z.t1, z.case]);
    }
  });

  it('say the scaled problem hits at a finite root whose t overflows, where the answer is beyond', () => {
    // |D| = 8.9e-308 beside |L| = 32 (vector sphere/t-overflow-both-beyond): t ≈ 2^1025·t̃.
    const s = sphereSteps(
      { origin: v(-32, 0, 0), direction: v(8.900295434028806e-308, 0, 0) },
      { center: v(0, 0, 0), radius: 8 },
    );
    const z = s.scaled!;
    expect([s.case, s.why, s.t0, s.t1]).toEqual(['beyond', 'overflow', Infinity, Infinity]);
    expect(z.case).toBe('hit');
    expect(Number.isFinite(z.t0) && Number.isFinite(z.t1)).toBe(true);
    expect(pow2(z.t0, z.tExp)).toBe(Infinity);
  });

  it('report no scaled problem for scenes whose squares stay in range (property)', () => {
    // ±m·10^k with 1 ≤ m < 10 and |k| ≤ 40, or 0: every square between 1e-80 and 1e82.
    const coord = fc.oneof(
      fc.constant(0),
      fc
        .tuple(fc.double({ min: -10, max: 10, noNaN: true }), fc.integer({ min: -40, max: 40 }))
        .filter(([m]) => Math.abs(m) >= 1)
        .map(([m, k]) => m * 10 ** k),
    );
    const small = fc.integer({ min: -40, max: 40 }).map((k) => 10 ** k);
    const vec = fc.tuple(coord, coord, coord).map(([x, y, z]) => v(x, y, z));
    fc.assert(
      fc.property(vec, vec, vec, small, (o, d, c, r) => {
        fc.pre(d.x !== 0 || d.y !== 0 || d.z !== 0);
        const s = sphereSteps({ origin: o, direction: d }, { center: c, radius: r });
        expect(s.scaled).toBeNull();
        expect([s.scaleD, s.scaleL]).toEqual([0, 0]);
      }),
      { seed: SEED, numRuns: 300 },
    );
    const plain = sphereSteps({ origin: O, direction: D }, { center: C, radius: 1 });
    expect([plain.scaled, plain.t0, plain.t1]).toEqual([null, 2, 3.6]);
  });

  it('map back exactly and keep the case for random scenes with |D| from 1e-200 to 1e-160 (property)', () => {
    const unit = fc.double({ min: -4, max: 4, noNaN: true });
    const vec = fc.tuple(unit, unit, unit).map(([x, y, z]) => v(x, y, z));
    const tiny = fc.integer({ min: 160, max: 200 }).map((k) => Number(`1e-${k}`));
    fc.assert(
      fc.property(vec, vec, vec, tiny, (o, d, c, k) => {
        fc.pre(Math.max(Math.abs(d.x), Math.abs(d.y), Math.abs(d.z)) > 0.01);
        const s = sphereSteps({ origin: o, direction: times(d, k) }, { center: c, radius: 1 });
        const z = s.scaled!;
        expect(z).not.toBeNull();
        expect(Number.isFinite(z.a) && z.a > 0).toBe(true);
        expect(z.case).toBe(s.case);
        if (s.discSign >= 0) {
          expect(Object.is(pow2(z.t0, z.tExp), s.t0)).toBe(true);
          expect(Object.is(pow2(z.t1, z.tExp), s.t1)).toBe(true);
        }
      }),
      { seed: SEED, numRuns: 300 },
    );
  });
});

describe('the plane steps at extreme scales', () => {
  // The default scene's plane (t = 7), every vector made tiny.
  const ray = (k: number): Ray => ({ origin: times(O, k), direction: times(D, k) });
  const plane = (k: number): Plane => ({
    point: times(v(0, -0.5, 0), k),
    normal: times(v(0.25, 1, 0), k),
  });

  it('show ñ·D̃ and ñ·W̃ finite and nonzero where n·D and n·(P₀ − O) divided back are 0', () => {
    const s = planeSteps(ray(1e-160), plane(1e-160));
    expect([s.denom, s.numer]).toEqual([-0, -0]);
    const z = s.scaled!;
    expect(z.denom).toBeLessThan(0);
    expect(z.numer).toBeLessThan(0);
    expect(z.n).toEqual(times(plane(1e-160).normal, 2 ** z.scaleN));
    expect(z.D).toEqual(times(ray(1e-160).direction, 2 ** z.scaleW));
    // t is the quotient of the scaled pair: the common power of two cancels.
    expect([s.t, z.tRaw, s.tRaw, z.case, s.case]).toEqual([7, 7, 7, 'hit', 'hit']);
  });

  it('keep t when the two scalings together pass 2^1024 (their product is +∞)', () => {
    const s = planeSteps(ray(1e-300), plane(1e-300));
    const z = s.scaled!;
    expect(z.scaleN + z.scaleW).toBeGreaterThan(1024);
    expect(Object.is(s.tRaw, s.t)).toBe(true);
    expect(z.tRaw).toBe(s.t);
    expect(Math.abs(s.t - 7)).toBeLessThan(1e-14);
  });

  it('read the scaled values off the kernel: solving the scaled problem directly gives the same bits', () => {
    for (const k of [1e-160, 1e-200, 1e-300]) {
      const z = planeSteps(ray(k), plane(k)).scaled!;
      const direct = planeSteps(
        { origin: v(0, 0, 0), direction: z.D },
        { point: z.W, normal: z.n },
      );
      expect(direct.scaled).toBeNull();
      expect([direct.denom, direct.numer, direct.tRaw, direct.case]).toEqual([
        z.denom,
        z.numer,
        z.tRaw,
        z.case,
      ]);
    }
  });

  it('report no scaled problem for ordinary scenes, and the same unguarded quotient', () => {
    const s = planeSteps(ray(1), plane(1));
    expect([s.scaled, s.t, s.tRaw]).toEqual([null, 7, 7]);
    // Only n tiny: the kernel scales nothing that decides the display (n·D is 1e-160).
    const tinyN = planeSteps(ray(1), {
      point: v(0, -0.5, 0),
      normal: times(v(0.25, 1, 0), 1e-140),
    });
    expect(tinyN.scaled).toBeNull();
    const parallel = planeSteps(ray(1e-160), {
      point: v(0, 5e-160, 1e-160),
      normal: v(0, 0, 1e-160),
    });
    expect([parallel.case, parallel.tRaw, parallel.scaled?.denom]).toEqual([
      'parallel',
      Infinity,
      0,
    ]);
  });
});
