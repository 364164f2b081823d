// The 3D view's pure drawing and interaction math: scene bounds, where the handles sit, how a
// pointer drag or a key press becomes a proposed value. None of it is intersection math about
// the scene — every t, hit point and normal comes in the ViewModel, computed by the library.

import type { HandlePath, V3, ViewModel } from './types';
import type { Term } from './palette';

export const v3 = (x: number, y: number, z: number): V3 => ({ x, y, z });
export const add = (p: V3, q: V3): V3 => v3(p.x + q.x, p.y + q.y, p.z + q.z);
export const sub = (p: V3, q: V3): V3 => v3(p.x - q.x, p.y - q.y, p.z - q.z);
export const scale = (p: V3, s: number): V3 => v3(p.x * s, p.y * s, p.z * s);
export const dot = (p: V3, q: V3): number => p.x * q.x + p.y * q.y + p.z * q.z;
export const cross = (p: V3, q: V3): V3 =>
  v3(p.y * q.z - p.z * q.y, p.z * q.x - p.x * q.z, p.x * q.y - p.y * q.x);
export const len = (p: V3): number => Math.hypot(p.x, p.y, p.z);
export const isFiniteV = (p: V3): boolean =>
  Number.isFinite(p.x) && Number.isFinite(p.y) && Number.isFinite(p.z);

/** p / |p|, or null for a zero or non-finite vector. */
export function normalize(p: V3): V3 | null {
  const l = len(p);
  if (!(l > 0) || !Number.isFinite(l)) return null;
  // A tiny p is first scaled by 2^600 (exact): a subnormal |p| has too few digits, and its
  // reciprocal overflows to ∞.
  if (l < 1e-250) return normalize(scale(p, 2 ** 600));
  return v3(p.x / l, p.y / l, p.z / l);
}

/** A unit vector perpendicular to p (p need not be unit); null for a zero vector. */
export function anyPerpendicular(p: V3): V3 | null {
  const u = normalize(p);
  if (!u) return null;
  // Cross with the axis least aligned with p, so the result is never near zero.
  const ax =
    Math.abs(u.x) <= Math.abs(u.y) && Math.abs(u.x) <= Math.abs(u.z)
      ? v3(1, 0, 0)
      : Math.abs(u.y) <= Math.abs(u.z)
        ? v3(0, 1, 0)
        : v3(0, 0, 1);
  return normalize(cross(u, ax));
}

/** A column-major 4×4 applied to a point. */
export function transformPoint(m: readonly number[], p: V3): V3 {
  const e = (i: number): number => m[i] ?? 0;
  return v3(
    e(0) * p.x + e(4) * p.y + e(8) * p.z + e(12),
    e(1) * p.x + e(5) * p.y + e(9) * p.z + e(13),
    e(2) * p.x + e(6) * p.y + e(10) * p.z + e(14),
  );
}

/** The largest column length of a 4×4's linear part: how far it can stretch a unit length. */
export function maxScale(m: readonly number[]): number {
  const e = (i: number): number => m[i] ?? 0;
  return Math.max(
    Math.hypot(e(0), e(1), e(2)),
    Math.hypot(e(4), e(5), e(6)),
    Math.hypot(e(8), e(9), e(10)),
  );
}

const MAX = Number.MAX_VALUE;

/** |p − q|, from halves where the difference overflows (capped at Number.MAX_VALUE). */
export function distance(p: V3, q: V3): number {
  const d = len(sub(p, q));
  if (Number.isFinite(d) || !isFiniteV(p) || !isFiniteV(q)) return d;
  return Math.min(2 * len(v3(p.x / 2 - q.x / 2, p.y / 2 - q.y / 2, p.z / 2 - q.z / 2)), MAX);
}

export interface Bounds {
  readonly center: V3;
  readonly radius: number;
}

