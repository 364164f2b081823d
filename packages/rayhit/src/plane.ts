import { miss } from './miss.js';
import { atF32, isVec3Like } from './vec3.js';

const INVALID = 6;
import { planeKernel, planeNormal, solvePlane } from './kernel/plane.js';
import { solvePlaneF32 } from './kernel/plane.f32.js';
import { newPlaneSolution, type PlaneSolution } from './kernel/solution.js';
import type { Precision } from './numeric.js';
import type { Intersection, Plane, Range, Ray } from './types.js';

/** Runs the kernel of the given precision on a Ray and a Plane (inputs rounded to float32 there). */
export function solveRayPlane(
  precision: Precision,
  ray: Ray,
  plane: Plane,
  range: Range | undefined,
  out: PlaneSolution,
): void {
  const o = ray?.origin;
  const d = ray?.direction;
  const p = plane?.point;
  const n = plane?.normal;
  const tMin = range?.tMin ?? 0;
  const tMax = range?.tMax ?? Infinity;
  if (!isVec3Like(o) || !isVec3Like(d) || !isVec3Like(p) || !isVec3Like(n)) {
    solvePlane(NaN, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, out); // the kernel's own invalid-input answer
  } else if (precision === 'f32') {
    const f = Math.fround;
    solvePlaneF32(
      f(o?.x),
      f(o?.y),
      f(o?.z),
      f(d?.x),
      f(d?.y),
      f(d?.z),
      f(p?.x),
      f(p?.y),
      f(p?.z),
      f(n?.x),
      f(n?.y),
      f(n?.z),
      f(tMin),
      f(tMax),
      out,
    );
  } else {
    solvePlane(
      o?.x,
      o?.y,
      o?.z,
      d?.x,
      d?.y,
      d?.z,
      p?.x,
      p?.y,
      p?.z,
      n?.x,
      n?.y,
      n?.z,
      tMin,
      tMax,
      out,
    );
  }
}

/** The public result from a kernel solution: a frozen miss, or the hit with P = O + t·D. */
export function planeIntersection(ray: Ray, s: PlaneSolution): Intersection {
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
    frontFace: s.denom < 0,
  };
}

/**
 * The intersection of the ray with the plane in the closed range [tMin, tMax] (default
 * [0, +∞]), or the reason there is none ('parallel', 'in-plane', 'behind', 'beyond',
 * 'invalid-input'). Never throws.
 */
// Written out in one function on purpose, like intersectRaySphere: over V8's 460-byte
// inlining limit, it is compiled on its own with the whole kernel inlined.
export function intersectRayPlane(ray: Ray, plane: Plane, range?: Range): Intersection {
  const o = ray?.origin;
  const d = ray?.direction;
  const p = plane?.point;
  const n = plane?.normal;
  if (
    typeof o !== 'object' ||
    o === null ||
    typeof d !== 'object' ||
    d === null ||
    typeof p !== 'object' ||
    p === null ||
    typeof n !== 'object' ||
    n === null
  ) {
    return miss(INVALID);
  }
  const ox = o.x;
  const oy = o.y;
  const oz = o.z;
  const dx = d.x;
  const dy = d.y;
  const dz = d.z;
  const nx = n.x;
  const ny = n.y;
  const nz = n.z;
  const qx = p.x;
  const qy = p.y;
  const qz = p.z;
  if (
    typeof ox !== 'number' ||
    typeof oy !== 'number' ||
    typeof oz !== 'number' ||
    typeof dx !== 'number' ||
    typeof dy !== 'number' ||
    typeof dz !== 'number' ||
    typeof qx !== 'number' ||
    typeof qy !== 'number' ||
    typeof qz !== 'number' ||
    typeof nx !== 'number' ||
    typeof ny !== 'number' ||
    typeof nz !== 'number'
  ) {
    return miss(INVALID);
  }
  const s = planeKernel(
    ox,
    oy,
    oz,
    dx,
    dy,
    dz,
    qx,
    qy,
    qz,
    nx,
    ny,
    nz,
    range?.tMin ?? 0,
    range?.tMax ?? Infinity,
  );
  if (s.code !== 0) return miss(s.code);
  const t = s.t;
  const px = ox + t * dx;
  const py = oy + t * dy;
  const pz = oz + t * dz;
  return {
    hit: true,
    t,
    point: { x: px, y: py, z: pz },
    normal: planeNormal(nx, ny, nz),
    frontFace: s.denom < 0,
  };
}

/** The same contract computed entirely in float32 (inputs and every operation rounded). */
export function intersectRayPlaneF32(ray: Ray, plane: Plane, range?: Range): Intersection {
  const s = newPlaneSolution();
  solveRayPlane('f32', ray, plane, range, s);
  const result = planeIntersection(ray, s);
  // The point as the float32 kernel computed it when it checked that it is finite.
  return result.hit ? { ...result, point: atF32(ray.origin, ray.direction, result.t) } : result;
}
