// Property tests of the transformed primitives (intersectRayTransformedSphere/Plane): a sphere
// or plane given in object space, placed by an affine object-to-world matrix M = T·R·S.
//
// The truth is exact: M's entries are doubles, so M⁻¹ = adj(M)/det(M) is an exact rational and
// the object-space ray o* = M⁻¹(O − T), d* = M⁻¹D is computed exactly (BigInt dyadics from
// vectors/oracle.ts) and rounded once. The oracle then solves the object-space scene; its t is
// the world t, because the direction is not renormalised.
//
// Tolerance (derived, first order, doubled to cover second-order terms; u = 2^-53):
// - the library's inverse, by cofactors: each cofactor is off by ≤ 2u·|cof|abs, det by
//   ≤ 5u·Σ|m0j|·|cof0j|abs, so entry (i, j) of fl(M⁻¹) is off by
//   E_ij ≤ 2u·(4 + 5·detAbs/|det|)·|cof_ji|abs/|det| (|cof|abs: the cofactor's two products in
//   absolute value);
// - the object ray it computes: |Δo_i| ≤ Σ_j (E_ij + 8u|M⁻¹_ij|)(|O_j| + |T_j|) and
//   |Δd_i| ≤ Σ_j (E_ij + 3u|M⁻¹_ij|)|D_j| (4 and 3 roundings of the dot products), plus the one
//   rounding of o*, d* themselves: bo = |Δo|, bd = |Δd|;
// - sphere: the line moves by η = bo + |t|·bd near the hit, so the half chord w = √(r² − h²)
//   changes by δw ≤ min(δ(w²)/w, √δ(w²)) with δ(w²) = (2h + η)·η, and the hit moves along the
//   ray by ≤ η + δw; inside |ρ|·r² ≤ 2·δ(w²) (ρ = 1 − h²/r²) the ray is tangent within the
//   perturbation and either classification is right (the tangent band);
// - plane: t = n·(p₀ − o)/(n·d) moves by ≤ (|n|·bo + |t|·|n|·bd)/(|n·d| − |n|·bd); inside
//   |n·d| ≤ 2|n|·bd the sign of n·d is the perturbation's (the near-parallel band);
// - plus twice the kernel's own bound on the object-space scene (vectors/README.md "Tolerances";
//   twice for the ulp granularity of the scale between the oracle's and the library's input).
// A bound of the same origin follows for the world point, normal and frontFace (see the checks).
// The seed is printed; replay with RAYHIT_SEED=<seed>. Prints the worst error per family.
import fc from 'fast-check';
import { afterAll, describe, expect, it } from 'vitest';
import {
  intersectRayPlane,
  intersectRaySphere,
  intersectRayTransformedPlane,
  intersectRayTransformedSphere,
  mat4Compose,
  mat4Identity,
  mat4Invert,
  rayToObject,
  type Intersection,
  type Mat4,
  type Ray,
  type Vec3,
} from '../src/index.js';
import {
  F64,
  add,
  analyzePlane,
  analyzeSphere,
  dot,
  dy,
  mul,
  roundDy,
  roundQuot,
  solvePlane,
  solveSphere,
  sub,
  ulp,
  type Analysis,
  type Dy,
  type PlaneInput,
  type PlaneSolution,
  type SphereInput,
  type SphereSolution,
  type V3,
} from '../../../vectors/oracle.js';
import { SEED, arbitraries as A, clampPlane, clampSphere, uniform } from './support/families.js';
import {
  FamilyStats,
  answerOf,
  formatTable,
  judgePlane,
  judgeSphere,
  planeArgs,
  sphereArgs,
  type Verdict,
} from './support/judge.js';

console.log(`transform.property.test: fast-check seed ${SEED} (replay with RAYHIT_SEED=${SEED})`);

