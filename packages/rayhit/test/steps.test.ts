import { describe, expect, it } from 'vitest';
import { planeSteps, sphereSteps, sphereVariant } from '../src/index.js';

const v = (x: number, y: number, z: number) => ({ x, y, z });

describe('intermediate values for the page', () => {
  it('gives the plane denominator, numerator and the unguarded t', () => {
    const s = planeSteps(
      { origin: v(0, 4, 0), direction: v(0, -2, 0) },
      { point: v(0, 1, 0), normal: v(0, 1, 0) },
    );
    expect([s.valid, s.denom, s.numer, s.tRaw, s.t, s.case]).toEqual([
      true,
      -2,
      -3,
      1.5,
      1.5,
      'hit',
    ]);
  });

  it('gives a, b, c, both discriminants and both roots for the sphere', () => {
    const s = sphereSteps(
      { origin: v(0, 0, -5), direction: v(0, 0, 2) },
      { center: v(0, 0, 0), radius: 3 },
    );
    expect(s.L).toEqual(v(0, 0, -5));
    expect([s.a, s.halfB, s.b, s.c]).toEqual([4, -10, -20, 16]);
    expect(s.discTextbook).toBe(400 - 4 * 4 * 16);
    expect(s.discRtg).toBe(s.discTextbook);
    expect(s.disc).toBe(36);
    expect(s.sqrtDisc).toBe(6);
    expect([s.t0, s.t1, s.chosen, s.why, s.case]).toEqual([1, 4, 't0', 'nearer-root', 'hit']);
  });

  it('shows the textbook discriminant cancelling where the RTG one does not', () => {
    // r = 1 at 1e8: b'² and a·c are both ≈ 1e16 and their difference (0.75) is below their ulp.
    const s = sphereSteps(
      { origin: v(0, 0.5, -1e8), direction: v(0, 0, 1) },
      { center: v(0, 0, 0), radius: 1 },
    );
    expect(s.discRtg).toBeCloseTo(3, 6);
    expect(Math.abs(s.discTextbook - 3)).toBeGreaterThan(0.5);
  });

  it('marks invalid input with NaN intermediates', () => {
    const s = sphereSteps(
      { origin: v(0, 0, 0), direction: v(0, 0, 0) },
      { center: v(0, 0, 0), radius: 1 },
    );
    expect(s.valid).toBe(false);
    expect(s.a).toBeNaN();
    expect(s.why).toBe('invalid-input');
  });
});

describe('formula variants', () => {
  const inside = [
    { origin: v(0, 0, 0), direction: v(0, 0, 1) },
    { center: v(0, 0, 0), radius: 2 },
  ] as const;

  it('textbook min() of the roots misses from inside; the others return the exit', () => {
    expect(sphereVariant('textbook', 'f64', ...inside)).toMatchObject({
      hit: false,
      reason: 'behind',
      t0: -2,
      t1: 2,
    });
    for (const name of ['halfB', 'stable', 'rtg'] as const) {
      expect(sphereVariant(name, 'f64', ...inside)).toMatchObject({ hit: true, t: 2 });
    }
  });

  it('float32 textbook loses a sphere 4096 radii away that float32 RTG keeps', () => {
    const ray = { origin: v(0, 0.5, -4096), direction: v(0, 0, 1) };
    const s = { center: v(0, 0, 0), radius: 1 };
    const exact = 4096 - Math.sqrt(0.75);
    const rtg = sphereVariant('rtg', 'f32', ray, s);
    const tb = sphereVariant('textbook', 'f32', ray, s);
    expect(rtg.hit).toBe(true);
    expect(Math.abs(rtg.t - exact)).toBeLessThan(1e-3);
    expect(!tb.hit || Math.abs(tb.t - exact) > 1e-2).toBe(true);
  });

  it('answers invalid-input for an unknown variant or precision, never throws', () => {
    expect(sphereVariant('nope' as never, 'f64', ...inside).reason).toBe('invalid-input');
    expect(sphereVariant('rtg', 'f16' as never, ...inside).reason).toBe('invalid-input');
  });
});
