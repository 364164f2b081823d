// Rounding and exact power-of-two scaling shared by every kernel.

/** Rounds the result of one arithmetic operation: identity for float64, Math.fround for float32. */
export type Round = (x: number) => number;

/** float64: JavaScript already rounds every operation to double. */
export const f64: Round = (x) => x;

/** float32: round after every operation, as a GPU computes. */
export const f32: Round = Math.fround;

export type Precision = 'f64' | 'f32';

export function rounding(precision: Precision): Round {
  return precision === 'f32' ? f32 : f64;
}

/**
 * Magnitudes outside [2^-k, 2^k] are rescaled before squaring so that products of two or
 * four of them neither overflow nor underflow (k = 200 in float64, 30 in float32).
 */
export function scaleLimit(round: Round): number {
  return round === f64 ? 2 ** 200 : 2 ** 30;
}

/**
 * A power of two s with m·s near 1. Multiplying by it is exact (no rounding), so the scaled
 * problem has exactly the same roots up to the same exact factor.
 */
export function pow2Inverse(m: number): number {
  const e = Math.floor(Math.log2(m));
  // Clamp so that s itself is a finite normal double even for subnormal or huge m.
  return 2 ** Math.max(-1000, Math.min(1000, -e));
}