const U = 2 ** -53;
const I3: readonly number[] = [0, 1, 2];
const v3 = (a: V3): Vec3 => ({ x: a[0], y: a[1], z: a[2] });
const arr = (v: Vec3): V3 => [v.x, v.y, v.z];
const norm = (a: readonly number[]): number => Math.hypot(...a);
const frob = (m: readonly (readonly number[])[]): number => Math.hypot(...m.flat());
const dot3 = (a: V3, b: V3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const sub3 = (a: V3, b: V3): V3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const scale3 = (a: V3, s: number): V3 => [a[0] * s, a[1] * s, a[2] * s];
const unit3 = (a: V3): V3 => scale3(a, 1 / norm(a));

// ---------------------------------------------------------------------------------------------
// The exact inverse of an affine matrix and the library's error bound on its own

interface Affine {
  /** linear part, row i column j (M[j·4 + i]) */
  readonly lin: readonly (readonly number[])[];
  readonly T: V3;
  /** adjugate, exact: M⁻¹ = adj / det */
  readonly adj: readonly (readonly Dy[])[];
  readonly det: Dy;
  /** M⁻¹ rounded entry by entry */
  readonly inv: readonly (readonly number[])[];
  /** the bound E_ij on |fl(M⁻¹) − M⁻¹| (header) */
  readonly E: readonly (readonly number[])[];
  /** ‖M‖_F·‖M⁻¹‖_F ≥ the condition number: how much (M⁻¹)ᵀ can turn an error in a normal */
  readonly kappa: number;
  /** ‖E‖_F·‖M‖_F: the relative error of the library's (M⁻¹)ᵀ, as it turns a normal */
  readonly invRel: number;
}

function affine(m: Mat4): Affine {
  const lin = I3.map((i) => I3.map((j) => m[j * 4 + i]!));
  const L = lin.map((row) => row.map(dy));
  const at = (i: number, j: number) => L[i % 3]![j % 3]!;
  const atF = (i: number, j: number) => lin[i % 3]![j % 3]!;
  // Signed cofactors by the cyclic rule, and their two products in absolute value.
  const cof = I3.map((i) =>
    I3.map((j) =>
      sub(mul(at(i + 1, j + 1), at(i + 2, j + 2)), mul(at(i + 1, j + 2), at(i + 2, j + 1))),
    ),
  );
  const cofAbs = I3.map((i) =>
    I3.map(
      (j) =>
        Math.abs(atF(i + 1, j + 1) * atF(i + 2, j + 2)) +
        Math.abs(atF(i + 1, j + 2) * atF(i + 2, j + 1)),
    ),
  );
  const det = add(
    add(mul(at(0, 0), cof[0]![0]!), mul(at(0, 1), cof[0]![1]!)),
    mul(at(0, 2), cof[0]![2]!),
  );
  const adj = I3.map((i) => I3.map((j) => cof[j]![i]!));
  const detF = Math.abs(roundDy(det));
  const detAbs = I3.reduce((s, j) => s + Math.abs(lin[0]![j]!) * cofAbs[0]![j]!, 0);
  const inv = adj.map((row) => row.map((c) => roundQuot(c, det)));
  const E = I3.map((i) =>
    I3.map((j) => (2 * U * (4 + (5 * detAbs) / detF) * cofAbs[j]![i]!) / detF),
  );
  return {
    lin,
    T: [m[12]!, m[13]!, m[14]!],
    adj,
    det,
    inv,
    E,
    kappa: frob(lin) * frob(inv),
    invRel: frob(E) * frob(lin),
  };
}

/** Numerators of M⁻¹(P − T) over det, exact. */
const objPointNum = (af: Affine, P: V3): Dy[] => {
  const w = I3.map((j) => sub(dy(P[j]!), dy(af.T[j]!)));
  return af.adj.map((row) => dot(row, w));
};
const objVectorNum = (af: Affine, V: V3): Dy[] => af.adj.map((row) => dot(row, V.map(dy)));
const overDet = (af: Affine, num: readonly Dy[]): V3 => [
  roundQuot(num[0]!, af.det),
  roundQuot(num[1]!, af.det),
  roundQuot(num[2]!, af.det),
];

/** The object-space ray rounded from the exact one, and the bounds bo, bd on the library's. */
function objectRay(af: Affine, O: V3, D: V3) {
  const o = overDet(af, objPointNum(af, O));
  const d = overDet(af, objVectorNum(af, D));
  const rowBound = (i: number, x: V3, rounds: number, shift: V3) =>
    I3.reduce(
      (s, j) =>
        s +
        (af.E[i]![j]! + rounds * U * Math.abs(af.inv[i]![j]!)) *
          (Math.abs(x[j]!) + Math.abs(shift[j]!)),
      0,
    );
  const bo = norm(I3.map((i) => rowBound(i, O, 8, af.T) + U * Math.abs(o[i]!)));
  const bd = norm(I3.map((i) => rowBound(i, D, 3, [0, 0, 0]) + U * Math.abs(d[i]!)));
  return { o, d, bo, bd };
}

/** M·(p, 1) and M·(v, 0) in plain doubles: only to build world inputs from object-space ones. */
const applyPoint = (m: Mat4, p: V3): V3 =>
  I3.map((i) => m[i]! * p[0] + m[4 + i]! * p[1] + m[8 + i]! * p[2] + m[12 + i]!) as unknown as V3;
const applyVector = (m: Mat4, v: V3): V3 =>
  I3.map((i) => m[i]! * v[0] + m[4 + i]! * v[1] + m[8 + i]! * v[2]) as unknown as V3;

// ---------------------------------------------------------------------------------------------
// Judging one transformed answer

/** A world-space question: a ray and range, and an object-space primitive placed by m. */
interface SphereCase {
  readonly O: V3;
  readonly D: V3;
  readonly c0: V3;
  readonly r0: number;
  readonly m: Mat4;
  readonly tMin: number;
  readonly tMax: number;
}

interface PlaneCase {
  readonly O: V3;
  readonly D: V3;
  readonly p0: V3;
  readonly n0: V3;
  readonly m: Mat4;
  readonly tMin: number;
  readonly tMax: number;
}

interface Judgement {
  readonly verdict: Verdict;
  readonly solution: SphereSolution | PlaneSolution;
  readonly analysis: Analysis | null;
  /** the bound on |Δt| this case allowed */
  readonly tolT: number;
  /** inside the band, or a root within that bound of tMin or tMax: either answer is right */
  readonly ambiguous: boolean;
}

const worldRay = (c: { O: V3; D: V3 }): Ray => ({ origin: v3(c.O), direction: v3(c.D) });
const rangeOf = (c: { tMin: number; tMax: number }) => ({ tMin: c.tMin, tMax: c.tMax });

/** The world point fl(O + t·D) is off by ≤ u(|t||D| + |P|); in object units times ‖M⁻¹‖, doubled. */
const pointRounding = (af: Affine, c: { O: V3; D: V3 }, t: number, P: V3): number =>
  frob(af.inv) * U * (Math.abs(t) * norm(c.D) + norm(P)) * 2;

/** The checks every transformed hit must pass whatever the classification; null when it does. */
function hitChecks(
  got: Extract<Intersection, { hit: true }>,
  c: { O: V3; D: V3 },
  normalBound: number,
  expectFront: boolean | null,
): string | null {
  const n = arr(got.normal);
  const len = norm(n);
  // Three divisions by a hypot good to ~2u: unit to 3u; 8u leaves room.
  if (!(Math.abs(len - 1) <= 8 * U)) return `normal not unit: |N| = ${len}`;
  const d = c.D;
  // frontFace is defined as D·N < 0 for the normal returned (same operation order).
  if (got.frontFace !== d[0] * n[0] + d[1] * n[1] + d[2] * n[2] < 0)
    return `frontFace ${got.frontFace} but D·N = ${dot3(d, n)}`;
  const cos = dot3(d, n) / norm(d);
  // The true D̂·N̂ is within normalBound of the returned one: beyond that its sign is known.
  if (
    expectFront !== null &&
    Math.abs(cos) > 2 * normalBound + 4 * U &&
    got.frontFace !== expectFront
  )
    return `frontFace ${got.frontFace}, oracle ${expectFront} (D̂·N = ${cos})`;
  if (!arr(got.point).every(Number.isFinite))
    return `non-finite point ${JSON.stringify(got.point)}`;
  return null;
}

/** An object scene the oracle calls invalid: only invalid-input is right. */
function invalidScene(got: Intersection): { verdict: Verdict; tolT: number } {
  if (!got.hit && got.reason === 'invalid-input')
    return { verdict: { why: null, banded: false, errUlps: 0, ratio: 0 }, tolT: 0 };
  return fail(`${answerOf(got).reason} on an invalid object scene`);
}

function fail(why: string, tolT = 0): { verdict: Verdict; tolT: number } {
  return { verdict: { why, banded: false, errUlps: 0, ratio: 0 }, tolT };
}

/**
 * A transformed sphere answer against the exact object-space oracle, within the derived
 * bounds (header); then the hit point on the surface, the normal against the gradient of the
 * implicit surface, and frontFace against the oracle.
 */
function judgeTransformedSphere(c: SphereCase, got: Intersection): Judgement {
  const af = affine(c.m);
  const { o, d, bo, bd } = objectRay(af, c.O, c.D);
  const obj: SphereInput = {
    origin: o,
    direction: d,
    center: c.c0,
    radius: c.r0,
    tMin: c.tMin,
    tMax: c.tMax,
  };
  const sol = solveSphere(obj, F64, 't');
  const an = analyzeSphere(sol);
  let ambiguous = false;
  const done = (r: { verdict: Verdict; tolT: number }): Judgement => ({
    ...r,
    ambiguous,
    solution: sol,
    analysis: an,
  });
  if (!sol.valid || !an) return done(invalidScene(got));
  if (!got.hit && got.reason === 'invalid-input')
    return done(fail('invalid-input on a valid scene'));
  if (got.hit && !Number.isFinite(got.t)) return done(fail(`hit with non-finite t ${got.t}`));
  const im = sol.intermediate!;
  const roots = im.t0 !== undefined ? [im.t0, im.t1!] : [-im.halfB / im.a];
  const tRef = Math.max(...roots.map(Math.abs));
  const eta = bo + tRef * bd;
  const r = c.r0;
  const rho = sol.rho!;
  const h = r * Math.sqrt(Math.max(1 - rho, 0));
  const dw2 = (2 * h + eta) * eta;
  const w = r * Math.sqrt(Math.max(rho, 0));
  const dw = w > 0 ? Math.min(dw2 / w, Math.sqrt(dw2)) : Math.sqrt(dw2);
  const dl = norm(d);
  const tolT = (2 * (eta + dw)) / dl + 2 * an.tolerance.t;
  const band = an.band || Math.abs(rho) * r * r <= 2 * dw2;
  const nearEdge = (t: number) =>
    [c.tMin, c.tMax].some((b) => Number.isFinite(b) && Math.abs(t - b) <= tolT);
  const nearRoot = (t: number) => roots.some((x) => Math.abs(t - x) <= tolT);
  const edge = roots.some(nearEdge);
  ambiguous = band || edge;
  const exp = sol.result;
  const gotReason = got.hit ? 'hit' : got.reason;
  let banded = false;
  if (gotReason !== exp.reason) {
    const explained = band
      ? !got.hit || nearRoot(got.t)
      : exp.hit
        ? nearEdge(exp.t) && (!got.hit || nearRoot(got.t))
        : got.hit
          ? roots.some((x) => Math.abs(got.t - x) <= tolT && nearEdge(x))
          : roots.some(nearEdge);
    if (!explained)
      return done(
        fail(`reason ${gotReason}, oracle ${exp.reason} (ρ = ${rho}, |Δt| bound ${tolT})`, tolT),
      );
    banded = true;
  }
  let ratio = 0;
  if (got.hit && exp.hit && !banded) {
    const dt = Math.abs(got.t - exp.t);
    ratio = dt / tolT;
    if (!(dt <= tolT)) {
      // At a range edge or in the band the other root may be the one kept.
      if ((band || edge) && nearRoot(got.t)) {
        banded = true;
        ratio = 0;
      } else return done(fail(`t ${got.t} vs exact ${exp.t}: |Δt| = ${dt} > bound ${tolT}`, tolT));
    }
  }
  if (got.hit) {
    if (!(got.t >= c.tMin && got.t <= c.tMax))
      return done(fail(`t ${got.t} outside [${c.tMin}, ${c.tMax}]`, tolT));
    const P = arr(got.point);
    // The point on the surface: |p − c0|² − r0² with p = M⁻¹(P − T), exactly.
    const q = I3.map((i) => sub(objPointNum(af, P)[i]!, mul(af.det, dy(c.c0[i]!))));
    const det2 = mul(af.det, af.det);
    const residual = roundQuot(sub(dot(q, q), mul(det2, mul(dy(r), dy(r)))), det2);
    const dp = tolT * dl + pointRounding(af, c, got.t, P);
    const resBound = 2 * (2 * r * dp + dp * dp);
    if (!(Math.abs(residual) <= resBound))
      return done(
        fail(`hit point off the surface: |p − c|² − r² = ${residual} > ${resBound}`, tolT),
      );
    // The world normal: (M⁻¹)ᵀ(p − c0), the gradient of |M⁻¹(x − T) − c0|², normalised.
    const g = unit3(
      I3.map((j) =>
        roundDy(
          dot(
            I3.map((i) => af.adj[i]![j]!),
            q,
          ),
        ),
      ) as unknown as V3,
    );
    const kernelNormal = Math.sqrt(3) * an.tolerance.normal;
    const delta =
      bo + Math.abs(got.t) * bd + pointRounding(af, c, got.t, P) + 2 * an.tolerance.along;
    const normalBound = 2 * af.kappa * (kernelNormal + (2 * delta) / r) + 2 * af.invRel + 8 * U;
    const dn = norm(sub3(arr(got.normal), g));
    if (!(dn <= normalBound))
      return done(fail(`normal off the gradient by ${dn} > ${normalBound}`, tolT));
    const front = exp.hit && !banded && !an.frontFaceEither ? exp.frontFace : null;
    const why = hitChecks(got, c, normalBound, front);
    if (why) return done(fail(why, tolT));
  }
  // ratio = |Δt| / tolT (0 when banded), so ratio·tolT·|d| is the position error along the ray.
  const errUlps = ratio === 0 ? 0 : (ratio * tolT * dl) / ulp(sol.scale!);
  return done({ verdict: { why: null, banded, errUlps, ratio }, tolT });
}

/** The same for a transformed plane (the near-parallel band instead of the tangent band). */
function judgeTransformedPlane(c: PlaneCase, got: Intersection): Judgement {
  const af = affine(c.m);
  const { o, d, bo, bd } = objectRay(af, c.O, c.D);
  const obj: PlaneInput = {
    origin: o,
    direction: d,
    point: c.p0,
    normal: c.n0,
    tMin: c.tMin,
    tMax: c.tMax,
  };
  const sol = solvePlane(obj, F64, 't');
  const an = analyzePlane(sol);
  let ambiguous = false;
  const done = (r: { verdict: Verdict; tolT: number }): Judgement => ({
    ...r,
    ambiguous,
    solution: sol,
    analysis: an,
  });
  if (!sol.valid || !an) return done(invalidScene(got));
  if (!got.hit && got.reason === 'invalid-input')
    return done(fail('invalid-input on a valid scene'));
  if (got.hit && !Number.isFinite(got.t)) return done(fail(`hit with non-finite t ${got.t}`));
  const nl = norm(c.n0);
  const denom = Math.abs(sol.intermediate!.denom);
  const dDen = nl * bd;
  const band = an.anyAcceptable || denom <= 2 * dDen;
  const tExp = sol.intermediate!.t;
  const tolT =
    band || tExp === undefined
      ? Infinity
      : (2 * (nl * bo + Math.abs(tExp) * dDen)) / (denom - dDen) + 2 * an.tolerance.t;
  const nearEdge = (t: number) =>
    [c.tMin, c.tMax].some((b) => Number.isFinite(b) && Math.abs(t - b) <= tolT);
  ambiguous = band || (tExp !== undefined && nearEdge(tExp));
  const exp = sol.result;
  const gotReason = got.hit ? 'hit' : got.reason;
  let banded = band;
  if (!band && gotReason !== exp.reason) {
    if (!(tExp !== undefined && nearEdge(tExp)))
      return done(
        fail(
          `reason ${gotReason}, oracle ${exp.reason} (n·d = ${sol.intermediate!.denom}, band ${2 * dDen})`,
          tolT,
        ),
      );
    banded = true;
  }
  let ratio = 0;
  if (got.hit && exp.hit && !banded) {
    const dt = Math.abs(got.t - exp.t);
    ratio = dt / tolT;
    if (!(dt <= tolT))
      return done(fail(`t ${got.t} vs exact ${exp.t}: |Δt| = ${dt} > bound ${tolT}`, tolT));
  }
  if (got.hit) {
    if (!(got.t >= c.tMin && got.t <= c.tMax))
      return done(fail(`t ${got.t} outside [${c.tMin}, ${c.tMax}]`, tolT));
    const P = arr(got.point);
    // The world normal: (M⁻¹)ᵀn0 = adjᵀn0 / det, normalised (det's sign included).
    const sgn = af.det.m < 0n ? -1 : 1;
    const g = unit3(
      I3.map(
        (j) =>
          sgn *
          roundDy(
            dot(
              I3.map((i) => af.adj[i]![j]!),
              c.n0.map(dy),
            ),
          ),
      ) as unknown as V3,
    );
    const normalBound = 2 * af.kappa * Math.sqrt(3) * an.tolerance.normal + 2 * af.invRel + 8 * U;
    const dn = norm(sub3(arr(got.normal), g));
    if (!(dn <= normalBound))
      return done(fail(`normal off (M⁻¹)ᵀn by ${dn} > ${normalBound}`, tolT));
    if (!banded) {
      // The point on the plane: n0·(p − p0) with p = M⁻¹(P − T), exactly.
      const q = I3.map((i) => sub(objPointNum(af, P)[i]!, mul(af.det, dy(c.p0[i]!))));
      const residual = roundQuot(dot(c.n0.map(dy), q), af.det);
      const resBound = 2 * nl * (tolT * norm(d) + pointRounding(af, c, got.t, P));
      if (!(Math.abs(residual) <= resBound))
        return done(fail(`hit point off the plane: n·(p − p₀) = ${residual} > ${resBound}`, tolT));
    }
    const front = exp.hit && !banded ? exp.frontFace : null;
    const why = hitChecks(got, c, normalBound, front);
    if (why) return done(fail(why, tolT));
  }
  // ratio = |Δt| / tolT (0 when banded), so ratio·tolT·|d| is the position error along the ray.
  const errUlps =
    ratio === 0 ? 0 : (ratio * tolT * norm(d)) / ulp(sol.scale! + Math.abs(tExp!) * norm(d));
  return done({ verdict: { why: null, banded, errUlps, ratio }, tolT });
}

// ---------------------------------------------------------------------------------------------
// Generators

const angle = fc.oneof(
  { weight: 4, arbitrary: uniform(-180, 180) },
  { weight: 1, arbitrary: fc.constantFrom(0, 90, -90, 180, 45, 30) },
);
const signed = (mag: fc.Arbitrary<number>) =>
  fc.tuple(fc.constantFrom(-1, 1), mag).map(([s, m]) => s * m);
/** Scale magnitudes 10^±1 per axis (condition ≤ 100), a reflection now and then. */
const axisScale = fc.oneof(
  { weight: 4, arbitrary: uniform(-1, 1).map((e) => 10 ** e) },
  { weight: 1, arbitrary: signed(uniform(-1, 1).map((e) => 10 ** e)) },
);
const scales = fc.oneof(
  { weight: 3, arbitrary: fc.tuple(axisScale, axisScale, axisScale) },
  { weight: 1, arbitrary: axisScale.map((s) => [s, s, s] as [number, number, number]) },
);
const translation = fc.tuple(uniform(-100, 100), uniform(-100, 100), uniform(-100, 100));
const matrices = fc
  .record({ T: translation, R: fc.tuple(angle, angle, angle), S: scales })
  .map(({ T, R, S }) => mat4Compose(v3(T), v3(R), v3(S)));

/** Object-space sphere scenes: every hard family of the scalar tests, beyond 1e±150 aside. */
const objectSpheres = fc
  .oneof(
    A.sphereRandom,
    A.sphereFar,
    A.sphereInside,
    A.sphereOnSurface,
    A.sphereGrazing,
    A.sphereUnnormalized,
    A.sphereEdges,
  )
  .map(clampSphere);

/** The same scene seen from the unit sphere's frame (o − c)/r, d/r; t is unchanged. */
const toUnit = (s: SphereInput): SphereInput => ({
  ...s,
  origin: scale3(sub3(s.origin, s.center), 1 / s.radius),
  direction: scale3(s.direction, 1 / s.radius),
  center: [0, 0, 0],
  radius: 1,
});

/** A world question whose object-space form is the family scene: O = M·o, D = M·d. */
const placedSphere = (s: SphereInput, m: Mat4): SphereCase => ({
  O: applyPoint(m, s.origin),
  D: applyVector(m, s.direction),
  c0: s.center,
  r0: s.radius,
  m,
  tMin: s.tMin,
  tMax: s.tMax,
});

const objectPlanes = fc
  .oneof(A.planeRandom, A.planeNearParallel, A.planeExactDegenerate, A.planeUnnormalized)
  .map(clampPlane);

const placedPlane = (p: PlaneInput, m: Mat4): PlaneCase => ({
  O: applyPoint(m, p.origin),
  D: applyVector(m, p.direction),
  p0: p.point,
  n0: p.normal,
  m,
  tMin: p.tMin,
  tMax: p.tMax,
});

const validWorld = (c: { O: V3; D: V3 }) =>
  [...c.O, ...c.D].every(Number.isFinite) && c.D.some((x) => x !== 0);

// ---------------------------------------------------------------------------------------------
// Running families with statistics

const sphereStats: [string, FamilyStats][] = [];
const planeStats: [string, FamilyStats][] = [];

function assertJudged<T>(stats: FamilyStats, input: T, j: Judgement): void {
  stats.add(j.verdict, { verdict: j.verdict, solution: j.solution, analysis: j.analysis }, input);
  if (j.verdict.why) throw new Error(`${j.verdict.why}\n  input: ${JSON.stringify(input)}`);
}

const RUNS = 2000;

describe('a transformed sphere (rotation, non-uniform scale: an ellipsoid) agrees with the exact oracle', () => {
  const families: [string, fc.Arbitrary<SphereCase>][] = [
    [
      'unit sphere, any placement',
      fc.record({ s: objectSpheres, m: matrices }).map(({ s, m }) => placedSphere(toUnit(s), m)),
    ],
    [
      'any object sphere, any placement',
      fc.record({ s: objectSpheres, m: matrices }).map(({ s, m }) => placedSphere(s, m)),
    ],
  ];
  for (const [name, arb] of families) {
    const stats = new FamilyStats();
    sphereStats.push([name, stats]);
    it(`${name}: hit point on the surface, t the first root in range, normal (M⁻¹)ᵀn, frontFace (${RUNS} cases)`, () => {
      fc.assert(
        fc.property(arb.filter(validWorld), (c) => {
          const got = intersectRayTransformedSphere(
            worldRay(c),
            { center: v3(c.c0), radius: c.r0 },
            c.m,
            rangeOf(c),
          );
          assertJudged(stats, c, judgeTransformedSphere(c, got));
        }),
        { seed: SEED, numRuns: RUNS },
      );
    });
  }
});

describe('a transformed plane agrees with the exact oracle', () => {
  const stats = new FamilyStats();
  planeStats.push(['any plane, any placement', stats]);
  it(`hit point on the plane, t, normal (M⁻¹)ᵀn, frontFace (${RUNS} cases)`, () => {
    const arb = fc.record({ p: objectPlanes, m: matrices }).map(({ p, m }) => placedPlane(p, m));
    fc.assert(
      fc.property(arb.filter(validWorld), (c) => {
        const got = intersectRayTransformedPlane(
          worldRay(c),
          { point: v3(c.p0), normal: v3(c.n0) },
          c.m,
          rangeOf(c),
        );
        assertJudged(stats, c, judgeTransformedPlane(c, got));
      }),
      { seed: SEED, numRuns: RUNS },
    );
  });
});

/** Every family scene of the scalar tests, as a world scene. */
const worldSpheres = objectSpheres;
const worldPlanes = objectPlanes;

describe('translation + uniform scale of the unit sphere = the plain sphere with that centre and radius', () => {
  const stats = new FamilyStats();
  sphereStats.push(['T·S(r) vs plain sphere', stats]);
  it(`same reason outside the bands, t within both bounds (${RUNS} cases)`, () => {
    fc.assert(
      fc.property(worldSpheres, (s) => {
        const m = mat4Compose(v3(s.center), v3([0, 0, 0]), v3([s.radius, s.radius, s.radius]));
        const c: SphereCase = {
          O: s.origin,
          D: s.direction,
          c0: [0, 0, 0],
          r0: 1,
          m,
          tMin: s.tMin,
          tMax: s.tMax,
        };
        const got = intersectRayTransformedSphere(
          worldRay(c),
          { center: v3([0, 0, 0]), radius: 1 },
          m,
          rangeOf(c),
        );
        const j = judgeTransformedSphere(c, got);
        assertJudged(stats, c, j);
        // M is exact here (no rotation), so the exact world sphere is the plain one: both
        // answers are judged against the same truth and differ by at most both bounds.
        const plain = intersectRaySphere(...sphereArgs(s));
        const jp = judgeSphere(s, answerOf(plain));
        expect(jp.verdict.why).toBeNull();
        const plainAmbiguous = jp.analysis && (jp.analysis.band || jp.analysis.rangeEdge);
        if (j.ambiguous || plainAmbiguous) return;
        expect(answerOf(got).reason).toBe(answerOf(plain).reason);
        if (got.hit && plain.hit) {
          const bound = j.tolT + jp.analysis!.tolerance.t;
          expect(Math.abs(got.t - plain.t), `|Δt| within ${bound}`).toBeLessThanOrEqual(bound);
        }
      }),
      { seed: SEED, numRuns: RUNS },
    );
  });

  // With s = 2^e the inverse is exact (1/s, −C/s) and the object ray is (O − C)/s, D/s with the
  // same single rounding of O − C the plain kernel makes: every quantity the kernel computes is
  // the plain one times a power of two, so t and the point are bit-identical and the normal is
  // the same unit vector renormalised once ((M⁻¹)ᵀ then normalise: within 8u).
  const pow2Cases = fc
    .record({ s: worldSpheres, j: fc.integer({ min: -3, max: 3 }) })
    .map(({ s, j }) => ({ s, e: Math.floor(Math.log2(s.radius)) + j }))
    .filter(({ e }) => Math.abs(e) <= 300);
  const unitPow2 = fc
    .record({
      s: worldSpheres,
      e: fc.integer({ min: -20, max: 20 }),
      C: fc.tuple(
        fc.integer({ min: -1000, max: 1000 }),
        fc.integer({ min: -1000, max: 1000 }),
        fc.integer({ min: -1000, max: 1000 }),
      ),
    })
    .map(({ s, e, C }) => {
      // The family scene moved onto the sphere of radius 2^e at the integer centre C.
      const u = toUnit(s);
      const k = 2 ** e;
      const origin = I3.map((i) => C[i]! + u.origin[i]! * k) as unknown as V3;
      return {
        s: { ...u, origin, direction: scale3(u.direction, k), center: C as V3, radius: k },
        e,
      };
    });
  for (const [name, arb] of [
    ['unit sphere at 2^e, integer centre', unitPow2],
    ['any sphere: radius r·2^-e placed by 2^e', pow2Cases],
  ] as const) {
    it(`${name}: bit-identical t, point and reason, normal within 8u, matches the oracle (${RUNS} cases)`, () => {
      fc.assert(
        fc.property(arb, ({ s, e }) => {
          const k = 2 ** e;
          const m = mat4Compose(v3(s.center), v3([0, 0, 0]), v3([k, k, k]));
          const got = intersectRayTransformedSphere(
            sphereArgs(s)[0],
            { center: v3([0, 0, 0]), radius: s.radius / k },
            m,
            rangeOf(s),
          );
          const plain = intersectRaySphere(...sphereArgs(s));
          expect(answerOf(got).reason).toBe(answerOf(plain).reason);
          if (!got.hit || !plain.hit) return;
          expect(Object.is(got.t, plain.t), `t ${got.t} vs ${plain.t}`).toBe(true);
          expect(got.point).toEqual(plain.point);
          const dn = norm(sub3(arr(got.normal), arr(plain.normal)));
          expect(dn).toBeLessThanOrEqual(8 * U);
          const cos = dot3(s.direction, arr(plain.normal)) / norm(s.direction);
          if (Math.abs(cos) > 16 * U) expect(got.frontFace).toBe(plain.frontFace);
          expect(judgeSphere(s, answerOf(got)).verdict.why).toBeNull();
        }),
        { seed: SEED, numRuns: RUNS },
      );
    });
  }
});

describe('a plane placed at the translation with power-of-two scales = the plain plane', () => {
  // M = T(P₀)·S(±2^e per axis), object plane through 0 with normal S·n: the object ray is
  // S⁻¹(O − P₀), S⁻¹D with the plain kernel's one rounding of P₀ − O, so n·(P₀ − O) and n·D are
  // the plain ones exactly (s_i·k_i = 1): bit-identical t and reason, parallel and in-plane too.
  it(`bit-identical t, point and reason; normal within 8u; matches the oracle (${RUNS} cases)`, () => {
    const exps = fc.tuple(
      ...I3.map(() => fc.tuple(fc.integer({ min: -20, max: 20 }), fc.constantFrom(-1, 1))),
    );
    fc.assert(
      fc.property(worldPlanes, exps, (p, es) => {
        const S = es.map(([e, sg]) => sg * 2 ** e) as unknown as V3;
        const m = mat4Compose(v3(p.point), v3([0, 0, 0]), v3(S));
        const n0 = I3.map((i) => p.normal[i]! * S[i]!) as unknown as V3;
        const got = intersectRayTransformedPlane(
          worldRay({ O: p.origin, D: p.direction }),
          { point: v3([0, 0, 0]), normal: v3(n0) },
          m,
          rangeOf(p),
        );
        const plain = intersectRayPlane(...planeArgs(p));
        expect(answerOf(got).reason).toBe(answerOf(plain).reason);
        expect(judgePlane(p, answerOf(got)).verdict.why).toBeNull();
        if (!got.hit || !plain.hit) return;
        expect(Object.is(got.t, plain.t), `t ${got.t} vs ${plain.t}`).toBe(true);
        expect(got.point).toEqual(plain.point);
        expect(norm(sub3(arr(got.normal), arr(plain.normal)))).toBeLessThanOrEqual(8 * U);
        // The plain frontFace is the sign of n·D, the transformed one that of D·N: the same
        // unless D·N̂ is within its rounding (3u·|D|) of 0.
        const cos = dot3(p.direction, arr(plain.normal)) / norm(p.direction);
        if (Math.abs(cos) > 16 * U) expect(got.frontFace).toBe(plain.frontFace);
      }),
      { seed: SEED, numRuns: RUNS },
    );
  });
});

describe('t is the same in object and world space (the direction is not renormalised)', () => {
  it(`world t = object-space t of the plain function on M⁻¹·ray, bit for bit (${RUNS} cases)`, () => {
    const arb = fc.record({ s: objectSpheres, p: objectPlanes, m: matrices });
    fc.assert(
      fc.property(arb, ({ s, p, m }) => {
        const inv = mat4Invert(m)!;
        const cs = placedSphere(s, m);
        const sphere = { center: v3(s.center), radius: s.radius };
        const world = intersectRayTransformedSphere(worldRay(cs), sphere, m, rangeOf(cs));
        const local = intersectRaySphere(rayToObject(inv, worldRay(cs)), sphere, rangeOf(cs));
        expect(answerOf(world).reason).toBe(answerOf(local).reason);
        if (world.hit && local.hit) expect(Object.is(world.t, local.t)).toBe(true);
        const cp = placedPlane(p, m);
        const plane = { point: v3(p.point), normal: v3(p.normal) };
        const wp = intersectRayTransformedPlane(worldRay(cp), plane, m, rangeOf(cp));
        const lp = intersectRayPlane(rayToObject(inv, worldRay(cp)), plane, rangeOf(cp));
        expect(answerOf(wp).reason).toBe(answerOf(lp).reason);
        if (wp.hit && lp.hit) expect(Object.is(wp.t, lp.t)).toBe(true);
      }),
      { seed: SEED, numRuns: RUNS },
    );
  });

  it(`scaling the world direction by 2^k scales t by exactly 2^-k (${RUNS} cases)`, () => {
    const arb = fc.record({ s: objectSpheres, m: matrices, k: fc.integer({ min: -30, max: 30 }) });
    fc.assert(
      fc.property(arb, ({ s, m, k }) => {
        const c = placedSphere(s, m);
        fc.pre(
          validWorld(c) &&
            c.tMin * 2 ** -k * 2 ** k === c.tMin &&
            c.tMax * 2 ** -k * 2 ** k === c.tMax,
        );
        const sphere = { center: v3(c.c0), radius: c.r0 };
        const a = intersectRayTransformedSphere(worldRay(c), sphere, m, rangeOf(c));
        const scaled = {
          ...c,
          D: scale3(c.D, 2 ** k),
          tMin: c.tMin * 2 ** -k,
          tMax: c.tMax * 2 ** -k,
        };
        const b = intersectRayTransformedSphere(worldRay(scaled), sphere, m, rangeOf(scaled));
        expect(answerOf(b).reason).toBe(answerOf(a).reason);
        if (a.hit && b.hit) {
          expect(b.t).toBe(a.t * 2 ** -k);
          expect(b.normal).toEqual(a.normal);
        }
      }),
      { seed: SEED, numRuns: RUNS },
    );
  });
});

// ---------------------------------------------------------------------------------------------
// Singular and malformed matrices, and bad inputs beside a good matrix

const INVALID = { hit: false, reason: 'invalid-input' };
const unitSphere = { center: v3([0, 0, 0]), radius: 1 };
const ground = { point: v3([0, 0, 0]), normal: v3([0, 1, 0]) };

/** A matrix that is singular, not affine, non-finite or not 16 numbers, and why. */
const badMatrices: fc.Arbitrary<[string, Mat4]> = fc.oneof(
  fc
    .record({
      T: translation,
      R: fc.tuple(angle, angle, angle),
      S: scales,
      zero: fc.subarray([0, 1, 2], { minLength: 1 }),
    })
    .map(({ T, R, S, zero }): [string, Mat4] => {
      const s = [...S];
      for (const i of zero) s[i] = 0;
      return [
        `zero scale on axes ${zero.join(',')}`,
        mat4Compose(v3(T), v3(R), v3(s as unknown as V3)),
      ];
    }),
  fc
    .record({
      m: matrices,
      slot: fc.integer({ min: 0, max: 15 }),
      bad: fc.constantFrom(NaN, Infinity, -Infinity),
    })
    .map(({ m, slot, bad }): [string, Mat4] => {
      const e = [...m];
      e[slot] = bad;
      return [`${bad} at element ${slot}`, e];
    }),
  fc
    .record({
      m: matrices,
      slot: fc.constantFrom(3, 7, 11, 15),
      x: uniform(-2, 2).filter((x) => x !== 0),
    })
    .map(({ m, slot, x }): [string, Mat4] => {
      const e = [...m];
      e[slot] = slot === 15 ? 1 + x : x;
      return [`last row changed at element ${slot} (projective)`, e];
    }),
  fc
    .record({ m: matrices, len: fc.constantFrom(0, 9, 12, 15, 17) })
    .map(({ m, len }): [string, Mat4] => [
      `${len} entries`,
      len <= 16 ? m.slice(0, len) : [...m, 0],
    ]),
);

describe('singular or malformed matrices give invalid-input, never a hit', () => {
  it(`for the sphere and the plane, with any ray and range (${RUNS} cases)`, () => {
    const arb = fc.record({ bad: badMatrices, s: objectSpheres, p: objectPlanes });
    fc.assert(
      fc.property(arb, ({ bad: [why, m], s, p }) => {
        expect(mat4Invert(m), why).toBeNull();
        const rs = sphereArgs(s);
        expect(intersectRayTransformedSphere(rs[0], rs[1], m, rs[2]), why).toEqual(INVALID);
        const rp = planeArgs(p);
        expect(intersectRayTransformedPlane(rp[0], rp[1], m, rp[2]), why).toEqual(INVALID);
      }),
      { seed: SEED, numRuns: RUNS },
    );
  });

  it(`a good matrix with a bad ray, sphere, plane or range (${RUNS} cases)`, () => {
    const badNumber = fc.constantFrom(NaN, Infinity, -Infinity);
    const arb = fc.record({
      m: matrices,
      slot: fc.integer({ min: 0, max: 5 }),
      bad: badNumber,
      what: fc.constantFrom(
        'ray',
        'zero direction',
        'radius',
        'centre',
        'normal',
        'point',
        'range',
      ),
      radius: fc.constantFrom(0, -1, -0, NaN, Infinity),
      range: fc.constantFrom({ tMin: NaN }, { tMax: NaN }, { tMin: 2, tMax: 1 }),
    });
    fc.assert(
      fc.property(arb, ({ m, slot, bad, what, radius, range }) => {
        const good: Ray = { origin: v3([0, 0, -10]), direction: v3([0, 0.01, 1]) };
        const e = [0, 0, -10, 0, 0.01, 1];
        e[slot] = bad;
        const ray: Ray =
          what === 'ray'
            ? { origin: v3([e[0]!, e[1]!, e[2]!]), direction: v3([e[3]!, e[4]!, e[5]!]) }
            : what === 'zero direction'
              ? { origin: good.origin, direction: v3([0, 0, 0]) }
              : good;
        const sphere =
          what === 'radius'
            ? { center: unitSphere.center, radius }
            : what === 'centre'
              ? { center: v3([bad, 0, 0]), radius: 1 }
              : unitSphere;
        const plane =
          what === 'normal'
            ? { point: ground.point, normal: slot < 3 ? v3([0, 0, 0]) : v3([0, bad, 0]) }
            : what === 'point'
              ? { point: v3([0, bad, 0]), normal: ground.normal }
              : ground;
        const r = what === 'range' ? range : undefined;
        if (what !== 'normal' && what !== 'point')
          expect(intersectRayTransformedSphere(ray, sphere, m, r), what).toEqual(INVALID);
        if (what !== 'radius' && what !== 'centre')
          expect(intersectRayTransformedPlane(ray, plane, m, r), what).toEqual(INVALID);
      }),
      { seed: SEED, numRuns: RUNS },
    );
  });

  it('the identity is not singular: a clean hit through it', () => {
    const r = intersectRayTransformedSphere(
      { origin: v3([0, 0, -5]), direction: v3([0, 0, 1]) },
      unitSphere,
      mat4Identity(),
    );
    expect(r).toMatchObject({ hit: true, t: 4 });
  });
});

afterAll(() => {
  const total = (rows: [string, FamilyStats][]) => rows.reduce((n, [, s]) => n + s.cases, 0);
  console.log(
    [
      `transform.property.test: seed ${SEED}; ${total(sphereStats)} judged sphere and ${total(planeStats)} plane cases`,
      '',
      formatTable(
        'transformed sphere: |Δt|·|d| in ulps of the object scene; bound: transform (header) + kernel',
        sphereStats,
      ),
      '',
      formatTable(
        'transformed plane: |Δt|·|d| in ulps of the object scene; bound: transform (header) + kernel',
        planeStats,
      ),
      '"banded": the classification differed from the oracle inside the tangent / near-parallel band or at a range edge.',
    ].join('\n'),
  );
});
