// Number labels for the views' axes and markers (plain text, never TeX or HTML). The
// derivation's TeX uses its own formatter; these only have to be short and distinct.

/** The nice step (1, 2 or 5 × 10^k) nearest above span / maxTicks; span must be finite and > 0. */
export function niceStep(span: number, maxTicks: number): number {
  if (!(span > 0) || !Number.isFinite(span)) throw new RangeError(`span: expected finite > 0`);
  const raw = span / Math.max(1, maxTicks);
  const k = Math.floor(Math.log10(raw));
  // 10^k can under/overflow for extreme spans; build the power in two halves.
  const p = Math.pow(10, Math.trunc(k / 2)) * Math.pow(10, k - Math.trunc(k / 2));
  for (const m of [1, 2, 5, 10]) if (m * p >= raw * (1 - 1e-12)) return m * p;
  return 10 * p;
}

/** Multiples of a nice step inside [lo, hi] (at most maxTicks + 1 of them, none if degenerate). */
export function niceTicks(lo: number, hi: number, maxTicks: number): number[] {
  const span = hi - lo;
  if (!Number.isFinite(lo) || !Number.isFinite(hi) || !(span > 0) || !Number.isFinite(span))
    return [];
  const step = niceStep(span, maxTicks);
  const first = Math.ceil(lo / step);
  const last = Math.floor(hi / step);
  const out: number[] = [];
  for (let i = first; i <= last && out.length <= maxTicks + 1; i++) {
    const v = i * step;
    out.push(Object.is(v, -0) ? 0 : v);
  }
  return out;
}

/** A short label for v with p significant digits: plain notation in [1e-4, 1e7), else d.ddde±k. */
export function formatNum(v: number, p = 4): string {
  if (Number.isNaN(v)) return 'NaN';
  if (v === Infinity) return '∞';
  if (v === -Infinity) return '−∞';
  if (v === 0) return '0';
  const digits = Math.min(17, Math.max(1, Math.round(p)));
  const a = Math.abs(v);
  let s: string;
  if (a >= 1e-4 && a < 1e7) {
    s = v.toPrecision(digits);
    if (s.includes('e')) s = String(Number(s));
    if (s.includes('.')) s = s.replace(/\.?0+$/, '');
  } else {
    const [m, e] = v.toExponential(digits - 1).split('e') as [string, string];
    const mant = m.includes('.') ? m.replace(/\.?0+$/, '') : m;
    s = `${mant}e${e.startsWith('+') ? e.slice(1) : e}`;
  }
  return s.replace(/^-/, '−');
}

/**
 * Labels for values that stay distinct when the values are: the fewest significant digits
 * (at least minDigits, at most 17) for which each label reads closer to its own value than to
 * any other value in the list.
 */
export function formatDistinct(values: readonly number[], minDigits = 3): string[] {
  const read = (s: string): number => Number(s.replace('−', '-').replace('∞', 'Infinity'));
  for (let p = minDigits; p <= 17; p++) {
    const labels = values.map((v) => formatNum(v, p));
    const ok = values.every((v, i) => {
      const back = read(labels[i] as string);
      return values.every(
        (w) => Object.is(w, v) || !Number.isFinite(back) || Math.abs(back - v) < Math.abs(back - w),
      );
    });
    if (ok) return labels;
  }
  return values.map((v) => formatNum(v, 17));
}

/** Tick labels for ticks spaced by step: enough digits to show the step, and no more. */
export function formatTicks(ticks: readonly number[], step: number): string[] {
  const maxAbs = ticks.reduce((m, v) => Math.max(m, Math.abs(v)), 0);
  if (!(step > 0) || maxAbs === 0) return ticks.map((v) => formatNum(v));
  const p = Math.floor(Math.log10(maxAbs)) - Math.floor(Math.log10(step)) + 1;
  return ticks.map((v) => formatNum(v, Math.max(1, p)));
}
