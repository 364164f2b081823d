// The ray–plane kernel: t = n·(P₀ − O) / (n·D). Every plane entry point calls planeKernel; the
// float32 twin plane.f32.ts is generated from this file (scripts/gen-f32.ts).
//
// D·n = 0 is tested exactly: an epsilon would depend on the scene's scale. A t that is not
// finite (so nearly parallel that the division overflows) is a miss, never a hit at infinity;
// a finite t whose point O + t·D is not finite is invalid-input (the scene leaves the range).
// The plane's unit normal depends on the plane alone, so it is not part of the per-ray answer:
// planeNormal gives it, once per plane for a batch.

import * as limits from './limits.f64.js';
import type { PlaneAnswer, PlaneSolution } from './solution.js';
import type { Vec3 } from '../types.js';

// The module's own constants, not imported bindings: V8 folds these into inlined code, while
// an imported binding is a cell that optimised code re-reads and type-checks on every use.
const PLANE_HI2 = limits.PLANE_HI2;
const PLANE_LO2 = limits.PLANE_LO2;
const MIN_NORMAL = limits.MIN_NORMAL;
const POW2_LIMIT = limits.POW2_LIMIT;
const FINITE_MAX = limits.FINITE_MAX;

const HIT = 0;
const PARALLEL = 1;
const IN_PLANE = 2;
const BEHIND = 4;
const BEYOND = 5;
const INVALID = 6;

/** Solves R(t) = O + tD against (X − P₀)·n = 0 over [tMin, tMax]: a new answer object. */
export function planeKernel(
  ox: number,
  oy: number,
  oz: number,
  dx: number,
  dy: number,
  dz: number,
  px: number,
  py: number,
  pz: number,
  nx: number,
  ny: number,
  nz: number,
  tMin: number,
  tMax: number,
): PlaneAnswer {
  const nn = nx * nx + ny * ny + nz * nz;
  const dd = dx * dx + dy * dy + dz * dz;
  const wx = px - ox;
  const wy = py - oy;
  const wz = pz - oz;
  const ww = wx * wx + wy * wy + wz * wz;
  // The common case in one test; NaN, ±Infinity, zero vectors and extreme magnitudes fail it.
  if (
    nn <= PLANE_HI2 &&
    nn >= PLANE_LO2 &&
    dd <= PLANE_HI2 &&
    dd >= PLANE_LO2 &&
    ww <= PLANE_HI2 &&
    tMin <= tMax
  ) {
    const s = planeT(wx, wy, wz, dx, dy, dz, nx, ny, nz, tMin, tMax, 1);
    const t = s.t;
    // |O|² + |t·D|² finite: the hit point O + t·D is finite (a miss has t = NaN and passes).
    // Otherwise the same answer, with its point computed and checked.
    if (!(ox * ox + oy * oy + oz * oz + t * t * dd > FINITE_MAX)) return s;
    return pointChecked(s, ox, oy, oz, dx, dy, dz);
  }
  return planeCareful(ox, oy, oz, dx, dy, dz, px, py, pz, nx, ny, nz, tMin, tMax);
}

/**
 * The answer s, unless it is a hit whose point O + t·D is not finite: then invalid-input (the
 * scene leaves the float range; never a hit at infinity), the intermediate values kept.
 */
function pointChecked(
  s: PlaneAnswer,
  ox: number,
  oy: number,
  oz: number,
  dx: number,
  dy: number,
  dz: number,
): PlaneAnswer {
  const t = s.t;
  const qx = ox + t * dx;
  const qy = oy + t * dy;
  const qz = oz + t * dz;
  if (s.code === HIT && 0 * qx + 0 * qy + 0 * qz !== 0) {
    return { code: INVALID, t: NaN, denom: s.denom, numer: s.numer, sN: s.sN };
  }
  return s;
}

/** The kernel's answer written into `out` (with the plane's unit normal, NaN when invalid). */
export function solvePlane(
  ox: number,
  oy: number,
  oz: number,
  dx: number,
  dy: number,
  dz: number,
  px: number,
  py: number,
  pz: number,
  nx: number,
  ny: number,
  nz: number,
  tMin: number,
  tMax: number,
  out: PlaneSolution,
): void {
  const s = planeKernel(ox, oy, oz, dx, dy, dz, px, py, pz, nx, ny, nz, tMin, tMax);
  const n = s.code === INVALID ? { x: NaN, y: NaN, z: NaN } : planeNormal(nx, ny, nz);
  out.code = s.code;
  out.t = s.t;
  out.nx = n.x;
  out.ny = n.y;
  out.nz = n.z;
  out.denom = s.denom;
  out.numer = s.numer;
  out.sN = s.sN;
}

/**
 * The plane's unit normal n / |n|. Beyond 1e±150, n is first multiplied by a power of two
 * (exact), as the kernel does, so that n·n neither overflows nor underflows.
 */
