import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { brokenScale, clusterValues, unlerp } from './scale';
import { ftDomain, ftSamples, ftShape, ftYRange } from './ftScale';

const seed = Number(process.env.FC_SEED ?? Date.now() % 2 ** 31);
console.log(`scale.test.ts fast-check seed ${seed} (rerun with FC_SEED=${seed})`);

/** Doubles from ±1e-150 to ±1e150 and the extremes, the range the views must survive. */
const wild = fc.oneof(
  fc.double({ min: -1e150, max: 1e150, noNaN: true }),
  fc.integer({ min: -150, max: 150 }).map((k) => 10 ** k),
  fc.integer({ min: -150, max: 150 }).map((k) => -(10 ** k)),
  fc.constantFrom(0, Number.MAX_VALUE, -Number.MAX_VALUE, Number.MIN_VALUE, 4, 6),
);

describe('clusterValues', () => {
  it('keeps nearby values in one cluster', () => {
    expect(clusterValues([0, 4, 6])).toEqual([{ lo: 0, hi: 6 }]);
    expect(clusterValues([0, 1, 10])).toEqual([{ lo: 0, hi: 10 }]);
  });
  it('cuts a gap far wider than the cluster beside it', () => {
    expect(clusterValues([0, 1e8 - 1, 1e8 + 1])).toEqual([
      { lo: 0, hi: 0 },
      { lo: 1e8 - 1, hi: 1e8 + 1 },
    ]);
    expect(clusterValues([-1e150, 0, 1e-150, 1e150])).toEqual([
      { lo: -1e150, hi: -1e150 },
      { lo: 0, hi: 1e-150 },
      { lo: 1e150, hi: 1e150 },
    ]);
  });
  it('always cuts a gap that overflows', () => {
    expect(clusterValues([-Number.MAX_VALUE, Number.MAX_VALUE])).toHaveLength(2);
  });
  it('drops duplicates, -0 and non-finite values', () => {
    expect(clusterValues([5, 5, -0, 0, NaN, Infinity])).toEqual([{ lo: 0, hi: 5 }]);
    expect(clusterValues([])).toEqual([]);
  });
});

describe('unlerp', () => {
  it('is finite even when hi − lo overflows', () => {
    expect(unlerp(-Number.MAX_VALUE, Number.MAX_VALUE, 0)).toBe(0.5);
    expect(unlerp(3, 3, 3)).toBe(0.5);
  });
});

describe('brokenScale', () => {
  it('is plain linear when the values are close', () => {
    const s = brokenScale([0, 4, 6], 0, 600, {});
    expect(s.breaks).toEqual([]);
    const x0 = s.map(0);
    const x4 = s.map(4);
    const x6 = s.map(6);
    expect((x4 - x0) / (x6 - x0)).toBeCloseTo(4 / 6, 12);
  });
  it('puts a break between 0 and roots near 1e8 and keeps the roots apart', () => {
    const s = brokenScale([0, 1e8 - 1, 1e8 + 1], 0, 600);
    expect(s.breaks).toHaveLength(1);
    expect(s.map(1e8 + 1) - s.map(1e8 - 1)).toBeGreaterThan(100);
    expect(s.map(0)).toBeLessThan(s.breaks[0] as number);
  });
  it(`maps every value to a finite, ordered x inside the line (seed ${seed})`, () => {
    fc.assert(
      fc.property(fc.array(wild, { minLength: 1, maxLength: 8 }), (vals) => {
        const s = brokenScale(vals, 10, 500);
        const sorted = [...vals].sort((p, q) => p - q);
        let prev = -Infinity;
        for (const v of sorted) {
          const x = s.map(v);
          expect(Number.isFinite(x)).toBe(true);
          expect(x).toBeGreaterThanOrEqual(10);
          expect(x).toBeLessThanOrEqual(500);
          expect(x).toBeGreaterThanOrEqual(prev - 1e-9);
          prev = x;
        }
        for (const b of s.breaks) expect(Number.isFinite(b)).toBe(true);
      }),
      { seed, numRuns: 500 },
    );
  });
  it('maps NaN and ±∞ to finite positions', () => {
    const s = brokenScale([0, 1], 0, 100);
    for (const v of [NaN, Infinity, -Infinity]) expect(Number.isFinite(s.map(v))).toBe(true);
  });
});

