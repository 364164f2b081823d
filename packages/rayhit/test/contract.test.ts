// Every row of the contract's case table, asserted on exact values where the answer is exact.
import { describe, expect, it } from 'vitest';
import {
  intersectRayPlane,
  intersectRayPlaneF32,
  intersectRaySphere,
  intersectRaySphereF32,
  planeSteps,
  sphereSteps,
  type Intersection,
  type Vec3,
} from '../src/index.js';

const v = (x: number, y: number, z: number): Vec3 => ({ x, y, z });
const R = (o: Vec3, d: Vec3) => ({ origin: o, direction: d });

function hitOf(r: Intersection) {
  if (!r.hit) throw new Error(`expected a hit, got ${r.reason}`);
  return r;
}

describe('ray–plane', () => {
  const ground = { point: v(0, 0, 0), normal: v(0, 1, 0) };

  it('hits a plane ahead at t = n·(P₀−O)/(n·D)', () => {
    const r = hitOf(
      intersectRayPlane(R(v(1, 4, 0), v(0, -2, 0)), { point: v(5, 1, 7), normal: v(0, 3, 0) }),
    );
    expect(r.t).toBe(1.5); // n·(P₀−O) = 3·(1−4) = −9, n·D = −6
    expect(r.point).toEqual(v(1, 1, 0));
    expect(r.normal).toEqual(v(0, 1, 0));
    expect(r.frontFace).toBe(true);
  });

  it('reports the back face when the ray travels along the normal', () => {
    const r = hitOf(intersectRayPlane(R(v(0, -1, 0), v(0, 1, 0)), ground));
    expect(r.t).toBe(1);
    expect(r.frontFace).toBe(false);
    expect(r.normal).toEqual(v(0, 1, 0));
  });

  it('is behind when t < tMin and beyond when t > tMax', () => {
    expect(intersectRayPlane(R(v(0, 1, 0), v(0, 1, 0)), ground)).toEqual({
      hit: false,
      reason: 'behind',
    });
    expect(intersectRayPlane(R(v(0, 5, 0), v(0, -1, 0)), ground, { tMax: 4 })).toEqual({
      hit: false,
      reason: 'beyond',
    });
  });

  it('includes both ends of the closed range', () => {
    expect(
      hitOf(intersectRayPlane(R(v(0, 5, 0), v(0, -1, 0)), ground, { tMin: 5, tMax: 5 })).t,
    ).toBe(5);
    expect(
      intersectRayPlane(R(v(0, 5, 0), v(0, -1, 0)), ground, { tMin: 5.000000000000001 }).hit,
    ).toBe(false);
  });

  it('is parallel, never t = ±Infinity, when D·n = 0 and the origin is off the plane', () => {
    expect(intersectRayPlane(R(v(0, 1, 0), v(1, 0, 0)), ground)).toEqual({
      hit: false,
      reason: 'parallel',
    });
    expect(planeSteps(R(v(0, 1, 0), v(1, 0, 0)), ground).tRaw).toBe(-Infinity);
  });

  it('is in-plane when D·n = 0 and the origin is on the plane (numer/denom would be NaN)', () => {
    expect(intersectRayPlane(R(v(3, 0, 2), v(1, 0, 1)), ground)).toEqual({
      hit: false,
      reason: 'in-plane',
    });
    expect(planeSteps(R(v(3, 0, 2), v(1, 0, 1)), ground).tRaw).toBeNaN();
  });

  it('is parallel when near-parallel makes t overflow', () => {
    const r = intersectRayPlane(R(v(0, 1e150, 0), v(1, -1e-160, 0)), ground);
    expect(r).toEqual({ hit: false, reason: 'parallel' });
  });

  it('keeps a huge but finite t from a near-parallel ray', () => {
    const r = hitOf(intersectRayPlane(R(v(0, 1, 0), v(1, -1e-200, 0)), ground));
    expect(r.t).toBe(1e200);
  });

  it('hits at t = 0 when the origin is on the plane and D crosses it', () => {
    const r = hitOf(intersectRayPlane(R(v(2, 0, 0), v(0, 1, 0)), ground));
    expect(r.t).toBe(0);
    expect(r.point).toEqual(v(2, 0, 0));
  });

  it('is unchanged in t by the length of the normal; the normal comes back unit', () => {
    const a = hitOf(
      intersectRayPlane(R(v(0, 3, 0), v(0, -1, 0)), {
        point: v(0, 0, 0),
        normal: v(0, 2 ** -470, 0),
      }),
    );
    const b = hitOf(
      intersectRayPlane(R(v(0, 3, 0), v(0, -1, 0)), {
        point: v(0, 0, 0),
        normal: v(0, 2 ** 470, 0),
      }),
    );
    expect(a.t).toBe(3);
    expect(b.t).toBe(3);
    expect(a.normal).toEqual(v(0, 1, 0));
  });
});

