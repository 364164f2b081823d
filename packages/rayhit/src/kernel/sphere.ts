// The ray–sphere kernel. Every sphere entry point (public, steps, batch, transformed) calls
// sphereKernel; the float32 twin sphere.f32.ts is generated from this file by rounding every
// operation (scripts/gen-f32.ts), so both precisions run the same algorithm.
//
// Discriminant after Ray Tracing Gems ch. 7 (Haines, Günther, Akenine-Möller): with
// L = O − C, a = D·D, b' = D·L, c = L·L − r², Δ' = a·(r² − |L − (b'/a)D|²), which does not
// cancel for a small, distant sphere; roots q = −(b' + sign(b')·√Δ'), t0 = q/a, t1 = c/q.
//
// Shaped for V8: the fast path is one function under the 460-byte inlining limit that builds
// its answer in one object literal at its end. A caller that inlines it and reads only some
// fields (a batch loop: t and code) gets the object replaced by registers and the unread work
// (the normal's divisions) dropped; nothing is allocated per ray.

import * as limits from './limits.f64.js';
import type { SphereAnswer, SphereSolution } from './solution.js';

// The module's own constants, not imported bindings: V8 folds these into inlined code, while
// an imported binding is a cell that optimised code re-reads and type-checks on every use.
const HI2 = limits.HI2;
const LO2 = limits.LO2;
const POW2_LIMIT = limits.POW2_LIMIT;
const LEN2_MIN = limits.LEN2_MIN;
const FINITE_MAX = limits.FINITE_MAX;

const HIT = 0;
const BEHIND = 4;
const BEYOND = 5;
const INVALID = 6;

/** Solves R(t) = O + tD against |X − C| = r over [tMin, tMax]: a new solution object. */
export function sphereKernel(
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
): SphereAnswer {
  const lx = ox - cx;
  const ly = oy - cy;
  const lz = oz - cz;
  const a = dx * dx + dy * dy + dz * dz;
  const ll = lx * lx + ly * ly + lz * lz;
  const r2 = r * r;
  const m = ll + r2;
  // |O|² finite too: then the hit point O + t·D (|t·D| ≤ |L| + r) cannot overflow.
  const oo = ox * ox + oy * oy + oz * oz;
  // One test covers the common case; NaN, ±Infinity, a zero direction and magnitudes whose
  // products would overflow or underflow all fail it and take the careful path.
  if (!(
    a <= HI2 &&
    a >= LO2 &&
    m <= HI2 &&
    m >= LO2 &&
    oo <= FINITE_MAX &&
    r > 0 &&
    tMin <= tMax
  )) {
    return sphereCareful(ox, oy, oz, dx, dy, dz, cx, cy, cz, r, tMin, tMax);
  }
  const halfB = dx * lx + dy * ly + dz * lz;
  const c = ll - r2;
  // f = L − (b'/a)·D runs from C to the point of the line closest to C.
  const k = halfB / a;
  const fx = lx - k * dx;
  const fy = ly - k * dy;
  const fz = lz - k * dz;
  const disc = a * (r2 - (fx * fx + fy * fy + fz * fz));
  return sphereRoots(fx, fy, fz, dx, dy, dz, a, halfB, c, disc, tMin, tMax);
}

/**
 * The stable roots of a·t² + 2b'·t + c = 0, the one in range and its normal, as the kernel's
 * answer. A function of its own so that it and sphereKernel each stay under V8's inlining
 * limit (460 bytes of bytecode): a caller's loop then inlines the whole fast path. A constant,
 * not a function declaration: optimised code then need not re-check the call target per ray.
 */
const sphereRoots = function sphereRoots(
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
): SphereAnswer {
  // Reason codes as literals (REASON_CODE): each module constant costs bytecode, and the fast
  // path must stay inside V8's inlining budget.
  let code = 3; // no-real-roots
  let t = NaN; // every number below is NaN until set (copied from t: less bytecode)
  let t0 = t;
  let t1 = t;
  let vx = t;
  let vy = t;
  let vz = t;
  let len = t;
  if (disc >= 0) {
    const sqrtDisc = Math.sqrt(disc);
    const q = halfB >= 0 ? -(halfB + sqrtDisc) : sqrtDisc - halfB;
    const qa = q / a;
    const cq = q === 0 ? qa : c / q; // q = 0 only when b' = Δ' = 0: the double root 0 = q/a
    t0 = (qa < cq ? qa : cq) + 0; // + 0 turns a −0 root (c = 0) into 0
    t1 = (qa < cq ? cq : qa) + 0;
    const near = t0 >= tMin && t0 <= tMax;
    code = t1 < tMin ? 4 : 5; // behind : beyond
    if (near || (t1 >= tMin && t1 <= tMax)) {
      // Outward normal from P − C = f + (t − t_ca)·D, where t − t_ca is exactly ∓√Δ'/a: both
      // terms are of the sphere's size, so nothing cancels however far away it is (L + t·D
      // would). Divided by its own length so that it is unit even where f is inexact.
      const h = (near ? -sqrtDisc : sqrtDisc) / a;
      vx = fx + h * dx;
      vy = fy + h * dy;
      vz = fz + h * dz;
      const n2 = vx * vx + vy * vy + vz * vz;
      // v tiny beside the float range (r ~1e-160 of |L|): its squares lost digits, rescale
      const norm = n2 >= LEN2_MIN ? Math.sqrt(n2) : scaledLength(vx, vy, vz);
      // r² underflowed beside |L|² (a sphere ~1e300 times smaller than its distance): no
      // normal, and len stays NaN
      code = 6; // invalid-input
      if (norm > 0 && norm < Infinity) {
        t = near ? t0 : t1;
        len = norm;
        code = 0; // hit
      }
    }
  }
  return { code, t, vx, vy, vz, len, a, halfB, c, disc, t0, t1, sD: 1, sL: 1 };
};

