import type { Vec3 } from './types.js';

// Pure helpers: each returns a new plain object and never mutates its arguments.

/** A plain {x, y, z} (no validation; see `vec3` in validate.ts for the checked one). */
export function v3(x: number, y: number, z: number): Vec3 {
  return { x, y, z };
}

export function add(a: Vec3, b: Vec3): Vec3 {
  return { x: a.x + b.x, y: a.y + b.y, z: a.z + b.z };
}

export function sub(a: Vec3, b: Vec3): Vec3 {
  return { x: a.x - b.x, y: a.y - b.y, z: a.z - b.z };
}

export function scale(a: Vec3, s: number): Vec3 {
  return { x: a.x * s, y: a.y * s, z: a.z * s };
}

export function dot(a: Vec3, b: Vec3): number {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

export function cross(a: Vec3, b: Vec3): Vec3 {
  return { x: a.y * b.z - a.z * b.y, y: a.z * b.x - a.x * b.z, z: a.x * b.y - a.y * b.x };
}

/** |a|, without overflow or underflow for components anywhere in the double range. */
export function length(a: Vec3): number {
  return Math.hypot(a.x, a.y, a.z);
}

/** a / |a|; the zero vector stays zero. */
export function normalize(a: Vec3): Vec3 {
  const len = length(a);
  return len > 0 ? { x: a.x / len, y: a.y / len, z: a.z / len } : { x: 0, y: 0, z: 0 };
}

/** origin + t·direction. */
export function at(origin: Vec3, direction: Vec3, t: number): Vec3 {
  return {
    x: origin.x + t * direction.x,
    y: origin.y + t * direction.y,
    z: origin.z + t * direction.z,
  };
}

/**
 * origin + t·direction in float32 (inputs and every operation rounded), the point exactly as
 * the float32 kernels compute it to check that it is finite.
 */
export function atF32(origin: Vec3, direction: Vec3, t: number): Vec3 {
  const f = Math.fround;
  return {
    x: f(f(origin.x) + f(t * f(direction.x))),
    y: f(f(origin.y) + f(t * f(direction.y))),
    z: f(f(origin.z) + f(t * f(direction.z))),
  };
}

/** A non-null object whose x, y, z are numbers (any value, NaN included). */
export function isVec3Like(a: unknown): a is Vec3 {
  return (
    typeof a === 'object' &&
    a !== null &&
    typeof (a as Vec3).x === 'number' &&
    typeof (a as Vec3).y === 'number' &&
    typeof (a as Vec3).z === 'number'
  );
}

export function isFiniteVec3(a: Vec3): boolean {
  return Number.isFinite(a.x) && Number.isFinite(a.y) && Number.isFinite(a.z);
}

export function isZeroVec3(a: Vec3): boolean {
  return a.x === 0 && a.y === 0 && a.z === 0;
}

/** Each component rounded to float32. */
export function fround3(a: Vec3): Vec3 {
  return { x: Math.fround(a.x), y: Math.fround(a.y), z: Math.fround(a.z) };
}
