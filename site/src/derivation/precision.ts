import { SPHERE_VARIANTS, sphereVariant, type ReasonName, type SphereVariantName } from 'rayhit';
import type { PrecisionScene } from '../state/precision';

/** The exact oracle's module (vectors/oracle.ts), loaded lazily by the precision section. */
export type Oracle = typeof import('../../../vectors/oracle');

export type Verdict = 'correct' | 'wrong-t' | 'false-miss' | 'false-hit' | 'unknown';

export interface PrecisionRow {
  readonly variant: SphereVariantName;
  readonly precision: 'f64' | 'f32';
  readonly reason: ReasonName;
  /** The variant's t (NaN on a miss). */
  readonly t: number;
  /** The exact answer's t for the scene in this precision (NaN on a miss, null before load). */
  readonly exact: number | null;
  readonly exactReason: ReasonName | null;
  /** |t − exact| in ulps of the exact t in this precision (null when not both hits). */
  readonly ulps: number | null;
  readonly verdict: Verdict;
}

export const VARIANT_LABEL: Readonly<Record<SphereVariantName, string>> = {
  textbook: 'textbook b² − 4ac, min root',
  halfB: 'half-b',
  stable: 'stable roots',
  rtg: 'RTG discriminant (the library)',
};

/** Below this many ulps a hit counts as correct (a few roundings of the inputs and steps). */
export const CORRECT_ULPS = 64;

export function precisionTable(ps: PrecisionScene | null, oracle: Oracle | null): PrecisionRow[] {
  if (!ps) return [];
  const rows: PrecisionRow[] = [];
  for (const precision of ['f64', 'f32'] as const) {
    let exactT: number | null = null;
    let exactReason: ReasonName | null = null;
    if (oracle) {
      const v3 = (p: { x: number; y: number; z: number }) => [p.x, p.y, p.z] as const;
      const sol = oracle.solveSphere(
        {
          origin: v3(ps.ray.origin),
          direction: v3(ps.ray.direction),
          center: v3(ps.sphere.center),
          radius: ps.sphere.radius,
          tMin: ps.range.tMin,
          tMax: ps.range.tMax,
        },
        precision === 'f32' ? oracle.F32 : oracle.F64,
      );
      exactReason = sol.result.reason;
      exactT = sol.result.hit ? sol.result.t : NaN;
    }
    for (const variant of SPHERE_VARIANTS) {
      const r = sphereVariant(variant, precision, ps.ray, ps.sphere, ps.range);
      let ulps: number | null = null;
      let verdict: Verdict = 'unknown';
      if (oracle && exactReason !== null && exactT !== null) {
        const exactHit = exactReason === 'hit';
        if (r.hit && exactHit) {
          ulps =
            Math.abs(r.t - exactT) /
            oracle.ulp(exactT, precision === 'f32' ? oracle.F32 : oracle.F64);
          verdict = ulps <= CORRECT_ULPS ? 'correct' : 'wrong-t';
        } else if (!r.hit && exactHit) verdict = 'false-miss';
        else if (r.hit && !exactHit) verdict = 'false-hit';
        else verdict = 'correct';
      }
      rows.push({
        variant,
        precision,
        reason: r.reason,
        t: r.t,
        exact: exactT,
        exactReason,
        ulps,
        verdict,
      });
    }
  }
  return rows;
}
