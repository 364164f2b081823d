// float64 range limits for the kernels' exact power-of-two rescaling.

/** Squared magnitudes inside [LO2, HI2] need no rescaling: products of two stay finite. */
export const HI2 = 2 ** 400;
export const LO2 = 2 ** -400;
/** Rescaling powers of two are clamped to 2^±POW2_LIMIT so that they are finite normals. */
export const POW2_LIMIT = 1000;
