import { miss } from './miss.js';
import { atF32, isVec3Like } from './vec3.js';

const INVALID = 6;
import { solveSphere, sphereKernel } from './kernel/sphere.js';
import { solveSphereF32 } from './kernel/sphere.f32.js';
import { newSphereSolution, type SphereSolution } from './kernel/solution.js';
import type { Precision } from './numeric.js';
import type { Intersection, Range, Ray, Sphere } from './types.js';

/** Runs the kernel of the given precision on a Ray and a Sphere (inputs rounded to float32 there). */
export function solveRaySphere(
  precision: Precision,
  ray: Ray,
  sphere: Sphere,
  range: Range | undefined,
  out: SphereSolution,
): void {
  const o = ray?.origin;
  const d = ray?.direction;
  const c = sphere?.center;
  const tMin = range?.tMin ?? 0;
  const tMax = range?.tMax ?? Infinity;
  if (!isVec3Like(o) || !isVec3Like(d) || !isVec3Like(c) || typeof sphere.radius !== 'number') {
    solveSphere(NaN, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, out); // the kernel's own invalid-input answer
  } else if (precision === 'f32') {
    const f = Math.fround;
    solveSphereF32(
      f(o?.x),
      f(o?.y),
      f(o?.z),
      f(d?.x),
      f(d?.y),
      f(d?.z),
      f(c?.x),
      f(c?.y),
      f(c?.z),
      f(sphere?.radius),
      f(tMin),
      f(tMax),
      out,
    );
  } else {
    solveSphere(
      o?.x,
      o?.y,
      o?.z,
      d?.x,
      d?.y,
      d?.z,
      c?.x,
      c?.y,
      c?.z,
      sphere?.radius,
      tMin,
      tMax,
      out,
    );
  }
}

/** The public result from a kernel solution: a frozen miss, or the hit with P = O + t·D. */
export function sphereIntersection(ray: Ray, s: SphereSolution): Intersection {
  if (s.code !== 0) return miss(s.code);
  const o = ray.origin;
  const d = ray.direction;
  const t = s.t;
  const px = o.x + t * d.x;
  const py = o.y + t * d.y;
  const pz = o.z + t * d.z;
  return {
    hit: true,
    t,
    point: { x: px, y: py, z: pz },
    normal: { x: s.nx, y: s.ny, z: s.nz },
    frontFace: d.x * s.nx + d.y * s.ny + d.z * s.nz < 0,
  };
}

/**
 * The nearest intersection of the ray with the sphere in the closed range [tMin, tMax]
 * (default [0, +∞]), or the reason there is none. Never throws.
 */
// Written out in one function on purpose: at over 460 bytes of bytecode V8 never inlines it
// into a caller's loop, so it is compiled on its own with the whole kernel inlined (a caller
// that inlined it would run out of inlining budget and call the kernel with boxed numbers).
export function intersectRaySphere(ray: Ray, sphere: Sphere, range?: Range): Intersection {
  const o = ray?.origin;
  const d = ray?.direction;
  const c = sphere?.center;
  const r = sphere?.radius;
  if (
    typeof o !== 'object' ||
    o === null ||
    typeof d !== 'object' ||
    d === null ||
    typeof c !== 'object' ||
    c === null
  ) {
    return miss(INVALID);
  }
  const ox = o.x;
  const oy = o.y;
  const oz = o.z;
  const dx = d.x;
  const dy = d.y;
  const dz = d.z;
  const cx = c.x;
  const cy = c.y;
  const cz = c.z;
  if (
    typeof ox !== 'number' ||
    typeof oy !== 'number' ||
    typeof oz !== 'number' ||
    typeof dx !== 'number' ||
    typeof dy !== 'number' ||
    typeof dz !== 'number' ||
    typeof cx !== 'number' ||
    typeof cy !== 'number' ||
    typeof cz !== 'number' ||
    typeof r !== 'number'
  ) {
    return miss(INVALID);
  }
  const s = sphereKernel(
    ox,
    oy,
    oz,
    dx,
    dy,
    dz,
    cx,
    cy,
    cz,
    r,
    range?.tMin ?? 0,
    range?.tMax ?? Infinity,
  );
  if (s.code !== 0) return miss(s.code);
  const t = s.t;
  const len = s.len;
  const nx = s.vx / len;
  const ny = s.vy / len;
  const nz = s.vz / len;
  const px = ox + t * dx;
  const py = oy + t * dy;
  const pz = oz + t * dz;
  return {
    hit: true,
    t,
    point: { x: px, y: py, z: pz },
    normal: { x: nx, y: ny, z: nz },
    frontFace: dx * nx + dy * ny + dz * nz < 0,
  };
}

/** The same contract computed entirely in float32 (inputs and every operation rounded). */
export function intersectRaySphereF32(ray: Ray, sphere: Sphere, range?: Range): Intersection {
  const s = newSphereSolution();
  solveRaySphere('f32', ray, sphere, range, s);
  const result = sphereIntersection(ray, s);
  // The point as the float32 kernel computed it when it checked that it is finite.
  return result.hit ? { ...result, point: atF32(ray.origin, ray.direction, result.t) } : result;
}
