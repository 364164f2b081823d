import { describe, expect, it } from 'vitest';
import {
  intersectRaySphere,
  intersectRayTransformedPlane,
  intersectRayTransformedSphere,
  mat4Compose,
  mat4Identity,
  mat4Invert,
  mat4Multiply,
  mat4TransformPoint,
  mat4TransformVector,
  transformNormal,
  type Intersection,
  type Vec3,
} from '../src/index.js';

const v = (x: number, y: number, z: number): Vec3 => ({ x, y, z });
const unitSphere = { center: v(0, 0, 0), radius: 1 };

function hitOf(r: Intersection) {
  if (!r.hit) throw new Error(`expected a hit, got ${r.reason}`);
  return r;
}

function close(a: Vec3, b: Vec3, eps = 1e-12) {
  expect(Math.abs(a.x - b.x)).toBeLessThan(eps);
  expect(Math.abs(a.y - b.y)).toBeLessThan(eps);
  expect(Math.abs(a.z - b.z)).toBeLessThan(eps);
}

describe('matrices', () => {
  it('inverts a composed transform to the identity', () => {
    const m = mat4Compose(v(1, -2, 3), v(30, 45, -60), v(2, 0.5, 3));
    const inv = mat4Invert(m);
    expect(inv).not.toBeNull();
    const id = mat4Multiply(m, inv as number[]);
    mat4Identity().forEach((x, i) => expect(Math.abs((id[i] as number) - x)).toBeLessThan(1e-14));
  });

  it('applies translation to points but not to vectors', () => {
    const m = mat4Compose(v(5, 6, 7), v(0, 0, 0), v(1, 1, 1));
    expect(mat4TransformPoint(m, v(1, 2, 3))).toEqual(v(6, 8, 10));
    expect(mat4TransformVector(m, v(1, 2, 3))).toEqual(v(1, 2, 3));
  });

  it('rotates with the three.js XYZ Euler convention (90° about z takes x to y)', () => {
    close(
      mat4TransformVector(mat4Compose(v(0, 0, 0), v(0, 0, 90), v(1, 1, 1)), v(1, 0, 0)),
      v(0, 1, 0),
    );
    close(
      mat4TransformVector(mat4Compose(v(0, 0, 0), v(90, 0, 0), v(1, 1, 1)), v(0, 1, 0)),
      v(0, 0, 1),
    );
  });

  it('refuses singular, non-affine and non-finite matrices', () => {
    expect(mat4Invert(mat4Compose(v(0, 0, 0), v(0, 0, 0), v(1, 0, 1)))).toBeNull();
    const projective = mat4Identity();
    projective[3] = 1;
    expect(mat4Invert(projective)).toBeNull();
    const nan = mat4Identity();
    nan[5] = NaN;
    expect(mat4Invert(nan)).toBeNull();
    expect(mat4Invert([1, 2, 3])).toBeNull();
  });
});

describe('transformed primitives', () => {
  it('keeps t the same in object and world space (direction not renormalised)', () => {
    const m = mat4Compose(v(0, 0, 10), v(0, 0, 0), v(2, 2, 2)); // a sphere of radius 2 at z = 10
    const ray = { origin: v(0, 0, 0), direction: v(0, 0, 1) };
    const world = hitOf(intersectRaySphere(ray, { center: v(0, 0, 10), radius: 2 }));
    const placed = hitOf(intersectRayTransformedSphere(ray, unitSphere, m));
    expect(placed.t).toBe(world.t);
    expect(placed.t).toBe(8);
    close(placed.point, v(0, 0, 8));
    close(placed.normal, v(0, 0, -1));
  });

  it('intersects a non-uniformly scaled sphere as an ellipsoid with the (M⁻¹)ᵀ normal', () => {
    const m = mat4Compose(v(0, 0, 0), v(0, 0, 0), v(4, 1, 1)); // x²/16 + y² + z² = 1
    // Along x the surface is at x = −4; along y at y = −1.
    expect(
      hitOf(
        intersectRayTransformedSphere(
          { origin: v(-10, 0, 0), direction: v(1, 0, 0) },
          unitSphere,
          m,
        ),
      ).t,
    ).toBe(6);
    expect(
      hitOf(
        intersectRayTransformedSphere(
          { origin: v(0, -10, 0), direction: v(0, 1, 0) },
          unitSphere,
          m,
        ),
      ).t,
    ).toBe(9);
    // At a generic point the normal is ∇(x²/16 + y² + z²) = (x/8, 2y, 2z), not the position.
    const r = hitOf(
      intersectRayTransformedSphere({ origin: v(2, -10, 0), direction: v(0, 1, 0) }, unitSphere, m),
    );
    const p = r.point;
    expect((p.x * p.x) / 16 + p.y * p.y + p.z * p.z).toBeCloseTo(1, 12);
    const g = v(p.x / 8, 2 * p.y, 2 * p.z);
    const gl = Math.hypot(g.x, g.y, g.z);
    close(r.normal, v(g.x / gl, g.y / gl, g.z / gl));
    // Carrying the normal with M instead of (M⁻¹)ᵀ gives a visibly different direction.
    const wrong = mat4TransformVector(m, v(p.x / 4, p.y, p.z));
    const wl = Math.hypot(wrong.x, wrong.y, wrong.z);
    expect(Math.abs(wrong.x / wl - r.normal.x)).toBeGreaterThan(0.3);
  });

  it('moves a plane with translation and rotation', () => {
    // The ground plane y = 0 rotated 90° about z becomes x = 0, then moved to x = 3.
    const m = mat4Compose(v(3, 0, 0), v(0, 0, 90), v(1, 1, 1));
    const r = hitOf(
      intersectRayTransformedPlane(
        { origin: v(0, 0, 0), direction: v(1, 0, 0) },
        { point: v(0, 0, 0), normal: v(0, 1, 0) },
        m,
      ),
    );
    expect(r.t).toBeCloseTo(3, 14);
    close(r.normal, v(-1, 0, 0));
    expect(r.frontFace).toBe(true);
  });

  it('answers invalid-input for a singular matrix and keeps the miss reasons otherwise', () => {
    const ray = { origin: v(0, 0, -5), direction: v(0, 0, 1) };
    const flat = mat4Compose(v(0, 0, 0), v(0, 0, 0), v(1, 1, 0));
    expect(intersectRayTransformedSphere(ray, unitSphere, flat)).toEqual({
      hit: false,
      reason: 'invalid-input',
    });
    const id = mat4Identity();
    expect(
      intersectRayTransformedSphere({ origin: v(0, 3, -5), direction: v(0, 0, 1) }, unitSphere, id),
    ).toEqual({
      hit: false,
      reason: 'no-real-roots',
    });
    expect(
      intersectRayTransformedPlane(
        { origin: v(0, 1, -5), direction: v(0, 0, 1) },
        { point: v(0, 0, 0), normal: v(0, 1, 0) },
        id,
      ),
    ).toEqual({
      hit: false,
      reason: 'parallel',
    });
  });

  it('transforms normals by the inverse transpose', () => {
    const m = mat4Compose(v(0, 0, 0), v(0, 0, 0), v(1, 2, 1));
    const inv = mat4Invert(m) as number[];
    // A 45° slope y = x in object space becomes y = 2x: its normal tilts towards x.
    const n = transformNormal(inv, v(-1 / Math.SQRT2, 1 / Math.SQRT2, 0));
    close(n, v(-2 / Math.sqrt(5), 1 / Math.sqrt(5), 0));
  });
});
