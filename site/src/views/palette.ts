// One colour per quantity, shared by the 3D view, the plots and the derivation's \color{…}.
// Each passes WCAG AA (≥ 4.5:1) as text on PAGE_BACKGROUND, and the seven term colours stay
// apart (CIELAB ΔE ≥ 10) under simulated protanopia, deuteranopia and tritanopia — palette.test.ts
// checks both. Colour is never the only cue: every coloured thing also carries a text label.

/** The background the palette was checked against (the page and the 3D canvas). */
export const PAGE_BACKGROUND = '#ffffff';

/** The derivation's terms: origin O, direction D, parameter t, normal n, plane point P₀, centre C, radius r. */
export const TERM_COLOURS = {
  O: '#222222',
  D: '#0072B2',
  t: '#B35900',
  n: '#007A5E',
  P0: '#A63C8A',
  C: '#C0392B',
  r: '#5B3F8C',
} as const;

export type Term = keyof typeof TERM_COLOURS;

/** Colours of states rather than terms: the ray's line and the case highlight. */
export const STATE_COLOURS = {
  ray: '#555555',
  hit: '#0B6E35',
  miss: '#B0002A',
  degenerate: '#7A5200',
} as const;

/** The case highlight: hits green, degenerate in-plane ochre, misses red, no-primitive neutral. */
export function caseColour(kind: CaseStyle): string {
  return kind === 'hit'
    ? STATE_COLOURS.hit
    : kind === 'degenerate'
      ? STATE_COLOURS.degenerate
      : kind === 'neutral'
        ? TERM_COLOURS.O
        : STATE_COLOURS.miss;
}

export type CaseStyle = 'hit' | 'miss' | 'degenerate' | 'neutral';

/**
 * How a case is drawn: the ray alone (section 1) has nothing to hit and is neutral; otherwise
 * in-plane is degenerate, and a case is a hit exactly when the model has a hit marker.
 */
export function caseStyle(caseName: string, hasHit: boolean, kind?: string): CaseStyle {
  if (kind === 'ray') return 'neutral';
  if (caseName === 'in-plane') return 'degenerate';
  return hasHit ? 'hit' : 'miss';
}

/** '#rrggbb' → 0xrrggbb, for three.js materials. */
export function hexToInt(hex: string): number {
  if (!/^#[0-9a-fA-F]{6}$/.test(hex)) throw new RangeError(`colour: expected #rrggbb, got ${hex}`);
  return parseInt(hex.slice(1), 16);
}

/**
 * A Svelte action that exposes the palette as CSS custom properties (--c-O, --c-t, …,
 * --c-hit, --c-miss, …) on an element, through the CSSOM so a strict CSP allows it. Component
 * styles then use var(--c-t) and the hex values live only in this file.
 */
export function paletteVars(node: HTMLElement): void {
  for (const [k, v] of Object.entries(TERM_COLOURS)) node.style.setProperty(`--c-${k}`, v);
  for (const [k, v] of Object.entries(STATE_COLOURS)) node.style.setProperty(`--c-${k}`, v);
}
