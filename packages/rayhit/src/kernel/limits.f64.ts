// float64 range limits for the kernels' exact power-of-two rescaling.

/** Squared magnitudes inside [LO2, HI2] need no rescaling: products of two stay finite. */
export const HI2 = 2 ** 400;
export const LO2 = 2 ** -400;
/**
 * The plane's products are of two factors only (n·D, n·W): with squared magnitudes inside
 * [PLANE_LO2, PLANE_HI2] every component product is a finite normal number, so inputs from
 * 1e-150 to 1e150 are computed unscaled, exactly like the textbook formula, mixed magnitudes
 * within one vector included.
 */
export const PLANE_HI2 = 2 ** 1000;
export const PLANE_LO2 = 2 ** -1000;
/** The smallest positive normal number: a product below it has lost precision. */
export const MIN_NORMAL = 2 ** -1022;
/** Rescaling powers of two are clamped to 2^±POW2_LIMIT so that they are finite normals. */
export const POW2_LIMIT = 1000;
/**
 * A sum of squares below this has lost digits to underflow (it is under MIN_NORMAL · 2^54): the
 * length of such a vector is measured after an exact power-of-two rescaling.
 */
export const LEN2_MIN = 2 ** -968;
/** The largest finite number: a sum of squares above it has overflowed. */
export const FINITE_MAX = Number.MAX_VALUE;
