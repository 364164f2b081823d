// What a kernel found, in a plain object the caller owns: one per call or per batch, never a
// module-level scratch object. Intermediate values are in the kernel's scaled units: the
// kernel multiplies some inputs by exact powers of two (sD, sL, sN) to stay in range.

export interface SphereSolution {
  code: number; // REASON_CODE
  t: number; // the hit's t (NaN on a miss)
  nx: number; // unit outward normal at the hit (NaN on a miss)
  ny: number;
  nz: number;
  a: number; // D·D
  halfB: number; // b' = D·L
  c: number; // L·L − r²
  disc: number; // Δ' = a·(r² − |L − (b'/a)·D|²) = b'² − a·c
  t0: number; // the roots in the caller's units, t0 ≤ t1 (NaN when Δ' < 0)
  t1: number;
  sD: number; // D was multiplied by sD
  sL: number; // L and r were multiplied by sL
}

/**
 * The sphere kernel's own answer, a new object per call: the SphereSolution fields, but the
 * normal as the outward vector v = P − C (kernel units, not unit) and its length, so that a
 * caller that needs no normal (a batch without normal arrays) never pays its three divisions.
 * The unit normal is v / len (NaN on a miss).
 */
export interface SphereAnswer {
  code: number;
  t: number;
  vx: number;
  vy: number;
  vz: number;
  len: number;
  a: number;
  halfB: number;
  c: number;
  disc: number;
  t0: number;
  t1: number;
  sD: number;
  sL: number;
}

export interface PlaneSolution {
  code: number;
  t: number;
  nx: number; // unit normal of the plane
  ny: number;
  nz: number;
  denom: number; // n·D
  numer: number; // n·(P₀ − O)
  sN: number; // n was multiplied by sN (t does not change)
}

/** The plane kernel's own answer, a new object per call (the normal comes from planeNormal). */
export interface PlaneAnswer {
  code: number;
  t: number;
  denom: number;
  numer: number;
  sN: number;
}

// Constant literals (0 / 0 is folded to NaN by the parser) compile to one boilerplate copy,
// which the optimiser can replace by registers when the object does not escape.
export function newSphereSolution(): SphereSolution {
  return {
    code: 6, // invalid-input
    t: 0 / 0,
    nx: 0 / 0,
    ny: 0 / 0,
    nz: 0 / 0,
    a: 0 / 0,
    halfB: 0 / 0,
    c: 0 / 0,
    disc: 0 / 0,
    t0: 0 / 0,
    t1: 0 / 0,
    sD: 1,
    sL: 1,
  };
}

export function newPlaneSolution(): PlaneSolution {
  return {
    code: 6, // invalid-input
    t: 0 / 0,
    nx: 0 / 0,
    ny: 0 / 0,
    nz: 0 / 0,
    denom: 0 / 0,
    numer: 0 / 0,
    sN: 1,
  };
}
