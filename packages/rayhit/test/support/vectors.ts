// Loading the shared vectors and judging a result against a case (expected or alternative,
// within the case's tolerance). One judge for every test that runs vectors.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import type { Intersection, Plane, Range, Ray, Sphere, Vec3 } from '../../src/index.js';

type Num = number | string;
type V = [Num, Num, Num];

export interface JsonResult {
  hit: boolean;
  reason: string;
  t?: Num;
  point?: V;
  normal?: V;
  frontFace?: boolean;
  intermediate?: Record<string, Num>;
}

export interface JsonTolerance {
  t: number;
  point: number;
  normal: number;
}

export interface VectorCase {
  id: string;
  primitive: 'sphere' | 'plane';
  comment: string;
  flags: string[];
  input: {
    ray: { origin: V; direction: V };
    sphere?: { center: V; radius: Num };
    plane?: { point: V; normal: V };
    range: { tMin: Num; tMax: Num };
  };
  expected: JsonResult;
  alternative?: JsonResult;
  tolerance: JsonTolerance;
  expected32: JsonResult;
  alternative32?: JsonResult;
  tolerance32: JsonTolerance;
  metrics?: { scale: number; rho?: number; kappa?: number; dirLength: number };
}

export interface VectorFile {
  format: string;
  version: number;
  reasons: string[];
  cases: VectorCase[];
}

export const VECTORS_JSON = fileURLToPath(
  new URL('../../../../vectors/rayhit-vectors.json', import.meta.url),
);
export const SCHEMA_JSON = fileURLToPath(
  new URL('../../../../vectors/schema.json', import.meta.url),
);

export function loadVectors(): VectorFile {
  return JSON.parse(readFileSync(VECTORS_JSON, 'utf8')) as VectorFile;
}

/** A JSON number or one of the strings "NaN", "Infinity", "-Infinity". */
export function num(x: Num): number {
  if (typeof x === 'number') return x;
  if (x === 'NaN' || x === 'Infinity' || x === '-Infinity') return Number(x);
  throw new Error(`vectors: not a number: ${JSON.stringify(x)}`);
}

const vec = (v: V): Vec3 => ({ x: num(v[0]), y: num(v[1]), z: num(v[2]) });

export function caseRay(c: VectorCase): Ray {
  return { origin: vec(c.input.ray.origin), direction: vec(c.input.ray.direction) };
}

export function caseRange(c: VectorCase): Range {
  return { tMin: num(c.input.range.tMin), tMax: num(c.input.range.tMax) };
}

export function caseSphere(c: VectorCase): Sphere {
  const s = c.input.sphere!;
  return { center: vec(s.center), radius: num(s.radius) };
}

export function casePlane(c: VectorCase): Plane {
  const p = c.input.plane!;
  return { point: vec(p.point), normal: vec(p.normal) };
}

/** What an implementation returned, reduced to what a case can check. */
export interface Observed {
  reason: string;
  t?: number;
  point?: Vec3;
  normal?: Vec3;
  frontFace?: boolean;
}

export function observe(r: Intersection): Observed {
  if (!r.hit) return { reason: r.reason };
  return { reason: 'hit', t: r.t, point: r.point, normal: r.normal, frontFace: r.frontFace };
}

/** Why `got` does not match `want` within `tol`, or null when it does. */
function mismatch(
  got: Observed,
  want: JsonResult,
  tol: JsonTolerance,
  frontFaceEither: boolean,
): string | null {
  if (got.reason !== want.reason) return `reason ${got.reason}, expected ${want.reason}`;
  if (!want.hit) return null;
  const errs: string[] = [];
  const t = num(want.t!);
  if (got.t === undefined || !(Math.abs(got.t - t) <= tol.t)) {
    errs.push(`t ${got.t} vs ${t} (|Δ| ${Math.abs((got.t ?? NaN) - t)} > ${tol.t})`);
  }
  const cmp3 = (name: string, g: Vec3 | undefined, w: V | undefined, bound: number): void => {
    if (!w) return;
    const wv = vec(w);
    for (const k of ['x', 'y', 'z'] as const) {
      const d = Math.abs((g?.[k] ?? NaN) - wv[k]);
      if (!(d <= bound)) errs.push(`${name}.${k} ${g?.[k]} vs ${wv[k]} (|Δ| ${d} > ${bound})`);
    }
  };
  // Kernels that report only t (the formula variants) are judged on t and the reason.
  if (got.point) cmp3('point', got.point, want.point, tol.point);
  if (got.normal) cmp3('normal', got.normal, want.normal, tol.normal);
  if (got.frontFace !== undefined && !frontFaceEither && got.frontFace !== want.frontFace) {
    errs.push(`frontFace ${got.frontFace}, expected ${want.frontFace}`);
  }
  return errs.length ? errs.join('; ') : null;
}

/**
 * Judges an observed result against a case: it passes if it matches `expected`, or the
 * `alternative` when the case has one. `precision` picks the float64 or float32 expectation.
 * Returns null on a pass, else a readable reason.
 */
export function judge(c: VectorCase, got: Observed, precision: 'f64' | 'f32'): string | null {
  const f32 = precision === 'f32';
  const want = f32 ? c.expected32 : c.expected;
  const alt = f32 ? c.alternative32 : c.alternative;
  const tol = f32 ? c.tolerance32 : c.tolerance;
  const ff = c.flags.includes(f32 ? 'front-face-either-32' : 'front-face-either');
  if (c.flags.includes(f32 ? 'any-acceptable-32' : 'any-acceptable')) {
    // The classification is rounding noise: any valid result, never a non-finite hit.
    if (got.reason === 'invalid-input' && alt?.reason !== 'invalid-input') {
      return 'invalid-input on a valid (any-acceptable) case';
    }
    if (got.reason === 'hit' && !Number.isFinite(got.t)) return `hit with non-finite t ${got.t}`;
    return null;
  }
  const m1 = mismatch(got, want, tol, ff);
  if (m1 === null) return null;
  if (alt) {
    const m2 = mismatch(got, alt, tol, ff);
    if (m2 === null) return null;
    return `${m1} (nor the alternative: ${m2})`;
  }
  return m1;
}
