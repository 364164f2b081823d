// The kernels' entry points agree with one another bit for bit. intersectRaySphere and
// intersectRayPlane are written out in one function each (so that V8 compiles them with the
// kernel inlined) and build their result themselves; sphereSteps/planeSteps build theirs from
// the out-parameter form (solveSphere/solvePlane). Over random families and any finite doubles,
// both must give the same object. The batch kernels read their primitive once per batch: a
// non-number there must make every ray invalid-input, never a coerced value or a throw.
// The seed is printed; replay with RAYHIT_SEED=<seed>.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  REASON_CODE,
  intersectPlaneBatch,
  intersectRayPlane,
  intersectRaySphere,
  intersectSphereBatch,
  planeSteps,
  sphereSteps,
  type Plane,
  type Range,
  type Ray,
  type Sphere,
} from '../src/index.js';
import type { PlaneInput, SphereInput, V3 } from '../../../vectors/oracle.js';
import {
  PLANE_FAMILIES,
  SEED,
  SPHERE_FAMILIES,
  planeAnywhere,
  sphereAnywhere,
} from './support/families.js';

console.log(`kernel-entry.test: fast-check seed ${SEED} (replay with RAYHIT_SEED=${SEED})`);

const v = (a: V3) => ({ x: a[0], y: a[1], z: a[2] });
const rayOf = (s: { origin: V3; direction: V3 }): Ray => ({
  origin: v(s.origin),
  direction: v(s.direction),
});
const rangeOf = (s: { tMin: number; tMax: number }): Range => ({ tMin: s.tMin, tMax: s.tMax });
const sphereOf = (s: SphereInput): Sphere => ({ center: v(s.center), radius: s.radius });
const planeOf = (p: PlaneInput): Plane => ({ point: v(p.point), normal: v(p.normal) });

const RUNS = 2_000;

describe('intersectRaySphere equals the steps path (solveSphere + sphereIntersection)', () => {
  for (const fam of [...SPHERE_FAMILIES, { name: 'any finite doubles', arb: sphereAnywhere }]) {
    it(`${fam.name}: the same result object, bit for bit`, () => {
      fc.assert(
        fc.property(fam.arb, (s) => {
          const ray = rayOf(s);
          const got = intersectRaySphere(ray, sphereOf(s), rangeOf(s));
          expect(got).toStrictEqual(sphereSteps(ray, sphereOf(s), rangeOf(s)).result);
        }),
        { seed: SEED, numRuns: RUNS },
      );
    });
  }
});

describe('intersectRayPlane equals the steps path (solvePlane + planeIntersection)', () => {
  for (const fam of [...PLANE_FAMILIES, { name: 'any finite doubles', arb: planeAnywhere }]) {
    it(`${fam.name}: the same result object, bit for bit`, () => {
      fc.assert(
        fc.property(fam.arb, (p) => {
          const ray = rayOf(p);
          const got = intersectRayPlane(ray, planeOf(p), rangeOf(p));
          expect(got).toStrictEqual(planeSteps(ray, planeOf(p), rangeOf(p)).result);
        }),
        { seed: SEED, numRuns: RUNS },
      );
    });
  }
});

describe('batch kernels: a primitive or range that is not all numbers', () => {
  const rays = {
    ox: Float64Array.of(0, 0),
    oy: Float64Array.of(0, 0),
    oz: Float64Array.of(-5, -5),
    dx: Float64Array.of(0, 0.1),
    dy: Float64Array.of(0, 0),
    dz: Float64Array.of(1, 1),
  };
  const out = () => ({ t: new Float64Array(2), reason: new Uint8Array(2) });
  const bad: unknown[] = ['1', null, undefined, 1n, true, {}];

  it('sphere: every ray is invalid-input with t NaN, and nothing throws', () => {
    for (const x of bad) {
      for (const s of [
        { center: { x, y: 0, z: 0 }, radius: 1 },
        { center: { x: 0, y: 0, z: 0 }, radius: x },
        { center: x, radius: 1 },
      ]) {
        const o = out();
        expect(intersectSphereBatch(rays, s as Sphere, undefined, o)).toBe(0);
        expect([...o.reason]).toEqual([REASON_CODE['invalid-input'], 6]);
        expect([...o.t]).toEqual([NaN, NaN]);
      }
      if (x === null || x === undefined) continue; // a missing bound is the default, as per call
      const o = out();
      const range = { tMin: x } as Range;
      expect(intersectSphereBatch(rays, { center: v([0, 0, 0]), radius: 1 }, range, o)).toBe(0);
      expect([...o.reason]).toEqual([6, 6]);
    }
  });

  it('plane: every ray is invalid-input with t NaN, and nothing throws', () => {
    for (const x of bad) {
      for (const p of [
        { point: { x: 0, y: 0, z: 0 }, normal: { x: 0, y: 0, z: x } },
        { point: { x, y: 0, z: 0 }, normal: { x: 0, y: 0, z: 1 } },
        { point: x, normal: { x: 0, y: 0, z: 1 } },
      ]) {
        const o = out();
        expect(intersectPlaneBatch(rays, p as Plane, undefined, o)).toBe(0);
        expect([...o.reason]).toEqual([6, 6]);
        expect([...o.t]).toEqual([NaN, NaN]);
      }
      if (x === null || x === undefined) continue;
      const o = out();
      const range = { tMax: x } as Range;
      const plane = { point: v([0, 0, 0]), normal: v([0, 0, 1]) };
      expect(intersectPlaneBatch(rays, plane, range, o)).toBe(0);
      expect([...o.reason]).toEqual([6, 6]);
    }
  });

  it('the same primitive as numbers hits both rays (the check is not too strict)', () => {
    const o = out();
    expect(intersectSphereBatch(rays, { center: v([0, 0, 0]), radius: 1 }, undefined, o)).toBe(2);
    expect(o.t[0]).toBe(4);
    const p = out();
    const plane = { point: v([0, 0, 0]), normal: v([0, 0, 1]) };
    expect(intersectPlaneBatch(rays, plane, { tMin: 0, tMax: 10 }, p)).toBe(2);
    expect([...p.t]).toEqual([5, 5]);
  });
});

describe('regressions', () => {
  it('the sphere normal is unit when P − C is so small that its squares underflow (seed 403461917)', () => {
    // r / |C| ≈ 1e-162: in the kernel's scaled units v = P − C is about 1e-162 and v·v subnormal
    const ray = { origin: v([0, 0, 0]), direction: v([0, 0, -1.5777301959813793e-30]) };
    const sphere = { center: v([0, 0, -1.727257337015778e278]), radius: 2.2289140619059922e116 };
    const got = intersectRaySphere(ray, sphere);
    expect(got.hit).toBe(true);
    if (got.hit) expect(got.normal).toEqual({ x: 0, y: 0, z: 1 });
    expect(sphereSteps(ray, sphere).result).toStrictEqual(got);
  });
});