describe('ray–sphere', () => {
  const unit = { center: v(0, 0, 0), radius: 1 };

  it('returns the nearer root when both are ahead, front face', () => {
    const r = hitOf(intersectRaySphere(R(v(0, 0, -5), v(0, 0, 1)), unit));
    expect(r).toEqual({
      hit: true,
      t: 4,
      point: v(0, 0, -1),
      normal: v(0, 0, -1),
      frontFace: true,
    });
  });

  it('measures t in units of |D| (D not normalised)', () => {
    expect(hitOf(intersectRaySphere(R(v(0, 0, -5), v(0, 0, 4)), unit)).t).toBe(1);
  });

  it('returns the exit point when the origin is inside, back face', () => {
    const r = hitOf(
      intersectRaySphere(R(v(0, 0, 0), v(0, 0, 1)), { center: v(0, 0, 0), radius: 2 }),
    );
    expect(r).toEqual({ hit: true, t: 2, point: v(0, 0, 2), normal: v(0, 0, 1), frontFace: false });
    const s = sphereSteps(R(v(0, 0, 0), v(0, 0, 1)), { center: v(0, 0, 0), radius: 2 });
    expect([s.t0, s.t1, s.chosen, s.why]).toEqual([-2, 2, 't1', 'far-root']);
  });

  it('has no real roots when the discriminant is negative', () => {
    expect(intersectRaySphere(R(v(0, 2, -5), v(0, 0, 1)), unit)).toEqual({
      hit: false,
      reason: 'no-real-roots',
    });
  });

  it('hits a tangent ray at the double root', () => {
    const r = hitOf(intersectRaySphere(R(v(0, 1, -5), v(0, 0, 1)), unit));
    expect(r.t).toBe(5);
    expect(r.point).toEqual(v(0, 1, 0));
    expect(r.normal).toEqual(v(0, 1, 0));
    const s = sphereSteps(R(v(0, 1, -5), v(0, 0, 1)), unit);
    expect([s.disc, s.why]).toEqual([0, 'tangent']);
  });

  it('is behind when both roots are before tMin', () => {
    expect(intersectRaySphere(R(v(0, 0, 5), v(0, 0, 1)), unit)).toEqual({
      hit: false,
      reason: 'behind',
    });
  });

  it('is beyond when roots exist but none is in range and some are ≥ tMin', () => {
    expect(intersectRaySphere(R(v(0, 0, -5), v(0, 0, 1)), unit, { tMax: 3 })).toEqual({
      hit: false,
      reason: 'beyond',
    });
    // t0 < tMin and t1 > tMax: the window falls between the roots
    expect(intersectRaySphere(R(v(0, 0, -5), v(0, 0, 1)), unit, { tMin: 4.5, tMax: 5.5 })).toEqual({
      hit: false,
      reason: 'beyond',
    });
  });

  it('takes the far root when tMin cuts off the near one', () => {
    expect(hitOf(intersectRaySphere(R(v(0, 0, -5), v(0, 0, 1)), unit, { tMin: 4.5 })).t).toBe(6);
  });

  it('hits at t = 0 from the surface when tMin = 0, and takes the far root when tMin > 0', () => {
    const inward = R(v(0, 0, -1), v(0, 0, 1));
    expect(hitOf(intersectRaySphere(inward, unit)).t).toBe(0);
    expect(hitOf(intersectRaySphere(inward, unit, { tMin: 1e-9 })).t).toBe(2);
    const outward = R(v(0, 0, 1), v(0, 0, 1));
    expect(hitOf(intersectRaySphere(outward, unit)).t).toBe(0);
    expect(intersectRaySphere(outward, unit, { tMin: 1e-9 })).toEqual({
      hit: false,
      reason: 'behind',
    });
  });

  it('is correct at magnitudes 1e150 and 1e-150 (no overflow, no underflow)', () => {
    for (const s of [2 ** 500, 2 ** -500, 1e150, 1e-150]) {
      const r = hitOf(
        intersectRaySphere(R(v(0, 0, -5 * s), v(0, 0, s)), { center: v(0, 0, 0), radius: s }),
      );
      expect(r.t).toBeCloseTo(4, 12);
      expect(r.normal.z).toBeCloseTo(-1, 12);
    }
    // direction and geometry at opposite extremes: t = 4e300 is still representable
    const far = hitOf(
      intersectRaySphere(R(v(0, 0, -5e150), v(0, 0, 1e-150)), {
        center: v(0, 0, 0),
        radius: 1e150,
      }),
    );
    expect(far.t / 4e300).toBeCloseTo(1, 12);
  });

  it('finds a small sphere 1e8 radii away that the textbook formula loses', () => {
    const r = hitOf(intersectRaySphere(R(v(0, 0.5, -1e8), v(0, 0, 1)), unit));
    expect(Math.abs(r.t - (1e8 - Math.sqrt(0.75)))).toBeLessThan(1e-7);
  });

  it('runs the same contract in float32', () => {
    const r = hitOf(intersectRaySphereF32(R(v(0, 0, -5), v(0, 0, 1)), unit));
    expect(r.t).toBe(4);
    expect(
      intersectRayPlaneF32(R(v(0, 1, 0), v(1, 0, 0)), { point: v(0, 0, 0), normal: v(0, 1, 0) }),
    ).toEqual({
      hit: false,
      reason: 'parallel',
    });
    // 1e150 is not a float32: the float32 contract sees Infinity
    expect(intersectRaySphereF32(R(v(0, 0, -1e150), v(0, 0, 1)), unit)).toEqual({
      hit: false,
      reason: 'invalid-input',
    });
  });
});

