// Screen scales for the t number line. Values may span 1e-150 … 1e150 (or reach
// ±Number.MAX_VALUE), so every coordinate is built from differences of halves (which cannot
// overflow) and every output is finite: no NaN ever reaches an SVG attribute. The f(t) plot's
// scales are in ftScale.ts, so that they load with section 4, not before the first render.

/** A run of values drawn linearly; lo === hi for a lone value. */
export interface Cluster {
  readonly lo: number;
  readonly hi: number;
}

/**
 * Groups sorted values into clusters, cutting a gap when it is more than `ratio` times wider
 * than the clusters on either side of it (single linkage: a side's cluster is the run joined by
 * strictly smaller gaps). An overflowing gap is always cut. Duplicates and non-finite values
 * are dropped first.
 */
export function clusterValues(values: readonly number[], ratio = 20): Cluster[] {
  const v = [...new Set(values.filter((x) => Number.isFinite(x)).map((x) => (x === 0 ? 0 : x)))];
  v.sort((p, q) => p - q);
  if (v.length === 0) return [];
  const gaps = v.slice(1).map((x, i) => x - (v[i] as number));
  const cut = gaps.map((g, i) => {
    if (!Number.isFinite(g)) return true;
    let l = i;
    while (l > 0 && (gaps[l - 1] as number) < g) l--;
    let r = i;
    while (r < gaps.length - 1 && (gaps[r + 1] as number) < g) r++;
    const wl = (v[i] as number) - (v[l] as number);
    const wr = (v[r + 1] as number) - (v[i + 1] as number);
    const w = Math.max(wl, wr);
    return w > 0 && g > ratio * w;
  });
  const out: Cluster[] = [];
  let start = 0;
  for (let i = 0; i < gaps.length; i++)
    if (cut[i]) {
      out.push({ lo: v[start] as number, hi: v[i] as number });
      start = i + 1;
    }
  out.push({ lo: v[start] as number, hi: v[v.length - 1] as number });
  return out;
}

/** An interval around a lone value v: ±|v|/2 (at least ±1e-300, ±1 around 0), kept finite. */
export function neighbourhood(v: number): Cluster {
  const d = v === 0 ? 1 : Math.max(Math.abs(v) / 2, 1e-300);
  return { lo: Math.max(-Number.MAX_VALUE, v - d), hi: Math.min(Number.MAX_VALUE, v + d) };
}

/** Linear interpolation between a and b at u ∈ [0, 1] that cannot overflow. */
export function lerp(a: number, b: number, u: number): number {
  return a * (1 - u) + b * u;
}

/** (t − lo) / (hi − lo), computed from halves so that it stays finite; 0.5 when lo === hi. */
export function unlerp(lo: number, hi: number, t: number): number {
  const w2 = hi / 2 - lo / 2;
  if (!(w2 > 0)) return 0.5;
  const u = (t / 2 - lo / 2) / w2;
  return Number.isFinite(u) ? u : u > 0 ? 1e6 : -1e6;
}

export interface Segment {
  readonly lo: number;
  readonly hi: number;
  readonly x0: number;
  readonly x1: number;
  /** A lone value, drawn as one point at the segment's centre. */
  readonly point: boolean;
}

/** A piecewise-linear axis with ⫽ breaks between clusters. */
export interface BrokenScale {
  readonly segments: readonly Segment[];
  /** Screen x of each break's centre (between segment i and i + 1). */
  readonly breaks: readonly number[];
  /** Screen x of t: linear inside its segment, the break's centre between two, clamped outside. */
  map(t: number): number;
}

/** Lays values onto [x0, x1] as a broken linear scale (see clusterValues). */
export function brokenScale(
  values: readonly number[],
  x0: number,
  x1: number,
  opts: { breakWidth?: number; pointWidth?: number; ratio?: number } = {},
): BrokenScale {
  const breakWidth = opts.breakWidth ?? 26;
  const pointWidth = opts.pointWidth ?? 30;
  let clusters = clusterValues(values, opts.ratio ?? 20);
  if (clusters.length === 0) clusters = [{ lo: 0, hi: 1 }];
  if (clusters.length === 1) {
    const only = clusters[0] as Cluster;
    // A single value alone gets a symmetric neighbourhood so that there is an axis to draw.
    if (only.lo === only.hi) clusters = [neighbourhood(only.lo)];
  }
  const nPoint = clusters.filter((c) => c.lo === c.hi).length;
  const nWide = clusters.length - nPoint;
  const free = Math.max(0, x1 - x0 - breakWidth * (clusters.length - 1) - pointWidth * nPoint);
  const wideWidth = nWide > 0 ? free / nWide : 0;
  const segments: Segment[] = [];
  const breaks: number[] = [];
  let x = x0;
  clusters.forEach((c, i) => {
    const point = c.lo === c.hi;
    const w = point ? (nWide > 0 ? pointWidth : (x1 - x0) / clusters.length) : wideWidth;
    segments.push({ lo: c.lo, hi: c.hi, x0: x, x1: x + w, point });
    x += w;
    if (i < clusters.length - 1) {
      breaks.push(x + breakWidth / 2);
      x += breakWidth;
    }
  });
  // Inner margin so a value at a segment's end does not sit on a break glyph.
  const inner = (s: Segment, t: number): number => {
    if (s.point) return (s.x0 + s.x1) / 2;
    const m = Math.min(12, (s.x1 - s.x0) * 0.08);
    return lerp(s.x0 + m, s.x1 - m, unlerp(s.lo, s.hi, t));
  };
  const first = segments[0] as Segment;
  const last = segments[segments.length - 1] as Segment;
  return {
    segments,
    breaks,
    map(t: number): number {
      if (Number.isNaN(t)) return inner(first, first.lo);
      if (t <= first.lo)
        return segments.length === 1 ? clampX(inner(first, t)) : inner(first, first.lo);
      if (t >= last.hi)
        return segments.length === 1 ? clampX(inner(last, t)) : inner(last, last.hi);
      for (let i = 0; i < segments.length; i++) {
        const s = segments[i] as Segment;
        if (t >= s.lo && t <= s.hi) return inner(s, t);
        const next = segments[i + 1];
        if (next && t > s.hi && t < next.lo) return breaks[i] as number;
      }
      return inner(last, last.hi);
    },
  };
  function clampX(x: number): number {
    return Math.min(x1, Math.max(x0, x));
  }
}
