// float32 range limits for the generated float32 kernels (see limits.f64.ts).

export const HI2 = 2 ** 60;
export const LO2 = 2 ** -60;
export const PLANE_HI2 = 2 ** 120;
export const PLANE_LO2 = 2 ** -120;
export const MIN_NORMAL = 2 ** -126;
export const POW2_LIMIT = 120;
export const LEN2_MIN = 2 ** -101;
export const FINITE_MAX = (2 - 2 ** -23) * 2 ** 127;
