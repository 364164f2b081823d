// The angle between two directions, in degrees, from +, −, ×, ÷ and √ alone (each correctly
// rounded on every engine), so the page shows in Chromium exactly what the tests compute in
// Node: Math.acos and Math.atan are implementation-approximated and differ between engines in
// the last bit (site/e2e/engines.e2e.ts).
import type { Vec3 } from 'rayhit';

const RAD_TO_DEG = 180 / Math.PI;

/** atan x for |x| ≤ tan(π/16) ≈ 0.199: its Taylor series, 12 terms (x²⁵/25 < 1e-19). */
function atanSmall(x: number): number {
  const z = x * x;
  let s = 0;
  for (let n = 23; n >= 3; n -= 2) s = 1 / n - z * s;
  return x - x * z * s;
}

/** atan x in degrees for x ≥ 0 (x may be +∞). */
function atanDeg(x: number): number {
  if (x > 1) return 90 - atanDeg(1 / x);
  // atan x = 2 atan(x / (1 + √(1 + x²))), twice: |x| ≤ 1 becomes ≤ tan(π/16).
  const h1 = x / (1 + Math.sqrt(1 + x * x));
  const h2 = h1 / (1 + Math.sqrt(1 + h1 * h1));
  return 4 * atanSmall(h2) * RAD_TO_DEG;
}

const len = (v: Vec3): number => Math.sqrt(v.x * v.x + v.y * v.y + v.z * v.z);

/**
 * The angle between unit vectors a and b, in [0°, 180°]: 2·atan(|a − b| / |a + b|), accurate at
 * 0° and 180° where acos(a·b) loses half its digits. NaN if either is NaN.
 */
export function angleBetweenDeg(a: Vec3, b: Vec3): number {
  const d = len({ x: a.x - b.x, y: a.y - b.y, z: a.z - b.z });
  const s = len({ x: a.x + b.x, y: a.y + b.y, z: a.z + b.z });
  if (Number.isNaN(d) || Number.isNaN(s)) return NaN;
  if (s === 0) return 180;
  return 2 * atanDeg(d / s);
}
