// The f(t) plot's scales, on the cluster and interpolation helpers of scale.ts; the same
// rules hold: differences of halves, and every output finite.
import { clusterValues, lerp, neighbourhood } from './scale';

/** The t domain of the f(t) plot and what falls outside it. */
export interface FtDomain {
  readonly lo: number;
  readonly hi: number;
}

/**
 * The plot's t range: the clusters holding the focus (the roots, or the vertex when there are
 * none) together with the context values (tMin, tMax, probe) that sit near them, padded. A
 * context value far away (tMin = 0 with roots near 1e8) is left off scale for the caller to
 * mark with an arrow, so that the roots stay readable.
 */
export function ftDomain(focus: readonly number[], context: readonly number[]): FtDomain {
  const f = focus.filter(Number.isFinite);
  const all = [...f, ...context.filter(Number.isFinite)];
  const clusters = clusterValues(all);
  const keep =
    f.length > 0 ? clusters.filter((c) => f.some((v) => v >= c.lo && v <= c.hi)) : clusters;
  let lo = keep.length > 0 ? Math.min(...keep.map((c) => c.lo)) : -1;
  let hi = keep.length > 0 ? Math.max(...keep.map((c) => c.hi)) : 1;
  if (!(hi > lo)) ({ lo, hi } = neighbourhood(lo));
  const w2 = hi / 2 - lo / 2;
  const pad = 0.24 * w2; // 12 % of the width on each side
  return { lo: Math.max(-Number.MAX_VALUE, lo - pad), hi: Math.min(Number.MAX_VALUE, hi + pad) };
}

/** Largest |g| kept; beyond it the curve is off the plot anyway and is clipped. */
const G_CLAMP = 1e9;

/**
 * f(t) = a t² + b t + c divided by |a|·(hi − lo)², as a function of t. With roots it uses the
 * factored form a (t − t₀)(t − t₁), which shows the given roots instead of the rounding noise
 * of the expanded form at large t; without roots the vertex form. Every value is finite.
 */
export function ftShape(
  a: number,
  b: number,
  c: number,
  roots: readonly number[],
  dom: FtDomain,
): (t: number) => number {
  const w2 = dom.hi / 2 - dom.lo / 2;
  const r = roots.filter(Number.isFinite).sort((p, q) => p - q);
  const s = a < 0 ? -1 : 1;
  const tv = -b / (2 * a);
  let g: (t: number) => number;
  if (r.length >= 1) {
    const r0 = r[0] as number;
    const r1 = r.length >= 2 ? (r[1] as number) : r0;
    g = (t) => s * ((t / 2 - r0 / 2) / w2) * ((t / 2 - r1 / 2) / w2);
  } else if (a !== 0 && Number.isFinite(tv)) {
    const k = c / a / 2 / w2 / 2 / w2 - (tv / 2 / w2) ** 2;
    g = (t) => s * (((t / 2 - tv / 2) / w2) ** 2 + k);
  } else {
    const m = Math.max(Math.abs(dom.lo), Math.abs(dom.hi));
    const S = Math.max(Math.abs(b) * m, Math.abs(c), Number.MIN_VALUE);
    g = (t) => (b / S) * t + c / S;
  }
  return (t) => {
    const y = g(t);
    return Number.isNaN(y) ? 0 : Math.max(-G_CLAMP, Math.min(G_CLAMP, y));
  };
}

/** ftShape sampled at n + 1 evenly spaced t across the domain, as [t, g] pairs. */
export function ftSamples(
  a: number,
  b: number,
  c: number,
  roots: readonly number[],
  dom: FtDomain,
  n: number,
): Array<[number, number]> {
  const g = ftShape(a, b, c, roots, dom);
  const out: Array<[number, number]> = [];
  for (let i = 0; i <= n; i++) {
    const t = lerp(dom.lo, dom.hi, i / n);
    out.push([t, g(t)]);
  }
  return out;
}

/** The plot's vertical range for samples: shows 0, and keeps a dip at least 1/7 of the height. */
export function ftYRange(samples: ReadonlyArray<readonly [number, number]>): {
  lo: number;
  hi: number;
} {
  let gmin = 0;
  let gmax = 0;
  let smin = Infinity;
  for (const [, y] of samples) {
    gmin = Math.min(gmin, y);
    gmax = Math.max(gmax, y);
    smin = Math.min(smin, y);
  }
  if (gmin < 0 && gmax > -6 * gmin) gmax = -6 * gmin;
  if (gmin === 0 && smin > 0 && Number.isFinite(smin)) gmin = -0.25 * Math.min(smin, gmax);
  if (gmax === gmin) return { lo: -1, hi: 1 };
  const pad = (gmax - gmin) * 0.08;
  return { lo: gmin - pad, hi: gmax + pad };
}
