// One colour per term, the same in every formula, legend and view label. Each passes WCAG AA
// (≥ 4.5:1) on the page background and on the highlight; the symbol is always shown with its
// colour, so no reader has to tell terms apart by colour alone.

import { TERM_COLOURS } from '../views/palette';

export type Term = 'O' | 'D' | 't' | 'n' | 'P0' | 'C' | 'r' | 'a' | 'b' | 'c' | 'Delta' | 'L';

export const TERM_COLOR: Readonly<Record<Term, string>> = {
  // The seven shared with the 3D view and the plots (one palette, views/palette.ts).
  ...TERM_COLOURS,
  a: '#6b5b00',
  b: '#00607a',
  c: '#7a4a2a',
  Delta: '#8a1538',
  L: '#2f4f4f',
};

/** The symbol of each term as TeX (bold for vectors). */
export const TERM_TEX: Readonly<Record<Term, string>> = {
  O: '\\mathbf{O}',
  D: '\\mathbf{D}',
  t: 't',
  n: '\\mathbf{n}',
  P0: '\\mathbf{P}_0',
  C: '\\mathbf{C}',
  r: 'r',
  a: 'a',
  b: 'b',
  c: 'c',
  Delta: '\\Delta',
  L: '\\mathbf{L}',
};

/** What each term is, in words (the legend). */
export const TERM_NAME: Readonly<Record<Term, string>> = {
  O: 'ray origin',
  D: 'ray direction',
  t: 'parameter along the ray',
  n: 'plane normal',
  P0: 'point on the plane',
  C: 'sphere centre',
  r: 'sphere radius',
  a: '= D·D',
  b: '= 2 D·L',
  c: '= L·L − r²',
  Delta: 'discriminant',
  L: '= O − C',
};

export const PAGE_BACKGROUND = '#ffffff';
export const HIGHLIGHT_BACKGROUND = '#fff8e1';

/** Wraps TeX in the term's colour. */
export function col(term: Term, tex: string): string {
  return `\\textcolor{${TERM_COLOR[term]}}{${tex}}`;
}

/** The term's symbol in its colour. */
export function sym(term: Term): string {
  return col(term, TERM_TEX[term]);
}

/** Every term's coloured symbol, for the derivations to destructure (`const { O, D } = SYM`). */
export const SYM: Readonly<Record<Term, string>> = Object.fromEntries(
  (Object.keys(TERM_TEX) as Term[]).map((term) => [term, sym(term)]),
) as Record<Term, string>;

/** WCAG relative luminance of #rrggbb. */
export function luminance(hex: string): number {
  const ch = [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16) / 255);
  const lin = ch.map((c) => (c <= 0.03928 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4));
  return 0.2126 * (lin[0] ?? 0) + 0.7152 * (lin[1] ?? 0) + 0.0722 * (lin[2] ?? 0);
}

export function contrast(a: string, b: string): number {
  const [hi, lo] = [luminance(a), luminance(b)].sort((x, y) => y - x) as [number, number];
  return (hi + 0.05) / (lo + 0.05);
}