/** The kernel's answer written into `out`, for callers that keep one solution object. */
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
  const s = sphereKernel(ox, oy, oz, dx, dy, dz, cx, cy, cz, r, tMin, tMax);
  const len = s.len;
  out.code = s.code;
  out.t = s.t;
  out.nx = s.vx / len;
  out.ny = s.vy / len;
  out.nz = s.vz / len;
  out.a = s.a;
  out.halfB = s.halfB;
  out.c = s.c;
  out.disc = s.disc;
  out.t0 = s.t0;
  out.t1 = s.t1;
  out.sD = s.sD;
  out.sL = s.sL;
}

/**
 * Invalid input, or magnitudes outside the fast path's range. D is multiplied by sD and
 * L = O − C, r by sL, all powers of two: nothing is rounded, and the scaled problem's roots are
 * exactly t·sL/sD. The scaled problem then takes the fast path. A hit whose point O + t·D is
 * not finite is invalid-input: the scene reaches past the float range.
 */
function sphereCareful(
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
): SphereAnswer {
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
    return invalid();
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
    return invalid(); // beyond what this precision can represent even after rescaling
  }
  // st overflows when both scalings are extreme (|D| near 2^-1020 beside |L| near 2^40): then
  // they are applied one at a time. Both magnify t, so an intermediate overflows only if t does,
  // and a root 0 stays 0 (0·∞ would be NaN).
  const wide = st === Infinity;
  // L itself as the origin and the centre at 0: the same L bits (kx − 0 = kx), and an origin
  // that is small, so the scaled problem takes the fast path however large O is.
  const lo = wide ? (tMin * sL) / sD : tMin / st;
  const hi = wide ? (tMax * sL) / sD : tMax / st;
  const s = sphereKernel(kx, ky, kz, ex, ey, ez, 0, 0, 0, rs, lo, hi);
  const t = wide ? (s.t * sD) / sL : s.t * st;
  // |t| overflows: no representable hit
  const lost = s.code === HIT && t - t !== 0;
  // The hit's point O + t·D past the float range (O or C near its top): no usable hit.
  const px = ox + t * dx;
  const py = oy + t * dy;
  const pz = oz + t * dz;
  const outside = s.code === HIT && !lost && 0 * px + 0 * py + 0 * pz !== 0;
  const none = lost || outside;
  return {
    code: lost ? (t > 0 ? BEYOND : BEHIND) : outside ? INVALID : s.code,
    t: none ? NaN : t,
    vx: none ? NaN : s.vx,
    vy: none ? NaN : s.vy,
    vz: none ? NaN : s.vz,
    len: none ? NaN : s.len,
    a: s.a,
    halfB: s.halfB,
    c: s.c,
    disc: s.disc,
    t0: wide ? (s.t0 * sD) / sL : s.t0 * st,
    t1: wide ? (s.t1 * sD) / sL : s.t1 * st,
    sD,
    sL,
  };
}

/** |v| for a v whose squares would underflow: measured at an exact power-of-two scale. */
function scaledLength(vx: number, vy: number, vz: number): number {
  const s = pow2Inverse(Math.max(Math.abs(vx), Math.abs(vy), Math.abs(vz)));
  const ux = vx * s;
  const uy = vy * s;
  const uz = vz * s;
  return Math.sqrt(ux * ux + uy * uy + uz * uz) / s;
}

/** A power of two s with m·s near 1 (clamped so that s is a finite normal number). */
function pow2Inverse(m: number): number {
  return 2 ** Math.max(-POW2_LIMIT, Math.min(POW2_LIMIT, -Math.floor(Math.log2(m))));
}

function invalid(): SphereAnswer {
  return {
    code: INVALID,
    t: NaN,
    vx: NaN,
    vy: NaN,
    vz: NaN,
    len: NaN,
    a: NaN,
    halfB: NaN,
    c: NaN,
    disc: NaN,
    t0: NaN,
    t1: NaN,
    sD: 1,
    sL: 1,
  };
}
