import { describe, expect, it } from 'vitest';
import { formatDistinct, formatNum, formatTicks, niceStep, niceTicks } from './format';

describe('niceStep', () => {
  it('picks 1, 2 or 5 times a power of ten at or above span / maxTicks', () => {
    expect(niceStep(10, 5)).toBe(2);
    expect(niceStep(10, 10)).toBe(1);
    expect(niceStep(7, 2)).toBe(5);
    expect(niceStep(0.03, 3)).toBeCloseTo(0.01, 15);
  });
  it('stays finite and positive for spans from 1e-300 to 1e300', () => {
    for (const s of [1e-300, 1e-150, 1, 1e150, 1e300, Number.MAX_VALUE]) {
      const step = niceStep(s, 5);
      expect(Number.isFinite(step)).toBe(true);
      expect(step).toBeGreaterThan(0);
      expect(step).toBeGreaterThanOrEqual((s / 5) * (1 - 1e-9));
    }
  });
  it('rejects a zero, negative or non-finite span', () => {
    expect(() => niceStep(0, 5)).toThrow(RangeError);
    expect(() => niceStep(Infinity, 5)).toThrow(RangeError);
  });
});

describe('niceTicks', () => {
  it('returns the multiples of the step inside the range', () => {
    expect(niceTicks(-1, 9, 5)).toEqual([0, 2, 4, 6, 8]);
    expect(niceTicks(0, 1, 4)).toEqual([0, 0.5, 1]);
  });
  it('returns nothing for an empty, reversed or non-finite range', () => {
    expect(niceTicks(1, 1, 5)).toEqual([]);
    expect(niceTicks(2, 1, 5)).toEqual([]);
    expect(niceTicks(0, Infinity, 5)).toEqual([]);
    expect(niceTicks(-Number.MAX_VALUE, Number.MAX_VALUE, 5)).toEqual([]);
  });
  it('never yields -0', () => {
    for (const t of niceTicks(-3, 3, 6)) expect(Object.is(t, -0)).toBe(false);
  });
});

describe('formatNum', () => {
  it('prints plain numbers with trailing zeros trimmed and a real minus sign', () => {
    expect(formatNum(4)).toBe('4');
    expect(formatNum(-2.5)).toBe('−2.5');
    expect(formatNum(1 / 3)).toBe('0.3333');
    expect(formatNum(0)).toBe('0');
  });
  it('prints very large and very small numbers as d.dde±k', () => {
    expect(formatNum(1e150)).toBe('1e150');
    expect(formatNum(-1.5e-150)).toBe('−1.5e-150');
    expect(formatNum(123456789, 3)).toBe('1.23e8');
  });
  it('names the non-finite values', () => {
    expect(formatNum(Infinity)).toBe('∞');
    expect(formatNum(-Infinity)).toBe('−∞');
    expect(formatNum(NaN)).toBe('NaN');
  });
});

describe('formatDistinct', () => {
  it('adds digits until different values print differently', () => {
    const [a, b] = formatDistinct([1e8 - 1, 1e8 + 1]);
    expect(a).not.toBe(b);
    expect(Number(a)).toBe(1e8 - 1);
    expect(Number(b)).toBe(1e8 + 1);
  });
  it('keeps the short form when it already distinguishes', () => {
    expect(formatDistinct([4, 6])).toEqual(['4', '6']);
  });
  it('lets equal values print alike', () => {
    expect(formatDistinct([5, 5])).toEqual(['5', '5']);
  });
});

describe('formatTicks', () => {
  it('shows as many decimals as the step needs', () => {
    expect(formatTicks([0, 0.5, 1, 1.5], 0.5)).toEqual(['0', '0.5', '1', '1.5']);
    expect(formatTicks([99999999, 100000000, 100000001], 1)).toEqual([
      '9.9999999e7',
      '1e8',
      '1.00000001e8',
    ]);
  });
});
