import { describe, expect, it } from 'vitest';
import {
  PAGE_BACKGROUND,
  STATE_COLOURS,
  TERM_COLOURS,
  caseColour,
  caseStyle,
  hexToInt,
} from './palette';

// WCAG 2.x relative luminance and contrast ratio.
const channels = (hex: string): [number, number, number] => [
  parseInt(hex.slice(1, 3), 16) / 255,
  parseInt(hex.slice(3, 5), 16) / 255,
  parseInt(hex.slice(5, 7), 16) / 255,
];
const toLinear = (c: number): number => (c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4);
const luminance = (rgb: readonly number[]): number =>
  0.2126 * (rgb[0] as number) + 0.7152 * (rgb[1] as number) + 0.0722 * (rgb[2] as number);
const contrast = (a: string, b: string): number => {
  const la = luminance(channels(a).map(toLinear));
  const lb = luminance(channels(b).map(toLinear));
  return (Math.max(la, lb) + 0.05) / (Math.min(la, lb) + 0.05);
};

// Machado, Oliveira & Fernandes (2009) full-severity simulation matrices, on linear RGB.
const CVD: Record<string, number[][]> = {
  protanopia: [
    [0.152286, 1.052583, -0.204868],
    [0.114503, 0.786281, 0.099216],
    [-0.003882, -0.048116, 1.051998],
  ],
  deuteranopia: [
    [0.367322, 0.860646, -0.227968],
    [0.280085, 0.672501, 0.047413],
    [-0.01182, 0.04294, 0.968881],
  ],
  tritanopia: [
    [1.255528, -0.076749, -0.178779],
    [-0.078411, 0.930809, 0.147602],
    [0.004733, 0.691367, 0.3039],
  ],
};
const simulate = (hex: string, m: number[][] | null): number[] => {
  const c = channels(hex).map(toLinear);
  if (!m) return c;
  return m.map((row) =>
    Math.min(
      1,
      Math.max(
        0,
        row.reduce((s, k, i) => s + k * (c[i] as number), 0),
      ),
    ),
  );
};
/** CIELAB (D65) from linear sRGB. */
const lab = (c: number[]): [number, number, number] => {
  const [r, g, b] = c as [number, number, number];
  const X = (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047;
  const Y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
  const Z = (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883;
  const f = (t: number): number => (t > 0.008856 ? Math.cbrt(t) : 7.787 * t + 16 / 116);
  return [116 * f(Y) - 16, 500 * (f(X) - f(Y)), 200 * (f(Y) - f(Z))];
};

describe('palette', () => {
  const all = { ...TERM_COLOURS, ...STATE_COLOURS };

  it.each(Object.entries(all))(
    '%s (%s) passes WCAG AA as text on the page background',
    (_, hex) => {
      expect(contrast(hex, PAGE_BACKGROUND)).toBeGreaterThanOrEqual(4.5);
    },
  );

  it.each([['normal vision', null], ...Object.entries(CVD)] as Array<[string, number[][] | null]>)(
    'keeps the seven term colours at least ΔE 10 apart under %s',
    (_, m) => {
      const names = Object.keys(TERM_COLOURS) as Array<keyof typeof TERM_COLOURS>;
      let worst = Infinity;
      for (let i = 0; i < names.length; i++)
        for (let j = i + 1; j < names.length; j++) {
          const p = lab(simulate(TERM_COLOURS[names[i]!], m));
          const q = lab(simulate(TERM_COLOURS[names[j]!], m));
          worst = Math.min(worst, Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]));
        }
      expect(worst).toBeGreaterThanOrEqual(10);
    },
  );

  it('gives every term a different colour', () => {
    expect(new Set(Object.values(TERM_COLOURS)).size).toBe(Object.keys(TERM_COLOURS).length);
  });

  it('parses #rrggbb and rejects anything else with a RangeError', () => {
    expect(hexToInt('#0072B2')).toBe(0x0072b2);
    expect(() => hexToInt('red')).toThrow(RangeError);
    expect(() => hexToInt('#fff')).toThrow(/colour/);
  });

  it('styles in-plane as degenerate, a hit as a hit and everything else as a miss', () => {
    expect(caseStyle('in-plane', false)).toBe('degenerate');
    expect(caseStyle('two-roots-ahead', true)).toBe('hit');
    expect(caseStyle('parallel', false)).toBe('miss');
    expect(caseStyle('on the ray', false, 'ray')).toBe('neutral');
    expect(caseColour('neutral')).toBe(TERM_COLOURS.O);
    expect(caseColour('hit')).toBe(STATE_COLOURS.hit);
    expect(caseColour('miss')).toBe(STATE_COLOURS.miss);
    expect(caseColour('degenerate')).toBe(STATE_COLOURS.degenerate);
  });
});
