import { cosSinDeg } from './degrees.js';
import { miss } from './miss.js';
import { isFiniteVec3 } from './vec3.js';
import { solvePlane } from './kernel/plane.js';
import { newPlaneSolution, newSphereSolution } from './kernel/solution.js';
import { solveSphere } from './kernel/sphere.js';
import {
  REASON_CODE,
  type Intersection,
  type Plane,
  type Range,
  type Ray,
  type Sphere,
  type Vec3,
} from './types.js';

/**
 * A 4×4 matrix in column-major order, as three.js (Matrix4.elements) and WebGL store it:
 * element (row i, column j) is m[j * 4 + i]; the translation is m[12], m[13], m[14].
 */
export type Mat4 = readonly number[];

const INVALID = REASON_CODE['invalid-input'];

export function mat4Identity(): number[] {
  return [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
}

/** a·b (apply b first). */
export function mat4Multiply(a: Mat4, b: Mat4): number[] {
  const out = new Array<number>(16).fill(0);
  for (let j = 0; j < 4; j++) {
    for (let i = 0; i < 4; i++) {
      let s = 0;
      for (let k = 0; k < 4; k++) s += (a[k * 4 + i] as number) * (b[j * 4 + k] as number);
      out[j * 4 + i] = s;
    }
  }
  return out;
}

export function mat4Transpose(m: Mat4): number[] {
  const out = new Array<number>(16);
  for (let j = 0; j < 4; j++) for (let i = 0; i < 4; i++) out[j * 4 + i] = m[i * 4 + j] as number;
  return out;
}

/**
 * M = T · Rx · Ry · Rz · S (rotation angles in degrees, Euler order 'XYZ' as three.js uses by
 * default), so the matrix the page builds is the one three.js would build for the same object.
 * The sines and cosines come from cosSinDeg, not Math.sin/Math.cos, so every engine composes the
 * same bits (and quarter turns are exact).
 */
export function mat4Compose(translate: Vec3, rotateDeg: Vec3, scale: Vec3): number[] {
  const [cx, sx] = cosSinDeg(rotateDeg.x);
  const [cy, sy] = cosSinDeg(rotateDeg.y);
  const [cz, sz] = cosSinDeg(rotateDeg.z);
  const rx = [1, 0, 0, 0, 0, cx, sx, 0, 0, -sx, cx, 0, 0, 0, 0, 1];
  const ry = [cy, 0, -sy, 0, 0, 1, 0, 0, sy, 0, cy, 0, 0, 0, 0, 1];
  const rz = [cz, sz, 0, 0, -sz, cz, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
  const s = [scale.x, 0, 0, 0, 0, scale.y, 0, 0, 0, 0, scale.z, 0, 0, 0, 0, 1];
  const t = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, translate.x, translate.y, translate.z, 1];
  return mat4Multiply(t, mat4Multiply(rx, mat4Multiply(ry, mat4Multiply(rz, s))));
}

/**
 * The inverse of an affine object-to-world matrix, or null when it is singular (its determinant
 * is within its own rounding error of zero), not affine (last row ≠ 0 0 0 1), has a non-finite
 * entry, or its inverse is not finite.
 */
export function mat4Invert(m: Mat4): number[] | null {
  if (!Array.isArray(m) && !ArrayBuffer.isView(m)) return null;
  if (m.length !== 16 || !m.every((x) => typeof x === 'number' && Number.isFinite(x))) return null;
  if (m[3] !== 0 || m[7] !== 0 || m[11] !== 0 || m[15] !== 1) return null;
  const e = m as readonly number[];
  const [a, b, c] = [e[0] as number, e[4] as number, e[8] as number]; // row 0 of the 3×3
  const [d, f, g] = [e[1] as number, e[5] as number, e[9] as number]; // row 1
  const [h, i, j] = [e[2] as number, e[6] as number, e[10] as number]; // row 2
  // Cofactors of the linear part.
  const c00 = f * j - g * i;
  const c01 = -(d * j - g * h);
  const c02 = d * i - f * h;
  const det = a * c00 + b * c01 + c * c02;
  // The same sum with every product in absolute value bounds its rounding error: |fl(det) − det|
  // ≤ 5u·bound to first order (two products, a difference, a product, two sums). A det inside
  // 8u·bound may be an exactly singular matrix (two equal rows) whose zero rounded to ~1e-16:
  // its sign is not even known, so the matrix is singular as far as float64 can tell.
  const bound =
    Math.abs(a) * (Math.abs(f * j) + Math.abs(g * i)) +
    Math.abs(b) * (Math.abs(d * j) + Math.abs(g * h)) +
    Math.abs(c) * (Math.abs(d * i) + Math.abs(f * h));
  if (!Number.isFinite(det) || Math.abs(det) <= 8 * Number.EPSILON * 0.5 * bound) return null;
  const inv = 1 / det;
  // inverse = adjugate / det (adjugate = transposed cofactor matrix), written row by row.
  const r00 = c00 * inv;
  const r01 = -(b * j - c * i) * inv;
  const r02 = (b * g - c * f) * inv;
  const r10 = c01 * inv;
  const r11 = (a * j - c * h) * inv;
  const r12 = -(a * g - c * d) * inv;
  const r20 = c02 * inv;
  const r21 = -(a * i - b * h) * inv;
  const r22 = (a * f - b * d) * inv;
  const tx = e[12] as number;
  const ty = e[13] as number;
  const tz = e[14] as number;
  const out = [
    r00,
    r10,
    r20,
    0,
    r01,
    r11,
    r21,
    0,
    r02,
    r12,
    r22,
    0,
    -(r00 * tx + r01 * ty + r02 * tz),
    -(r10 * tx + r11 * ty + r12 * tz),
    -(r20 * tx + r21 * ty + r22 * tz),
    1,
  ];
  return out.every(Number.isFinite) ? out : null;
}

/** M·(p, 1): a point. */
export function mat4TransformPoint(m: Mat4, p: Vec3): Vec3 {
  const e = m as readonly number[];
  return {
    x: (e[0] as number) * p.x + (e[4] as number) * p.y + (e[8] as number) * p.z + (e[12] as number),
    y: (e[1] as number) * p.x + (e[5] as number) * p.y + (e[9] as number) * p.z + (e[13] as number),
    z:
      (e[2] as number) * p.x + (e[6] as number) * p.y + (e[10] as number) * p.z + (e[14] as number),
  };
}

/** M·(v, 0): a direction (translation does not apply). */
export function mat4TransformVector(m: Mat4, v: Vec3): Vec3 {
  const e = m as readonly number[];
  return {
    x: (e[0] as number) * v.x + (e[4] as number) * v.y + (e[8] as number) * v.z,
    y: (e[1] as number) * v.x + (e[5] as number) * v.y + (e[9] as number) * v.z,
    z: (e[2] as number) * v.x + (e[6] as number) * v.y + (e[10] as number) * v.z,
  };
}

/** (M⁻¹)ᵀ·n, normalised: how a normal moves from object to world space. */
export function transformNormal(inverse: Mat4, n: Vec3): Vec3 {
  const e = inverse as readonly number[];
  // The transpose's rows are the inverse's columns.
  const x = (e[0] as number) * n.x + (e[1] as number) * n.y + (e[2] as number) * n.z;
  const y = (e[4] as number) * n.x + (e[5] as number) * n.y + (e[6] as number) * n.z;
  const z = (e[8] as number) * n.x + (e[9] as number) * n.y + (e[10] as number) * n.z;
  const len = Math.hypot(x, y, z);
  return { x: x / len, y: y / len, z: z / len };
}

/** The ray in object space: origin by M⁻¹ as a point, direction as a vector, not renormalised. */
export function rayToObject(inverse: Mat4, ray: Ray): Ray {
  return {
    origin: mat4TransformPoint(inverse, ray.origin),
    direction: mat4TransformVector(inverse, ray.direction),
  };
}

/**
 * The world-space hit at t, or invalid-input when its point or normal is not finite there (the
 * object-space kernel checked only its own point): never a hit at infinity.
 */
function worldHit(ray: Ray, t: number, inverse: Mat4, objectNormal: Vec3): Intersection {
  const d = ray.direction;
  const normal = transformNormal(inverse, objectNormal);
  const point = { x: ray.origin.x + t * d.x, y: ray.origin.y + t * d.y, z: ray.origin.z + t * d.z };
  if (!isFiniteVec3(point) || !isFiniteVec3(normal)) return miss(INVALID);
  return {
    hit: true,
    t,
    point,
    normal,
    frontFace: d.x * normal.x + d.y * normal.y + d.z * normal.z < 0,
  };
}

function validRay(ray: Ray): boolean {
  const o = ray?.origin;
  const d = ray?.direction;
  return (
    [o?.x, o?.y, o?.z, d?.x, d?.y, d?.z].every(Number.isFinite) &&
    !(d.x === 0 && d.y === 0 && d.z === 0)
  );
}

/**
 * A sphere given in object space and placed in the world by the object-to-world matrix
 * (under non-uniform scale an ellipsoid). The ray goes into object space unnormalised, so t is
 * the same in both spaces; the normal comes back by (M⁻¹)ᵀ. Singular matrix: 'invalid-input'.
 */
export function intersectRayTransformedSphere(
  ray: Ray,
  sphere: Sphere,
  matrix: Mat4,
  range?: Range,
): Intersection {
  const inverse = mat4Invert(matrix);
  if (!inverse || !validRay(ray)) return miss(INVALID);
  const local = rayToObject(inverse, ray);
  const s = newSphereSolution();
  const o = local.origin;
  const d = local.direction;
  const c = sphere?.center;
  solveSphere(
    o.x,
    o.y,
    o.z,
    d.x,
    d.y,
    d.z,
    c?.x,
    c?.y,
    c?.z,
    sphere?.radius,
    range?.tMin ?? 0,
    range?.tMax ?? Infinity,
    s,
  );
  if (s.code !== REASON_CODE.hit) return miss(s.code);
  return worldHit(ray, s.t, inverse, { x: s.nx, y: s.ny, z: s.nz });
}

/** A plane given in object space and placed by the object-to-world matrix. */
export function intersectRayTransformedPlane(
  ray: Ray,
  plane: Plane,
  matrix: Mat4,
  range?: Range,
): Intersection {
  const inverse = mat4Invert(matrix);
  if (!inverse || !validRay(ray)) return miss(INVALID);
  const local = rayToObject(inverse, ray);
  const s = newPlaneSolution();
  const o = local.origin;
  const d = local.direction;
  const p = plane?.point;
  const n = plane?.normal;
  solvePlane(
    o.x,
    o.y,
    o.z,
    d.x,
    d.y,
    d.z,
    p?.x,
    p?.y,
    p?.z,
    n?.x,
    n?.y,
    n?.z,
    range?.tMin ?? 0,
    range?.tMax ?? Infinity,
    s,
  );
  if (s.code !== REASON_CODE.hit) return miss(s.code);
  return worldHit(ray, s.t, inverse, { x: s.nx, y: s.ny, z: s.nz });
}