export function planeNormal(nx: number, ny: number, nz: number): Vec3 {
  const nn = nx * nx + ny * ny + nz * nz;
  if (nn <= PLANE_HI2 && nn >= PLANE_LO2) {
    const len = Math.sqrt(nn);
    return { x: nx / len, y: ny / len, z: nz / len };
  }
  const sN = pow2Inverse(Math.max(Math.abs(nx), Math.abs(ny), Math.abs(nz)));
  const mx = nx * sN;
  const my = ny * sN;
  const mz = nz * sN;
  const len = Math.sqrt(mx * mx + my * my + mz * mz);
  return { x: mx / len, y: my / len, z: mz / len };
}

function planeCareful(
  ox: number,
  oy: number,
  oz: number,
  dx: number,
  dy: number,
  dz: number,
  px: number,
  py: number,
  pz: number,
  nx: number,
  ny: number,
  nz: number,
  tMin: number,
  tMax: number,
): PlaneAnswer {
  const wx = px - ox;
  const wy = py - oy;
  const wz = pz - oz;
  const finite =
    Number.isFinite(ox) &&
    Number.isFinite(oy) &&
    Number.isFinite(oz) &&
    Number.isFinite(dx) &&
    Number.isFinite(dy) &&
    Number.isFinite(dz) &&
    Number.isFinite(nx) &&
    Number.isFinite(ny) &&
    Number.isFinite(nz) &&
    Number.isFinite(wx) && // P₀ − O itself may overflow
    Number.isFinite(wy) &&
    Number.isFinite(wz);
  if (
    !finite ||
    (dx === 0 && dy === 0 && dz === 0) ||
    (nx === 0 && ny === 0 && nz === 0) ||
    !(tMin <= tMax)
  ) {
    return invalid();
  }
  // t = n·W / n·D is unchanged when n is scaled, and also when D and W are scaled by the same
  // factor; powers of two keep every product in range without rounding anything.
  const sN = pow2Inverse(Math.max(Math.abs(nx), Math.abs(ny), Math.abs(nz)));
  const sW = pow2Inverse(
    Math.max(Math.abs(dx), Math.abs(dy), Math.abs(dz), Math.abs(wx), Math.abs(wy), Math.abs(wz)),
  );
  const mx = nx * sN;
  const my = ny * sN;
  const mz = nz * sN;
  const ex = dx * sW;
  const ey = dy * sW;
  const ez = dz * sW;
  const vx = wx * sW;
  const vy = wy * sW;
  const vz = wz * sW;
  // Only inputs beyond about 1e±150 get here. If a non-zero component scales to a subnormal
  // or to zero, or a product of two non-zero components falls below the normal range, digits
  // that decide the answer (a zero test, a sign) may be gone: say invalid-input rather than
  // risk a wrong classification.
  if (
    lost(nx, mx) ||
    lost(ny, my) ||
    lost(nz, mz) ||
    lost(dx, ex) ||
    lost(dy, ey) ||
    lost(dz, ez) ||
    lost(wx, vx) ||
    lost(wy, vy) ||
    lost(wz, vz) ||
    lossy(mx, ex) ||
    lossy(my, ey) ||
    lossy(mz, ez) ||
    lossy(mx, vx) ||
    lossy(my, vy) ||
    lossy(mz, vz)
  ) {
    return invalid();
  }
  const s = planeT(vx, vy, vz, ex, ey, ez, mx, my, mz, tMin, tMax, sN * sW);
  return pointChecked(s, ox, oy, oz, dx, dy, dz);
}

/** True when a and b are non-zero but a·b falls below the normal range (or to zero). */
function lossy(a: number, b: number): boolean {
  return a !== 0 && b !== 0 && Math.abs(a * b) < MIN_NORMAL;
}

/** True when x ≠ 0 became `scaled`, a subnormal or zero: it carries fewer digits than assumed. */
function lost(x: number, scaled: number): boolean {
  return x !== 0 && !(Math.abs(scaled) >= MIN_NORMAL);
}

/** A power of two s with m·s near 1 (clamped so that s is a finite normal number). */
function pow2Inverse(m: number): number {
  return 2 ** Math.max(-POW2_LIMIT, Math.min(POW2_LIMIT, -Math.floor(Math.log2(m))));
}

/**
 * t = numer / denom classified against the range; sN is the scaling applied to n (and W, D).
 * A constant, not a function declaration: optimised code need not re-check the call target.
 */
const planeT = function planeT(
  wx: number,
  wy: number,
  wz: number,
  dx: number,
  dy: number,
  dz: number,
  nx: number,
  ny: number,
  nz: number,
  tMin: number,
  tMax: number,
  sN: number,
): PlaneAnswer {
  const denom = nx * dx + ny * dy + nz * dz;
  const numer = nx * wx + ny * wy + nz * wz;
  let code = HIT;
  let t = NaN;
  if (denom === 0) {
    code = numer === 0 ? IN_PLANE : PARALLEL;
  } else {
    const q = numer / denom;
    if (q - q !== 0) {
      code = PARALLEL; // t overflowed: parallel as far as this precision can tell
    } else if (q < tMin) {
      code = BEHIND;
    } else if (q > tMax) {
      code = BEYOND;
    } else {
      t = q + 0; // + 0 turns −0 (origin on the plane) into 0
    }
  }
  return { code, t, denom, numer, sN };
};

function invalid(): PlaneAnswer {
  return { code: INVALID, t: NaN, denom: NaN, numer: NaN, sN: 1 };
}
