// The one number formatter: every number that reaches TeX goes through `fmt`, so TeX is never
// built from text a reader or a URL supplied. Output uses only digits, '.', '-', and the TeX
// macros \times, \infty, \mathrm{NaN}, ^{…}.

/** Significant digits: a count (1…17), or 'exact' for the shortest round-trip decimal. */
export type Digits = number | 'exact';

function trimMantissa(m: string): string {
  return m.includes('.') ? m.replace(/0+$/, '').replace(/\.$/, '') : m;
}

/** x as TeX: −0 kept, ±∞ as \infty, NaN as \mathrm{NaN}, very large/small as m \times 10^{e}. */
export function fmt(x: number, digits: Digits = 6): string {
  if (Number.isNaN(x)) return '\\mathrm{NaN}';
  if (x === Infinity) return '\\infty';
  if (x === -Infinity) return '-\\infty';
  if (x === 0) return Object.is(x, -0) ? '-0' : '0';
  const ax = Math.abs(x);
  const sig = digits === 'exact' ? undefined : Math.min(17, Math.max(1, Math.round(digits)));
  const sci = ax >= 1e6 || ax < 1e-4;
  let s = sci
    ? sig === undefined
      ? x.toExponential()
      : x.toExponential(sig - 1)
    : sig === undefined
      ? String(x)
      : x.toPrecision(sig);
  // toPrecision may itself switch to exponent form (e.g. 999999.5 → "1.00000e+6").
  const e = s.indexOf('e');
  if (e < 0) return trimMantissa(s);
  const mant = trimMantissa(s.slice(0, e));
  const exp = Number(s.slice(e + 1));
  s = exp === 0 ? mant : `${mant} \\times 10^{${exp}}`;
  return s;
}

/**
 * fmt(x), parenthesised when it starts with a minus sign or is written with a power of ten, so
 * that it can be substituted into a product or raised to a power (1 \times 10^{-5}^2 is not TeX).
 */
export function fmtp(x: number, digits: Digits = 6): string {
  const s = fmt(x, digits);
  return s.startsWith('-') || s.includes('\\times') ? `(${s})` : s;
}

/** A vector as a TeX tuple. */
export function fmtVec(
  v: { readonly x: number; readonly y: number; readonly z: number },
  digits: Digits = 6,
): string {
  return `(${fmt(v.x, digits)},\\, ${fmt(v.y, digits)},\\, ${fmt(v.z, digits)})`;
}

const SUPERSCRIPT: Readonly<Record<string, string>> = {
  '-': '⁻',
  '0': '⁰',
  '1': '¹',
  '2': '²',
  '3': '³',
  '4': '⁴',
  '5': '⁵',
  '6': '⁶',
  '7': '⁷',
  '8': '⁸',
  '9': '⁹',
};

/** The power of two 2^k as plain text, e.g. 2⁵³² or 2⁻¹⁰⁶² (k an integer). */
export function pow2Plain(k: number): string {
  return `2${[...String(Math.round(k))].map((c) => SUPERSCRIPT[c] ?? c).join('')}`;
}

/** The same number as plain text (for aria-live summaries, tables and labels), not TeX. */
export function plain(x: number, digits: Digits = 6): string {
  return fmt(x, digits)
    .replace(
      / \\times 10\^\{(-?\d+)\}/,
      (_, e: string) => `×10${[...e].map((c) => SUPERSCRIPT[c] ?? c).join('')}`,
    )
    .replace('\\infty', '∞')
    .replace('\\mathrm{NaN}', 'NaN')
    .replace(/^-/, '−');
}
