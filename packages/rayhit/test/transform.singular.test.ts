// An exactly singular matrix whose cofactor expansion rounds to a nonzero det must not be
// inverted: before mat4Invert compared |det| with its rounding-error bound, the transformed
// plane answered a hit at t = 5 here (found by transform.property.test.ts, seed 8321951).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  intersectRayTransformedPlane,
  intersectRayTransformedSphere,
  mat4Compose,
  mat4Invert,
  type Mat4,
} from '../src/index.js';
import { SEED, uniform } from './support/families.js';

console.log(`transform.singular.test: fast-check seed ${SEED} (replay with RAYHIT_SEED=${SEED})`);

const INVALID = { hit: false, reason: 'invalid-input' };

describe('exactly singular matrices whose floating-point det is not 0', () => {
  // Linear part (column-major) with rows 0 and 1 equal: rank 2, det exactly 0.
  const m: Mat4 = [6.43, 6.43, 8.7, 0, 3.75, 3.75, 6.78, 0, 7.13, 7.13, 2.39, 0, 0, 0, 0, 1];
  const ray = { origin: { x: -5, y: 5, z: 0 }, direction: { x: 1, y: -1, z: 0 } };

  it('mat4Invert refuses two equal rows', () => {
    expect(mat4Invert(m)).toBeNull(); // was: a finite inverse with entries ~3e15
  });

  it('the transformed plane answers invalid-input, not a hit', () => {
    const plane = { point: { x: 0, y: 0, z: 0 }, normal: { x: 0, y: 0, z: 1 } };
    expect(intersectRayTransformedPlane(ray, plane, m)).toEqual(INVALID); // was: hit, t = 5
  });

  it('the transformed sphere answers invalid-input', () => {
    const sphere = { center: { x: 0, y: 0, z: 0 }, radius: 1 };
    expect(intersectRayTransformedSphere(ray, sphere, m)).toEqual(INVALID); // was: no-real-roots
  });

  it('any rotation and scale with two rows of the linear part made equal (1000 cases)', () => {
    const angle = uniform(-180, 180);
    const scale = uniform(-1, 1).map((e) => 10 ** e);
    const arb = fc.record({
      T: fc.tuple(uniform(-100, 100), uniform(-100, 100), uniform(-100, 100)),
      R: fc.tuple(angle, angle, angle),
      S: fc.tuple(scale, scale, scale),
      r: fc.integer({ min: 0, max: 2 }),
    });
    fc.assert(
      fc.property(arb, ({ T, R, S, r }) => {
        const v = (a: number[]) => ({ x: a[0]!, y: a[1]!, z: a[2]! });
        const e = mat4Compose(v(T), v(R), v(S));
        const r2 = (r + 1) % 3;
        for (const j of [0, 1, 2]) e[j * 4 + r2] = e[j * 4 + r]!;
        expect(mat4Invert(e), `rows ${r} and ${r2} equal`).toBeNull();
      }),
      { seed: SEED, numRuns: 1000 },
    );
  });
});
