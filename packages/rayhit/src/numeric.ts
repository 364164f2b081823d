// Rounding for the formula variants of the precision section.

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
