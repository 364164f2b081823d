// Where on the image the sphere can matter: its own pixels and the pixels of its shadow on the
// plane. Everywhere else the primary ray and the shadow ray both miss it, so the shader can
// leave the sphere's kernel out there (a second program, SPHERE_ON 0). SwiftShader runs every
// branch, so only pixels that a draw does not cover are free; the GPU path covers this region
// with the full program and the rest with the sphere-free one, each pixel exactly once.
import type { PixelBasis, V } from './camera';

/** Whole pixels [x0, x1) × [y0, y1), GL order (y = 0 at the bottom); empty when x0 ≥ x1. */
export interface PixelRect {
  readonly x0: number;
  readonly y0: number;
  readonly x1: number;
  readonly y1: number;
}

/** Pixels of slack around the projected bounds: far more than float32 rays can wander. */
const SLACK_PX = 2;

const sub = (a: V, b: V): V => ({ x: a.x - b.x, y: a.y - b.y, z: a.z - b.z });
const dot = (a: V, b: V): number => a.x * b.x + a.y * b.y + a.z * b.z;
const len = (a: V): number => Math.hypot(a.x, a.y, a.z);

/** The corners of the axis-aligned box around a sphere, which contains it. */
function boxCorners(center: V, radius: number): V[] {
  const out: V[] = [];
  for (const sx of [-1, 1])
    for (const sy of [-1, 1])
      for (const sz of [-1, 1])
        out.push({
          x: center.x + sx * radius,
          y: center.y + sy * radius,
          z: center.z + sz * radius,
        });
  return out;
}

/**
 * Projects points to pixel coordinates with the basis's pinhole (the ray through pixel
 * coordinates (x, y) is base + x·dx + y·dy); null if any point is not in front of the eye,
 * when no bound on the screen follows from them.
 */
function project(basis: PixelBasis, points: readonly V[]): { x: number; y: number }[] | null {
  const dxLen = len(basis.dx);
  const dyLen = len(basis.dy);
  const right = { x: basis.dx.x / dxLen, y: basis.dx.y / dxLen, z: basis.dx.z / dxLen };
  const up = { x: basis.dy.x / dyLen, y: basis.dy.y / dyLen, z: basis.dy.z / dyLen };
  // The ray through the image's centre: the view axis (its forward component is 1).
  const w2 = basis.width / 2;
  const h2 = basis.height / 2;
  const axis = {
    x: basis.base.x + w2 * basis.dx.x + h2 * basis.dy.x,
    y: basis.base.y + w2 * basis.dx.y + h2 * basis.dy.y,
    z: basis.base.z + w2 * basis.dx.z + h2 * basis.dy.z,
  };
  const axisLen = len(axis);
  const forward = { x: axis.x / axisLen, y: axis.y / axisLen, z: axis.z / axisLen };
  const out: { x: number; y: number }[] = [];
  for (const p of points) {
    const v = sub(p, basis.eye);
    // In units where the forward component of a pixel's direction is 1 (= |axis| here).
    const depth = dot(v, forward) / axisLen;
    if (!(depth > 0) || !Number.isFinite(depth)) return null;
    out.push({ x: dot(v, right) / depth / dxLen + w2, y: dot(v, up) / depth / dyLen + h2 });
  }
  return out;
}

function boundsOf(pts: readonly { x: number; y: number }[]): PixelRect {
  let x0 = Infinity;
  let y0 = Infinity;
  let x1 = -Infinity;
  let y1 = -Infinity;
  for (const p of pts) {
    x0 = Math.min(x0, p.x);
    y0 = Math.min(y0, p.y);
    x1 = Math.max(x1, p.x);
    y1 = Math.max(y1, p.y);
  }
  return { x0, y0, x1, y1 };
}

export interface RegionInput {
  readonly basis: PixelBasis;
  /** A sphere that contains what is drawn (the ellipsoid's: its centre and largest axis). */
  readonly bound: { readonly center: V; readonly radius: number };
  readonly plane: { readonly point: V; readonly normal: V } | null;
  /** Unit direction towards the light. */
  readonly light: V;
  readonly shadows: boolean;
}

/**
 * The pixels where the sphere can be hit by a primary ray or cast its shadow on the plane:
 * the screen bounds of the box around the bounding sphere, and of that box projected along
 * the light onto the plane (a parallel projection maps the box to a convex set that holds the
 * shadow), with SLACK_PX around, clamped to the image. The whole image when a bound cannot be
 * had (a point at or behind the eye, a light along the plane).
 */
export function sphereRegion(input: RegionInput): PixelRect {
  const { basis, bound, plane, light } = input;
  const whole: PixelRect = { x0: 0, y0: 0, x1: basis.width, y1: basis.height };
  // A relative margin on the radius as well: rounding of the scene's size.
  const radius = bound.radius * (1 + 1e-6) + 1e-6 * len(bound.center);
  const corners = boxCorners(bound.center, radius);
  const points = [...corners];
  if (plane && input.shadows) {
    const n = plane.normal;
    const lDotN = dot(light, n) / len(n);
    if (!(Math.abs(lDotN) > 1e-6)) return whole;
    for (const c of corners) {
      const s = dot(sub(c, plane.point), n) / dot(light, n);
      points.push({ x: c.x - s * light.x, y: c.y - s * light.y, z: c.z - s * light.z });
    }
  }
  const projected = project(basis, points);
  if (!projected) return whole;
  const b = boundsOf(projected);
  if (![b.x0, b.y0, b.x1, b.y1].every(Number.isFinite)) return whole;
  const clampX = (x: number): number => Math.min(basis.width, Math.max(0, x));
  const clampY = (y: number): number => Math.min(basis.height, Math.max(0, y));
  return {
    x0: clampX(Math.floor(b.x0 - SLACK_PX)),
    y0: clampY(Math.floor(b.y0 - SLACK_PX)),
    x1: clampX(Math.ceil(b.x1 + SLACK_PX)),
    y1: clampY(Math.ceil(b.y1 + SLACK_PX)),
  };
}

/** The image minus `r`, as up to four rectangles (below, above, left, right of it). */
export function complementOf(r: PixelRect, width: number, height: number): PixelRect[] {
  if (r.x0 >= r.x1 || r.y0 >= r.y1) return [{ x0: 0, y0: 0, x1: width, y1: height }];
  const out: PixelRect[] = [
    { x0: 0, y0: 0, x1: width, y1: r.y0 },
    { x0: 0, y0: r.y1, x1: width, y1: height },
    { x0: 0, y0: r.y0, x1: r.x0, y1: r.y1 },
    { x0: r.x1, y0: r.y0, x1: width, y1: r.y1 },
  ];
  return out.filter((q) => q.x0 < q.x1 && q.y0 < q.y1);
}
