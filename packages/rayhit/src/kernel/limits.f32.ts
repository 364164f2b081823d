// float32 range limits for the generated float32 kernels (see limits.f64.ts).

export const HI2 = 2 ** 60;
export const LO2 = 2 ** -60;
export const POW2_LIMIT = 120;