describe('invalid input', () => {
  const good = {
    ray: R(v(0, 0, -5), v(0, 0, 1)),
    sphere: { center: v(0, 0, 0), radius: 1 },
    plane: { point: v(0, 0, 0), normal: v(0, 0, 1) },
  };
  const bad = [NaN, Infinity, -Infinity];
  const invalid = { hit: false, reason: 'invalid-input' };

  it('rejects NaN and ±Infinity in every field, never a hit, never NaN', () => {
    for (const x of bad) {
      for (const field of ['ox', 'oy', 'oz', 'dx', 'dy', 'dz'] as const) {
        const o = { ...good.ray.origin };
        const d = { ...good.ray.direction };
        const key = field[1] as 'x' | 'y' | 'z';
        if (field[0] === 'o') (o as { [k: string]: number })[key] = x;
        else (d as { [k: string]: number })[key] = x;
        expect(intersectRaySphere(R(o, d), good.sphere)).toEqual(invalid);
        expect(intersectRayPlane(R(o, d), good.plane)).toEqual(invalid);
      }
      expect(intersectRaySphere(good.ray, { center: v(0, x, 0), radius: 1 })).toEqual(invalid);
      expect(intersectRaySphere(good.ray, { center: v(0, 0, 0), radius: x })).toEqual(invalid);
      expect(intersectRayPlane(good.ray, { point: v(x, 0, 0), normal: v(0, 0, 1) })).toEqual(
        invalid,
      );
      expect(intersectRayPlane(good.ray, { point: v(0, 0, 0), normal: v(0, x, 1) })).toEqual(
        invalid,
      );
    }
  });

  it('rejects a zero direction, a zero normal and radius ≤ 0', () => {
    expect(intersectRaySphere(R(v(0, 0, 0), v(0, 0, 0)), good.sphere)).toEqual(invalid);
    expect(intersectRayPlane(R(v(0, 0, 0), v(0, 0, 0)), good.plane)).toEqual(invalid);
    expect(intersectRayPlane(good.ray, { point: v(0, 0, 0), normal: v(0, 0, 0) })).toEqual(invalid);
    for (const r of [0, -0, -1])
      expect(intersectRaySphere(good.ray, { center: v(0, 0, 0), radius: r })).toEqual(invalid);
  });

  it('rejects tMin > tMax and NaN bounds, accepts infinite bounds', () => {
    for (const range of [{ tMin: 2, tMax: 1 }, { tMin: NaN }, { tMax: NaN }]) {
      expect(intersectRaySphere(good.ray, good.sphere, range)).toEqual(invalid);
      expect(intersectRayPlane(good.ray, good.plane, range)).toEqual(invalid);
    }
    expect(
      hitOf(intersectRaySphere(good.ray, good.sphere, { tMin: -Infinity, tMax: Infinity })).t,
    ).toBe(4);
  });

  it('never throws on structurally broken input', () => {
    const junk = [
      null,
      undefined,
      {},
      { origin: null },
      { origin: { x: '1', y: 0, z: 0 }, direction: v(0, 0, 1) },
    ];
    for (const j of junk) {
      expect(intersectRaySphere(j as never, good.sphere)).toEqual(invalid);
      expect(intersectRayPlane(j as never, good.plane)).toEqual(invalid);
      expect(intersectRaySphere(good.ray, j as never)).toEqual(invalid);
      expect(intersectRayPlane(good.ray, j as never)).toEqual(invalid);
    }
  });
});
