// angleBetweenDeg against Math.acos (away from 0° and 180°, where acos is accurate) and at the
// exact angles. The seed is printed; replay with E2E_SEED=<n>.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { normalize } from 'rayhit';
import { angleBetweenDeg } from './angle';

const SEED = Number(process.env.E2E_SEED ?? Math.floor(Math.random() * 2 ** 31));
console.log(`angle.test: fast-check seed ${SEED} (replay with E2E_SEED=${SEED})`);

describe('angleBetweenDeg', () => {
  it('is exact where the angle is', () => {
    const x = { x: 1, y: 0, z: 0 };
    expect(angleBetweenDeg(x, x)).toBe(0);
    expect(angleBetweenDeg(x, { x: -1, y: 0, z: 0 })).toBe(180);
    expect(angleBetweenDeg(x, { x: 0, y: 1, z: 0 })).toBeCloseTo(90, 13);
    expect(angleBetweenDeg(x, normalize({ x: 1, y: 1, z: 0 }))).toBeCloseTo(45, 13);
    expect(angleBetweenDeg(x, { x: NaN, y: 0, z: 0 })).toBeNaN();
  });

  it('agrees with acos(a·b) to 1e-12 degrees for random unit vectors (seed printed)', () => {
    const c = fc.double({ min: -1, max: 1, noNaN: true });
    const unit = fc
      .tuple(c, c, c)
      .filter(([x, y, z]) => x * x + y * y + z * z > 1e-6)
      .map(([x, y, z]) => normalize({ x, y, z }));
    fc.assert(
      fc.property(unit, unit, (a, b) => {
        const cos = a.x * b.x + a.y * b.y + a.z * b.z;
        if (Math.abs(cos) > 0.99) return; // acos itself is inaccurate there
        const want = (Math.acos(cos) * 180) / Math.PI;
        expect(Math.abs(angleBetweenDeg(a, b) - want)).toBeLessThan(1e-12);
      }),
      { seed: SEED, numRuns: 2000 },
    );
  });

  it('keeps tiny angles that acos rounds to 0', () => {
    const a = { x: 1, y: 0, z: 0 };
    const b = normalize({ x: 1, y: 1e-9, z: 0 });
    expect(angleBetweenDeg(a, b)).toBeCloseTo((1e-9 * 180) / Math.PI, 20);
  });
});