/** A sphere around everything the view draws: O, the tip of D, the primitive and the markers. */
export function sceneBounds(model: ViewModel): Bounds {
  const pts: V3[] = [model.origin, add(model.origin, model.direction)];
  const radii: Array<[V3, number]> = [];
  // O + D rounds back toward O when |D| is far below O's last digit (O ~ 1e292 beside D ~ 1e-322,
  // found by geom.test.ts seed 1898502740), but the view draws the tip from D itself
  // (toViewModel): then the bounds cover it as a sphere of radius |D| around O.
  const dLen = len(model.direction);
  const tipLost = Math.abs(distance(pts[1]!, model.origin) - dLen) > 1e-9 * dLen;
  if (tipLost && isFiniteV(model.origin) && Number.isFinite(dLen)) radii.push([model.origin, dLen]);
  const m = model.matrix;
  if (model.sphere) {
    const c = m ? transformPoint(m, model.sphere.center) : model.sphere.center;
    radii.push([c, model.sphere.radius * (m ? maxScale(m) : 1)]);
  }
  if (model.plane) pts.push(model.plane.point);
  for (const mk of model.markers) pts.push(mk.point);
  if (model.geometric) pts.push(model.geometric.closest);
  const fin = pts.filter(isFiniteV);
  const fr = radii.filter(([c, r]) => isFiniteV(c) && Number.isFinite(r));
  for (const [c] of fr) fin.push(c);
  if (fin.length === 0) return { center: v3(0, 0, 0), radius: 1 };
  // Box centre of the points, then the radius that covers every point and sphere; halves avoid overflow.
  const lo = fin.reduce((a, p) => v3(Math.min(a.x, p.x), Math.min(a.y, p.y), Math.min(a.z, p.z)));
  const hi = fin.reduce((a, p) => v3(Math.max(a.x, p.x), Math.max(a.y, p.y), Math.max(a.z, p.z)));
  const center = v3(lo.x / 2 + hi.x / 2, lo.y / 2 + hi.y / 2, lo.z / 2 + hi.z / 2);
  let radius = 0;
  for (const p of fin) radius = Math.max(radius, distance(p, center));
  for (const [c, r] of fr) radius = Math.max(radius, Math.min(distance(c, center) + r, MAX));
  if (!(radius > 0) || !Number.isFinite(radius)) radius = Math.max(1, len(center) * 1e-3) || 1;
  return { center, radius };
}

/**
 * How far to draw the ray from its origin, as lengths (back, far) and as t (tBack, tFar), where
 * `perT` is the drawn length of one unit of t (|D| in the same units as the bounds). The ray
 * covers every point within the bounds, since |O + tD − centre| ≤ R needs |t|·|D| ≤
 * |O − centre| + R: a conservative bound, no root-solving. tBack and tFar are ∞ when the bounds
 * are more than Number.MAX_VALUE units of t across (a tiny D in a large scene): there is a ray
 * to draw, but no t to put a tick at.
 */
export function rayExtent(
  origin: V3,
  perT: number,
  b: Bounds,
): { back: number; far: number; tBack: number; tFar: number } {
  const reach = len(sub(origin, b.center)) + b.radius;
  if (!(perT > 0) || !Number.isFinite(perT) || !Number.isFinite(reach))
    return { back: 0, far: 0, tBack: 0, tFar: 0 };
  const far = reach * 1.15;
  const back = far * 0.6;
  return { back, far, tBack: back / perT, tFar: far / perT };
}

/**
 * The world-to-view map of the 3D view: p ↦ (p − centre) / radius of the bounds the camera was
 * framed on. Scenes span 1e-323 … 1e308, but the camera's projection (near·far) and the GPU's
 * float32 only work for numbers near 1, so everything is drawn in these units.
 */
export type ViewFrame = Bounds;

/** One coordinate into view units; halves where x − c would overflow. */
function viewCoord(x: number, c: number, r: number): number {
  const d = x - c;
  return Number.isFinite(d) ? d / r : ((x / 2 - c / 2) / r) * 2;
}

/** A world point in view units. */
export function toView(p: V3, f: ViewFrame): V3 {
  return v3(
    viewCoord(p.x, f.center.x, f.radius),
    viewCoord(p.y, f.center.y, f.radius),
    viewCoord(p.z, f.center.z, f.radius),
  );
}

/**
 * World bounds in view units. Not sceneBounds of the view's model: points that coincide in
 * world units (O and O + D for a tiny D) may not in view units, and the view must keep the
 * world's scale.
 */
export function toViewBounds(b: Bounds, f: ViewFrame): Bounds {
  return { center: toView(b.center, f), radius: b.radius / f.radius };
}

/** A view point back in world units (the inverse of toView). */
export function fromView(p: V3, f: ViewFrame): V3 {
  const r = f.radius;
  return v3(f.center.x + p.x * r, f.center.y + p.y * r, f.center.z + p.z * r);
}

/**
 * The unit direction of D and the view length of one unit of t (|D| / radius). The length is
 * at least Number.MIN_VALUE for a non-zero D, so that a ray far shorter than its scene is still
 * drawn (from its unit direction) rather than lost to underflow.
 */
export function viewRay(direction: V3, f: ViewFrame): { u: V3 | null; perT: number } {
  const u = normalize(direction);
  if (!u) return { u: null, perT: 0 };
  return { u, perT: Math.max(len(direction) / f.radius, Number.MIN_VALUE) };
}

/**
 * The model in view units (see ViewFrame). t values, unit normals and the half-chord (in units
 * of t) are unchanged, since the map is a translation and a uniform scale.
 */
