// The ray–sphere kernel. Every sphere entry point (public, steps, batch, transformed) calls
// solveSphere; the float32 twin sphere.f32.ts is generated from this file by rounding every
// operation (scripts/gen-f32.ts), so both precisions run the same algorithm.
//
// Discriminant after Ray Tracing Gems ch. 7 (Haines, Günther, Akenine-Möller): with
// L = O − C, a = D·D, b' = D·L, c = L·L − r², Δ' = a·(r² − |L − (b'/a)D|²), which does not
// cancel for a small, distant sphere; roots q = −(b' + sign(b')·√Δ'), t0 = q/a, t1 = c/q.

import { HI2, LO2, POW2_LIMIT } from './limits.f64.js';
import type { SphereSolution } from './solution.js';

const HIT = 0;
const NO_REAL_ROOTS = 3;
const BEHIND = 4;
const BEYOND = 5;
const INVALID = 6;

/** Solves R(t) = O + tD against |X − C| = r over [tMin, tMax]; writes the answer into `out`. */
export function solveSphere(
  ox: number,
  oy: number,
  oz: number,
  dx: number,
  dy: number,
  dz: number,
  cx: number,
  cy: number,
  cz: number,
  r: number,
  tMin: number,
  tMax: number,
  out: SphereSolution,
): void {
  const lx = ox - cx;
  const ly = oy - cy;
  const lz = oz - cz;
  const a = dx * dx + dy * dy + dz * dz;
  const ll = lx * lx + ly * ly + lz * lz;
  const r2 = r * r;
  const m = ll + r2;
  // One test covers the common case; NaN, ±Infinity, a zero direction and magnitudes whose
  // products would overflow or underflow all fail it and take the careful path.
  if (!(a <= HI2 && a >= LO2 && m <= HI2 && m >= LO2 && r > 0 && tMin <= tMax)) {
    solveSphereCareful(ox, oy, oz, dx, dy, dz, cx, cy, cz, r, tMin, tMax, out);
    return;
  }
  const halfB = dx * lx + dy * ly + dz * lz;
  const c = ll - r2;
  // f = L − (b'/a)·D runs from C to the point of the line closest to C.
  const k = halfB / a;
  const fx = lx - k * dx;
  const fy = ly - k * dy;
  const fz = lz - k * dz;
  const disc = a * (r2 - (fx * fx + fy * fy + fz * fz));
  out.a = a;
  out.halfB = halfB;
  out.c = c;
  out.disc = disc;
  out.sD = 1;
  out.sL = 1;
  if (!(disc >= 0)) {
    out.code = NO_REAL_ROOTS;
    out.t = out.t0 = out.t1 = out.nx = out.ny = out.nz = NaN;
    return;
  }
  sphereRoots(fx, fy, fz, dx, dy, dz, a, halfB, c, disc, tMin, tMax, out);
}

/**
 * The stable roots of a·t² + 2b'·t + c = 0 given Δ' ≥ 0, the one in range and its normal.
 * A function of its own so that it and solveSphere each stay under V8's inlining limit (460
 * bytes of bytecode): a batch loop then inlines the whole kernel and keeps the numbers unboxed.
 */
function sphereRoots(
  fx: number, // f = L − (b'/a)·D
  fy: number,
  fz: number,
  dx: number,
  dy: number,
  dz: number,
  a: number,
  halfB: number,
  c: number,
  disc: number,
  tMin: number,
  tMax: number,
  out: SphereSolution,
): void {
  const sqrtDisc = Math.sqrt(disc);
  const q = halfB >= 0 ? -(halfB + sqrtDisc) : sqrtDisc - halfB;
  const qa = q / a;
  const cq = q === 0 ? qa : c / q; // q = 0 only when b' = Δ' = 0: the double root 0 = q/a
  const t0 = (qa < cq ? qa : cq) + 0; // + 0 turns a −0 root (c = 0) into 0
  const t1 = (qa < cq ? cq : qa) + 0;
  out.t0 = t0;
  out.t1 = t1;
  const t = t0 >= tMin && t0 <= tMax ? t0 : t1;
  if (!(t >= tMin && t <= tMax)) {
    out.code = t1 < tMin ? BEHIND : BEYOND;
    out.t = out.nx = out.ny = out.nz = NaN;
    return;
  }
  // Outward normal from P − C = f + (t − t_ca)·D, where t − t_ca is exactly ∓√Δ'/a: both terms
  // are of the sphere's size, so nothing cancels however far away it is (L + t·D would, and
  // P − C worse). Divided by its own length so that it is unit even where f is inexact.
  const h = (t === t0 ? -sqrtDisc : sqrtDisc) / a;
  const px = fx + h * dx;
  const py = fy + h * dy;
  const pz = fz + h * dz;
  const len = Math.sqrt(px * px + py * py + pz * pz);
  if (!(len > 0 && len - len === 0)) {
    // r² underflowed beside |L|² (a sphere ~1e300 times smaller than its distance): no normal
    out.code = INVALID;
    out.t = out.nx = out.ny = out.nz = NaN;
    return;
  }
  out.nx = px / len;
  out.ny = py / len;
  out.nz = pz / len;
  out.t = t;
  out.code = HIT;
}