describe('ftDomain', () => {
  it('fits roots, window and probe when they are close, with a margin', () => {
    const d = ftDomain([4, 6], [0, Infinity, 2]);
    expect(d.lo).toBeLessThan(0);
    expect(d.hi).toBeGreaterThan(6);
    expect(d.hi - d.lo).toBeLessThan(10);
  });
  it('leaves a far tMin off scale so that roots near 1e8 stay readable', () => {
    const d = ftDomain([1e8 - 1, 1e8 + 1], [0, Infinity]);
    expect(d.lo).toBeGreaterThan(1e8 - 2);
    expect(d.hi).toBeLessThan(1e8 + 2);
  });
  it('gives a lone root a neighbourhood', () => {
    const d = ftDomain([5], []);
    expect(d.lo).toBeLessThan(5);
    expect(d.hi).toBeGreaterThan(5);
  });
  it(`is finite and ordered for any focus and context (seed ${seed})`, () => {
    fc.assert(
      fc.property(fc.array(wild, { maxLength: 2 }), fc.array(wild, { maxLength: 3 }), (f, c) => {
        const d = ftDomain(f, c);
        expect(Number.isFinite(d.lo) && Number.isFinite(d.hi)).toBe(true);
        expect(d.hi).toBeGreaterThan(d.lo);
      }),
      { seed, numRuns: 500 },
    );
  });
});

describe('ftSamples and ftShape', () => {
  it('is zero at the roots and negative between them for a > 0', () => {
    const d = ftDomain([4, 6], [0]);
    const g = ftShape(1, -10, 24, [4, 6], d);
    expect(g(4) === 0).toBe(true);
    expect(g(6) === 0).toBe(true);
    expect(g(5)).toBeLessThan(0);
    expect(g(0)).toBeGreaterThan(0);
  });
  it('matches f(t) / (a·w²) for a well-scaled quadratic', () => {
    const d = { lo: 0, hi: 10 };
    const g = ftShape(2, -20, 48, [4, 6], d);
    for (const t of [0, 3, 5, 7.5, 10])
      expect(g(t)).toBeCloseTo((2 * t * t - 20 * t + 48) / (2 * 100), 12);
  });
  it('stays above zero with no roots (the vertex form)', () => {
    const d = ftDomain([5], []);
    const s = ftSamples(1, -10, 26, [], d, 50);
    for (const [, y] of s) expect(y).toBeGreaterThan(0);
  });
  it(`never yields a non-finite value (seed ${seed})`, () => {
    fc.assert(
      fc.property(wild, wild, wild, fc.array(wild, { maxLength: 2 }), (a, b, c, roots) => {
        const d = ftDomain(roots.length ? roots : [-b / (2 * a)], [0]);
        const s = ftSamples(a, b, c, roots, d, 20);
        for (const [t, y] of s) {
          expect(Number.isFinite(t)).toBe(true);
          expect(Number.isFinite(y)).toBe(true);
        }
        const yr = ftYRange(s);
        expect(Number.isFinite(yr.lo) && Number.isFinite(yr.hi) && yr.hi > yr.lo).toBe(true);
      }),
      { seed, numRuns: 500 },
    );
  });
});

describe('ftYRange', () => {
  it('includes zero and trims a tall side so the dip keeps ≥ 1/7 of the height', () => {
    const r = ftYRange([
      [0, 100],
      [1, -1],
      [2, 100],
    ]);
    expect(r.lo).toBeLessThan(-1);
    expect(r.hi).toBeLessThan(7);
    expect(r.hi).toBeGreaterThan(5.9);
  });
  it('shows some room under zero for a curve that stays above it', () => {
    const r = ftYRange([
      [0, 3],
      [1, 1],
      [2, 3],
    ]);
    expect(r.lo).toBeLessThan(0);
    expect(r.hi).toBeGreaterThan(3);
  });
});
