/**
 * cos and sin of an angle given in degrees, computed with +, −, × and ÷ alone.
 *
 * Why not Math.cos(deg · π/180): ECMAScript leaves Math.sin and Math.cos "implementation-
 * approximated", and engines differ in the last bit. Node 20 (V8 11.3) and Chromium 156 disagree
 * on about 3% of random angles, so the same rotation composed a different matrix in the page and
 * in the tests that check the page — and a near-tangent ellipsoid was a hit in one and a miss in
 * the other. The four basic operations are correctly rounded by IEEE 754 on every engine, and
 * JavaScript never fuses them, so these functions give the same bits everywhere.
 *
 * The method: reduce in degrees, where it is exact (x % 360, then the nearest multiple of 90),
 * so 90°, 180° and 270° give exact 0 and ±1 (Math.cos(π/2) is 6.1e-17); convert the remainder,
 * |x| ≤ 45°, to radians once; evaluate the Taylor series of sin and cos there (at π/4 the first
 * omitted terms are below 1e-19 relative), in Horner form. Within about one ulp of the exact
 * value (test/degrees.test.ts measures it against a 200-bit fixed-point reference).
 */

const RAD_PER_DEG = Math.PI / 180;

// 1/n! for the terms y³…y¹⁷ of sin and y⁴…y¹⁸ of cos, alternating in sign.
const S3 = -1 / 6;
const S5 = 1 / 120;
const S7 = -1 / 5040;
const S9 = 1 / 362880;
const S11 = -1 / 39916800;
const S13 = 1 / 6227020800;
const S15 = -1 / 1307674368000;
const S17 = 1 / 355687428096000;
const C4 = 1 / 24;
const C6 = -1 / 720;
const C8 = 1 / 40320;
const C10 = -1 / 3628800;
const C12 = 1 / 479001600;
const C14 = -1 / 87178291200;
const C16 = 1 / 20922789888000;
const C18 = -1 / 6402373705728000;

/** sin y for |y| ≤ π/4. */
function sinSmall(y: number): number {
  const z = y * y;
  const p = S3 + z * (S5 + z * (S7 + z * (S9 + z * (S11 + z * (S13 + z * (S15 + z * S17))))));
  return y + y * z * p;
}

/** cos y for |y| ≤ π/4. */
function cosSmall(y: number): number {
  const z = y * y;
  const q = C4 + z * (C6 + z * (C8 + z * (C10 + z * (C12 + z * (C14 + z * (C16 + z * C18))))));
  // 1 − z/2 rounds; add back what the rounding lost, then the small terms (an error-free split
  // of the largest subtraction, so near 45° the result keeps its last bit).
  const h = 0.5 * z;
  const w = 1 - h;
  return w + (1 - w - h + z * z * q);
}

/** [cos θ, sin θ] for θ in degrees; NaN for a non-finite angle. */
export function cosSinDeg(deg: number): [cos: number, sin: number] {
  const r = deg % 360; // exact (IEEE remainder with the dividend's sign), NaN for ±∞ and NaN
  const q = Math.round(r / 90); // −4 … 4
  const y = (r - 90 * q) * RAD_PER_DEG; // r − 90q is exact (Sterbenz), |r − 90q| ≤ 45 (+ rounding)
  const c = cosSmall(y);
  const s = sinSmall(y);
  // Negation as 0 − v, so an exact zero is +0, never −0 (the matrix shows 0, not −0).
  switch (((q % 4) + 4) % 4) {
    case 0:
      return [c, s];
    case 1:
      return [0 - s, c];
    case 2:
      return [0 - c, 0 - s];
    default:
      return [s, 0 - c];
  }
}
