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

  it('says when an answer is what it is only because a number left the float range', () => {
    // A finite t whose point O + tD overflows (vector plane/point-overflow-far-t): n·D is shown.
    const p = planeSteps(
      { origin: v(0, 0, 0), direction: v(1e10, 0, 1e-300) },
      { point: v(0, 0, 1), normal: v(0, 0, 1) },
    );
    expect([p.case, p.overflow, p.denom, p.numer, p.tRaw]).toEqual([
      'invalid-input',
      true,
      1e-300,
      1,
      1 / 1e-300, // the quotient as the kernel divides it
    ]);
    const bad = planeSteps(
      { origin: v(0, 0, 0), direction: v(0, 0, 0) },
      { point: v(0, 0, 1), normal: v(0, 0, 1) },
    );
    expect([bad.case, bad.overflow, bad.denom]).toEqual(['invalid-input', false, NaN]);
    // The sphere: the hit's point past MAX (sphere/point-overflow-just-past) …
    const far = sphereSteps(
      { origin: v(1.7976931348623157e308, 0, 0), direction: v(1, 0, 0) },
      { center: v(1.7976931348623157e308, 0, 0), radius: 9.9792015476736e291 },
    );
    expect([far.case, far.why]).toEqual(['invalid-input', 'overflow']);
    // … the entry root below −MAX with tMin = −∞ (sphere/t-overflow-entry-behind) …
    const tiny = { origin: v(15.9921875, 0, 0), direction: v(8.900295434028806e-308, 0, 0) };
    const all = { tMin: -Infinity, tMax: Infinity };
    const behind = sphereSteps(tiny, { center: v(0, 0, 0), radius: 16 }, all);
    expect([behind.case, behind.why, behind.t0]).toEqual(['behind', 'overflow', -Infinity]);
    // … both roots past +MAX with tMax = +∞ (sphere/t-overflow-both-beyond) …
    const ahead = sphereSteps(
      { origin: v(-32, 0, 0), direction: v(8.900295434028806e-308, 0, 0) },
      { center: v(0, 0, 0), radius: 8 },
    );
    expect([ahead.case, ahead.why]).toEqual(['beyond', 'overflow']);
    // … while an ordinary behind, beyond and invalid input keep their own reasons.
    const ray = { origin: v(0, 0, 5), direction: v(0, 0, 1) };
    expect(sphereSteps(ray, { center: v(0, 0, 0), radius: 1 }).why).toBe('both-behind');
    expect(sphereSteps(ray, { center: v(0, 0, 20), radius: 1 }, { tMax: 2 }).why).toBe('beyond');
    expect(
      sphereSteps({ ...ray, direction: v(0, 0, 0) }, { center: v(0, 0, 0), radius: 1 }).why,
    ).toBe('invalid-input');
  });
});