export function toViewModel(model: ViewModel, f: ViewFrame): ViewModel {
  const p = (q: V3): V3 => toView(q, f);
  const { u, perT } = viewRay(model.direction, f);
  const m = model.matrix;
  return {
    ...model,
    origin: p(model.origin),
    direction: u ? scale(u, perT) : v3(0, 0, 0),
    plane: model.plane && { point: p(model.plane.point), normal: model.plane.normal },
    sphere: model.sphere && {
      center: p(model.sphere.center),
      radius: model.sphere.radius / f.radius,
    },
    // Object to view = (object to world) followed by the map: linear part / r, translation mapped.
    matrix: m && [
      ...[0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11].map((i) =>
        i % 4 === 3 ? (m[i] ?? 0) : (m[i] ?? 0) / f.radius,
      ),
      viewCoord(m[12] ?? 0, f.center.x, f.radius),
      viewCoord(m[13] ?? 0, f.center.y, f.radius),
      viewCoord(m[14] ?? 0, f.center.z, f.radius),
      m[15] ?? 1,
    ],
    markers: model.markers.map((mk) => ({ ...mk, point: p(mk.point) })),
    geometric: model.geometric && { ...model.geometric, closest: p(model.geometric.closest) },
  };
}

/** Camera clip planes for a camera `distance` from its target, with a scene of `radius`. */
export function clipPlanes(distance: number, radius: number): { near: number; far: number } {
  return { near: Math.max(distance * 0.01, Number.MIN_VALUE), far: distance * 2 + radius * 10 };
}

/** Distance from the bounds' centre at which a camera of this vertical fov (degrees) and aspect sees all of them. */
export function framingDistance(b: Bounds, fovDeg: number, aspect: number): number {
  const half = ((fovDeg / 2) * Math.PI) / 180;
  const hHalf = Math.atan(Math.tan(half) * aspect);
  return (b.radius / Math.sin(Math.min(half, hHalf))) * 1.12; // a margin for labels
}

export type HandleId = 'O' | 'D' | 'P0' | 'n' | 'C' | 'r' | 'probe';

export interface Handle {
  readonly id: HandleId;
  readonly path: HandlePath;
  /** The term whose colour it takes. */
  readonly term: Term;
  /** Short on-screen label and the name announced to screen readers. */
  readonly label: string;
  readonly name: string;
  readonly point: V3;
}

/** Length of the drawn normal arrow (its tip is the n handle): a fraction of the scene. */
export function normalLength(b: Bounds): number {
  return b.radius * 0.35;
}

/**
 * The drag handles a model shows. `sideways` is the unit screen-right vector of the camera,
 * where the radius handle sits on the sphere's outline. In the transform section the primitives
 * are placed by the matrix fields, so they get no handles here.
 */
export function handlesFor(model: ViewModel, b: Bounds, sideways: V3): Handle[] {
  const out: Handle[] = [
    {
      id: 'O',
      path: 'ray.origin',
      term: 'O',
      label: 'O',
      name: 'ray origin O',
      point: model.origin,
    },
    {
      id: 'D',
      path: 'ray.direction',
      term: 'D',
      label: 'D',
      name: 'tip of the direction D (the point at t = 1)',
      point: add(model.origin, model.direction),
    },
  ];
  if (model.plane && model.kind !== 'transform') {
    const n = normalize(model.plane.normal);
    out.push({
      id: 'P0',
      path: 'plane.point',
      term: 'P0',
      label: 'P₀',
      name: 'plane point P₀',
      point: model.plane.point,
    });
    if (n)
      out.push({
        id: 'n',
        path: 'plane.normal',
        term: 'n',
        label: 'n',
        name: 'tip of the plane normal n',
        point: add(model.plane.point, scale(n, normalLength(b))),
      });
  }
  if (model.sphere && !model.matrix && model.kind !== 'transform') {
    const { center, radius } = model.sphere;
    out.push({
      id: 'C',
      path: 'sphere.center',
      term: 'C',
      label: 'C',
      name: 'sphere centre C',
      point: center,
    });
    out.push({
      id: 'r',
      path: 'sphere.radius',
      term: 'r',
      label: 'r',
      name: 'sphere radius r (a point on the surface)',
      point: add(center, scale(sideways, radius)),
    });
  }
  const probe = model.markers.find((m) => m.kind === 'probe');
  if (probe)
    out.push({
      id: 'probe',
      path: 'tProbe',
      term: 't',
      label: 't',
      name: 'probe point R(t)',
      point: probe.point,
    });
  return out.filter((h) => isFiniteV(h.point));
}

/** Where the pointer's ray (from eye along dir) meets the plane through p with normal n; null if parallel. */
export function onDragPlane(eye: V3, dir: V3, p: V3, n: V3): V3 | null {
  const denom = dot(dir, n);
  if (denom === 0 || !Number.isFinite(denom)) return null;
  const s = dot(sub(p, eye), n) / denom;
  if (!(s > 0) || !Number.isFinite(s)) return null;
  const x = add(eye, scale(dir, s));
  return isFiniteV(x) ? x : null; // a grazing pointer ray can overshoot to infinity
}