/**
 * Invalid input, or magnitudes outside the fast path's range. D is multiplied by sD and O, C,
 * r by sL, all powers of two: nothing is rounded, and the scaled problem's roots are exactly
 * t·sL/sD. The scaled problem then takes the fast path.
 */
function solveSphereCareful(
  ox: number,
  oy: number,
  oz: number,
  dx: number,
  dy: number,
  dz: number,
  cx: number,
  cy: number,
  cz: number,
  r: number,
  tMin: number,
  tMax: number,
  out: SphereSolution,
): void {
  const finite =
    Number.isFinite(ox) &&
    Number.isFinite(oy) &&
    Number.isFinite(oz) &&
    Number.isFinite(dx) &&
    Number.isFinite(dy) &&
    Number.isFinite(dz) &&
    Number.isFinite(cx) &&
    Number.isFinite(cy) &&
    Number.isFinite(cz) &&
    Number.isFinite(r);
  if (!finite || (dx === 0 && dy === 0 && dz === 0) || !(r > 0) || !(tMin <= tMax)) {
    invalid(out);
    return;
  }
  const lx = ox - cx;
  const ly = oy - cy;
  const lz = oz - cz;
  // Scale by |L| and r; if O − C itself overflows, by |O| and |C|.
  const mL =
    Number.isFinite(lx) && Number.isFinite(ly) && Number.isFinite(lz)
      ? Math.max(Math.abs(lx), Math.abs(ly), Math.abs(lz), r)
      : Math.max(
          Math.abs(ox),
          Math.abs(oy),
          Math.abs(oz),
          Math.abs(cx),
          Math.abs(cy),
          Math.abs(cz),
        );
  const sD = pow2Inverse(Math.max(Math.abs(dx), Math.abs(dy), Math.abs(dz)));
  const sL = pow2Inverse(mL);
  const st = sD / sL;
  const ex = dx * sD;
  const ey = dy * sD;
  const ez = dz * sD;
  const kx = ox * sL - cx * sL;
  const ky = oy * sL - cy * sL;
  const kz = oz * sL - cz * sL;
  const rs = r * sL;
  const a = ex * ex + ey * ey + ez * ez;
  const m = kx * kx + ky * ky + kz * kz + rs * rs;
  if (!(a <= HI2 && a >= LO2 && m <= HI2 && m >= LO2 && rs > 0)) {
    invalid(out); // beyond what this precision can represent even after rescaling
    return;
  }
  solveSphere(
    ox * sL,
    oy * sL,
    oz * sL,
    ex,
    ey,
    ez,
    cx * sL,
    cy * sL,
    cz * sL,
    rs,
    tMin / st,
    tMax / st,
    out,
  );
  out.sD = sD;
  out.sL = sL;
  out.t0 = out.t0 * st;
  out.t1 = out.t1 * st;
  out.t = out.t * st;
  if (out.code === HIT && out.t - out.t !== 0) {
    out.code = out.t > 0 ? BEYOND : BEHIND; // |t| overflows: no representable hit
    out.t = NaN;
  }
}

/** A power of two s with m·s near 1 (clamped so that s is a finite normal number). */
function pow2Inverse(m: number): number {
  return 2 ** Math.max(-POW2_LIMIT, Math.min(POW2_LIMIT, -Math.floor(Math.log2(m))));
}

function invalid(out: SphereSolution): void {
  out.code = INVALID;
  out.t = NaN;
  out.t0 = NaN;
  out.t1 = NaN;
  out.a = NaN;
  out.halfB = NaN;
  out.c = NaN;
  out.disc = NaN;
  out.nx = NaN;
  out.ny = NaN;
  out.nz = NaN;
  out.sD = 1;
  out.sL = 1;
}
