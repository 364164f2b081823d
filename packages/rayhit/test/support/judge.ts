// Judging one library answer against the exact oracle, with the documented allowances
// (vectors/README.md "When either answer is acceptable"): the grazing band, the near-parallel
// band and the range edges. Used by the property, regression and textbook tests alike.
import type { Intersection } from '../../src/index.js';
import {
  F64,
  analyzePlane,
  analyzeSphere,
  solvePlane,
  solveSphere,
  ulp,
  unitRoundoff,
  type Analysis,
  type Format,
  type PlaneInput,
  type PlaneSolution,
  type SphereInput,
  type SphereSolution,
} from '../../../../vectors/oracle.js';

/** What a judged implementation returned: a reason and, for a hit, t (and maybe frontFace). */
export interface Answer {
  readonly reason: string;
  readonly t?: number;
  readonly frontFace?: boolean;
  readonly normal?: { x: number; y: number; z: number };
}

export const answerOf = (r: Intersection): Answer =>
  r.hit
    ? { reason: 'hit', t: r.t, frontFace: r.frontFace, normal: r.normal }
    : { reason: r.reason };

export interface Verdict {
  /** null when acceptable, else why not */
  readonly why: string | null;
  /** the classification differed from the oracle's inside a documented band */
  readonly banded: boolean;
  /** |Δt|·|D| in ulps of the scene's scale (hits that agree with the oracle) */
  readonly errUlps: number;
  /** |Δt|·|D| / the case's bound (≤ 1 passes) */
  readonly ratio: number;
}

const OK_MISS: Verdict = { why: null, banded: false, errUlps: 0, ratio: 0 };

function verdict(
  got: Answer,
  sol: SphereSolution | PlaneSolution,
  an: Analysis | null,
  otherRoots: readonly number[],
): Verdict {
  const exp = sol.result;
  if (!sol.valid) {
    return got.reason === 'invalid-input'
      ? OK_MISS
      : { ...OK_MISS, why: `got ${got.reason} on invalid input` };
  }
  const a = an!;
  if (got.reason === 'hit' && !Number.isFinite(got.t)) {
    return { ...OK_MISS, why: `hit with non-finite t ${got.t}` };
  }
  const dl = sol.dirLength!;
  // Error reference: the scene's scale (planes: plus the distance to the hit, which the plane's
  // bound is built on; a near-parallel hit can lie 1e15 away from a unit-sized scene).
  const tExact = exp.hit ? Math.abs(exp.t) : 0;
  const ref = 'kappa' in sol && sol.kappa !== undefined ? sol.scale! + tExact * dl : sol.scale!;
  const refUlp = ulp(ref, sol.fmt);
  if (got.reason !== exp.reason) {
    if (a.band || a.rangeEdge || a.anyAcceptable || a.pointEdge || a.tEdge)
      return { ...OK_MISS, banded: true };
    return { ...OK_MISS, why: `reason ${got.reason}, oracle ${exp.reason}` };
  }
  if (!exp.hit) return OK_MISS;
  const t = got.t!;
  const dt = Math.abs(t - exp.t);
  // Ratios first: |Δt|·|D| itself can overflow for t ~ 1e300.
  let ratio = dt === 0 ? 0 : dt / a.tolerance.t;
  const errUlps = dt === 0 ? 0 : (dt / refUlp) * dl;
  if (!(ratio <= 1)) {
    // At a range edge the other root may be the one an implementation keeps.
    const near = otherRoots.some((r) => Math.abs(t - r) <= a.tolerance.t);
    if ((a.rangeEdge || a.band) && near) return { ...OK_MISS, banded: true };
    if (a.anyAcceptable) return { ...OK_MISS, banded: true };
    return {
      why: `t ${t} vs exact ${exp.t}: |Δt| = ${dt} > bound ${a.tolerance.t} (|D| = ${dl})`,
      banded: false,
      errUlps,
      ratio,
    };
  }
  if (got.frontFace !== undefined && !a.frontFaceEither && got.frontFace !== exp.frontFace) {
    return {
      why: `frontFace ${got.frontFace}, oracle ${exp.frontFace}`,
      banded: false,
      errUlps: 0,
      ratio,
    };
  }
  if (got.normal) {
    const n = got.normal;
    const len = Math.hypot(n.x, n.y, n.z);
    // A unit normal, to 64 units of roundoff of the format.
    if (!(Math.abs(len - 1) <= 64 * unitRoundoff(sol.fmt)))
      return { why: `normal not unit: |N| = ${len}`, banded: false, errUlps: 0, ratio };
  }
  if (!Number.isFinite(ratio)) ratio = 0;
  return { why: null, banded: false, errUlps, ratio };
}

