import type { Plane, Range, Ray, Sphere, Vec3 } from './types.js';

// Validating factories: they throw a RangeError naming the bad field and its value.
// The intersect functions never throw; they answer 'invalid-input' instead.

function fail(field: string, value: unknown, why: string): never {
  throw new RangeError(`rayhit: ${field} ${why} (got ${String(value)})`);
}

function finite(field: string, value: number): number {
  if (typeof value !== 'number' || !Number.isFinite(value))
    fail(field, value, 'must be a finite number');
  return value;
}

/** A checked point or vector: every component a finite number. */
export function vec3(x: number, y: number, z: number, field = 'vec3'): Vec3 {
  return { x: finite(`${field}.x`, x), y: finite(`${field}.y`, y), z: finite(`${field}.z`, z) };
}

function copyVec3(field: string, v: Vec3): Vec3 {
  if (v === null || typeof v !== 'object') fail(field, v, 'must be an {x, y, z} object');
  return vec3(v.x, v.y, v.z, field);
}

function nonZero(field: string, v: Vec3): Vec3 {
  if (v.x === 0 && v.y === 0 && v.z === 0) fail(field, '(0, 0, 0)', 'must not be the zero vector');
  return v;
}

/** A checked ray: finite origin, finite non-zero direction (not normalised: t keeps its units). */
export function ray(origin: Vec3, direction: Vec3): Ray {
  return {
    origin: copyVec3('origin', origin),
    direction: nonZero('direction', copyVec3('direction', direction)),
  };
}

/** A checked plane (X − point)·normal = 0: finite point, finite non-zero normal. */
export function plane(point: Vec3, normal: Vec3): Plane {
  return { point: copyVec3('point', point), normal: nonZero('normal', copyVec3('normal', normal)) };
}

/** A checked sphere: finite center, finite radius > 0. */
export function sphere(center: Vec3, radius: number): Sphere {
  const c = copyVec3('center', center);
  if (typeof radius !== 'number' || !Number.isFinite(radius) || !(radius > 0)) {
    fail('radius', radius, 'must be a finite number > 0');
  }
  return { center: c, radius };
}

/** A checked closed range [tMin, tMax]: no NaN, tMin ≤ tMax; ±Infinity allowed. */
export function range(tMin = 0, tMax = Infinity): Required<Range> {
  if (typeof tMin !== 'number' || Number.isNaN(tMin))
    fail('tMin', tMin, 'must be a number, not NaN');
  if (typeof tMax !== 'number' || Number.isNaN(tMax))
    fail('tMax', tMax, 'must be a number, not NaN');
  if (tMin > tMax) fail('tMin', tMin, `must be ≤ tMax = ${tMax}`);
  return { tMin, tMax };
}