/**
 * The parameter t of the point on the line O + tD closest to the pointer's ray eye + s·dir,
 * for dragging the probe along the ray; null when the two are parallel.
 */
export function closestTOnLine(o: V3, d: V3, eye: V3, dir: V3): number | null {
  const w = sub(o, eye);
  const a = dot(d, d);
  const b = dot(d, dir);
  const c = dot(dir, dir);
  const e = dot(d, w);
  const f = dot(dir, w);
  const den = a * c - b * b;
  if (!(den > 1e-12 * a * c) || !Number.isFinite(den)) return null;
  const t = (b * f - c * e) / den;
  return Number.isFinite(t) ? t : null;
}

/** Rounds to a multiple of step's decimal precision, so proposed values print short. */
export function roundToStep(x: number, step: number): number {
  if (!Number.isFinite(x) || !(step > 0) || Math.abs(x) >= 1e21) return x;
  const decimals = Math.min(100, Math.max(0, -Math.floor(Math.log10(step))));
  const r = Number(x.toFixed(decimals));
  return Object.is(r, -0) ? 0 : r;
}

export const roundV = (p: V3, step: number): V3 =>
  v3(roundToStep(p.x, step), roundToStep(p.y, step), roundToStep(p.z, step));

/** Keyboard and drag steps for a scene of this size: the 10^k at or below R/20, and a tenth of it. */
export function stepsFor(b: Bounds): { coarse: number; fine: number } {
  const k = Math.floor(Math.log10(Math.max(b.radius, 1e-300) / 20));
  const coarse = Math.pow(10, Math.max(-300, Math.min(300, k)));
  return { coarse, fine: coarse / 10 };
}

/** What a dragged handle at world point x proposes. */
export function dragValue(h: Handle, x: V3, model: ViewModel, fine: number): V3 | number | null {
  switch (h.id) {
    case 'O':
    case 'P0':
    case 'C':
      return roundV(x, fine);
    case 'D':
      return roundV(sub(x, model.origin), fine);
    case 'n':
      return model.plane ? roundV(sub(x, model.plane.point), fine) : null;
    case 'r':
      return model.sphere ? roundToStep(len(sub(x, model.sphere.center)), fine) : null;
    case 'probe':
      return null; // the probe moves along the ray: see closestTOnLine
  }
}

export type KeyMove = { axis: 'x' | 'y' | 'z'; sign: 1 | -1 };

/** Arrow keys move x (←/→) and y (↓/↑); Page Up / Page Down move z. */
export function keyMove(key: string): KeyMove | null {
  switch (key) {
    case 'ArrowRight':
      return { axis: 'x', sign: 1 };
    case 'ArrowLeft':
      return { axis: 'x', sign: -1 };
    case 'ArrowUp':
      return { axis: 'y', sign: 1 };
    case 'ArrowDown':
      return { axis: 'y', sign: -1 };
    case 'PageUp':
      return { axis: 'z', sign: 1 };
    case 'PageDown':
      return { axis: 'z', sign: -1 };
    default:
      return null;
  }
}

/** The current value a handle controls, as the model states it. */
export function currentValue(h: Handle, model: ViewModel): V3 | number | null {
  switch (h.id) {
    case 'O':
      return model.origin;
    case 'D':
      return model.direction;
    case 'P0':
      return model.plane?.point ?? null;
    case 'n':
      return model.plane?.normal ?? null;
    case 'C':
      return model.sphere?.center ?? null;
    case 'r':
      return model.sphere?.radius ?? null;
    case 'probe':
      return model.markers.find((m) => m.kind === 'probe')?.t ?? null;
  }
}

/** The value one key press proposes: a vector moves one component; a number moves up with →/↑/PgUp. */
export function keyValue(current: V3 | number, move: KeyMove, step: number): V3 | number {
  // Round only the float noise away (0.1 + 0.2), three digits below the step: no snapping.
  const clean = step / 1000;
  if (typeof current === 'number') return roundToStep(current + move.sign * step, clean);
  const next = { x: current.x, y: current.y, z: current.z };
  next[move.axis] = roundToStep(next[move.axis] + move.sign * step, clean);
  return next;
}

/** The nearest screen point within radius px of (x, y), or -1. */
export function pickNearest(
  pts: ReadonlyArray<{ x: number; y: number; visible: boolean }>,
  x: number,
  y: number,
  radius: number,
): number {
  let best = -1;
  let bestD = radius;
  pts.forEach((p, i) => {
    if (!p.visible) return;
    const d = Math.hypot(p.x - x, p.y - y);
    if (d <= bestD) {
      best = i;
      bestD = d;
    }
  });
  return best;
}