export interface Judged {
  readonly verdict: Verdict;
  readonly solution: SphereSolution | PlaneSolution;
  readonly analysis: Analysis | null;
}

export function judgeSphere(input: SphereInput, got: Answer, fmt: Format = F64): Judged {
  const sol = solveSphere(input, fmt, 't');
  const an = analyzeSphere(sol);
  const roots = sol.intermediate
    ? [sol.intermediate.t0, sol.intermediate.t1].filter((x): x is number => x !== undefined)
    : [];
  return { verdict: verdict(got, sol, an, roots), solution: sol, analysis: an };
}

export function judgePlane(input: PlaneInput, got: Answer, fmt: Format = F64): Judged {
  const sol = solvePlane(input, fmt, 't');
  const an = analyzePlane(sol);
  return { verdict: verdict(got, sol, an, []), solution: sol, analysis: an };
}

/** Library-shaped arguments from an oracle input. */
export const sphereArgs = (s: SphereInput) =>
  [
    { origin: v(s.origin), direction: v(s.direction) },
    { center: v(s.center), radius: s.radius },
    { tMin: s.tMin, tMax: s.tMax },
  ] as const;

export const planeArgs = (p: PlaneInput) =>
  [
    { origin: v(p.origin), direction: v(p.direction) },
    { point: v(p.point), normal: v(p.normal) },
    { tMin: p.tMin, tMax: p.tMax },
  ] as const;

const v = (a: readonly [number, number, number]) => ({ x: a[0], y: a[1], z: a[2] });

/** Per-family statistics for the worst-error table. */
export class FamilyStats {
  cases = 0;
  hits = 0;
  banded = 0;
  worstUlps = 0;
  /** worst ulps among well-conditioned hits (sphere ρ ≥ 1/4, plane κ ≥ 1/4): no widening */
  worstUlpsWell = 0;
  worstRatio = 0;
  worstInput = '';

  add(vd: Verdict, j: Judged, input: unknown): void {
    this.cases++;
    const hit = j.solution.result.hit;
    if (hit && !vd.banded) this.hits++;
    if (vd.banded) this.banded++;
    if (vd.errUlps > this.worstUlps) this.worstUlps = vd.errUlps;
    const sol = j.solution as { rho?: number; kappa?: number };
    const cond = sol.rho !== undefined ? Math.abs(sol.rho) : (sol.kappa ?? 0);
    if (cond >= 0.25 && vd.errUlps > this.worstUlpsWell) this.worstUlpsWell = vd.errUlps;
    if (vd.ratio > this.worstRatio) {
      this.worstRatio = vd.ratio;
      this.worstInput = JSON.stringify(input);
    }
  }
}

/** A fixed-width table of per-family results. */
export function formatTable(title: string, rows: [string, FamilyStats][]): string {
  const head = [
    'family',
    'cases',
    'hits',
    'banded',
    'worst ulps (ρ or κ ≥ 1/4)',
    'worst ulps (all)',
    'worst / bound',
  ];
  const num = (x: number): string => (x < 10 ? x.toFixed(2) : x.toPrecision(3));
  const body = rows.map(([name, s]) => [
    name,
    String(s.cases),
    String(s.hits),
    String(s.banded),
    num(s.worstUlpsWell),
    num(s.worstUlps),
    s.worstRatio < 1000 ? s.worstRatio.toFixed(4) : s.worstRatio.toPrecision(3),
  ]);
  const widths = head.map((h, i) => Math.max(h.length, ...body.map((r) => r[i]!.length)));
  const line = (r: string[]) =>
    '| ' +
    r.map((c, i) => (i === 0 ? c.padEnd(widths[i]!) : c.padStart(widths[i]!))).join(' | ') +
    ' |';
  const sep = '|' + widths.map((w, i) => '-'.repeat(w + 1) + (i === 0 ? '-' : ':')).join('|') + '|';
  return [title, line(head), sep, ...body.map(line)].join('\n');
}
