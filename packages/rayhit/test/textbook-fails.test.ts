// The properties have teeth: the textbook formula (b² − 4ac, (−b ± √Δ)/2a, min of the roots)
// fails them where the issue says it does, while the library's RTG kernel passes the very same
// cases. Each failure rate is measured against the exact oracle and must exceed a stated floor.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { sphereVariant, type SphereVariantName } from '../src/index.js';
import { F32, F64, type Format, type SphereInput, type V3 } from '../../../vectors/oracle.js';
import { SEED, uniform } from './support/families.js';
import { judgeSphere, sphereArgs, type Answer } from './support/judge.js';

console.log(`textbook-fails.test: fast-check seed ${SEED} (replay with RAYHIT_SEED=${SEED})`);

const N = 4000;

const unit = fc
  .tuple(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1))
  .filter(([x, y, z]) => x * x + y * y + z * z > 0.01)
  .map(([x, y, z]): V3 => {
    const l = Math.sqrt(x * x + y * y + z * z);
    return [x / l, y / l, z / l];
  });

/** A unit sphere `ratio` radii away, the line h = f radii from the centre, f ≤ 0.9 (ρ ≥ 0.19). */
const clearHitAt = (ratio: number) =>
  fc
    .record({
      w: unit,
      s: unit,
      f: uniform(0, 0.9),
      c: fc.tuple(uniform(-ratio, ratio), uniform(-ratio, ratio), uniform(-ratio, ratio)),
    })
    .filter(({ w, s }) => Math.abs(w[0] * s[0] + w[1] * s[1] + w[2] * s[2]) < 0.99)
    .map(({ w, s, f, c }): SphereInput => {
      // p: the part of s perpendicular to w, normalised.
      const k = w[0] * s[0] + w[1] * s[1] + w[2] * s[2];
      const p0: V3 = [s[0] - k * w[0], s[1] - k * w[1], s[2] - k * w[2]];
      const pl = Math.hypot(...p0);
      const p: V3 = [p0[0] / pl, p0[1] / pl, p0[2] / pl];
      const origin: V3 = [0, 1, 2].map((i) => c[i]! - ratio * w[i]! + f * p[i]!) as unknown as V3;
      return { origin, direction: w, center: c, radius: 1, tMin: 0, tMax: Infinity };
    });

const inside = fc
  .record({ c: unit, u: unit, k: uniform(0, 0.95), d: unit })
  .map(({ c, u, k, d }): SphereInput => ({
    origin: [c[0] * 10 + u[0] * 2 * k, c[1] * 10 + u[1] * 2 * k, c[2] * 10 + u[2] * 2 * k],
    direction: d,
    center: [c[0] * 10, c[1] * 10, c[2] * 10],
    radius: 2,
    tMin: 0,
    tMax: Infinity,
  }));

/** Fractions of scenes where a variant is wrong by the property tests' judge, and where it misses. */
function failureRate(scenes: SphereInput[], variant: SphereVariantName, fmt: Format) {
  const precision = fmt === F32 ? 'f32' : 'f64';
  let bad = 0;
  let missed = 0;
  for (const s of scenes) {
    const v = sphereVariant(variant, precision, ...sphereArgs(s));
    const got: Answer = v.hit ? { reason: 'hit', t: v.t } : { reason: v.reason };
    if (judgeSphere(s, got, fmt).verdict.why !== null) bad++;
    if (!v.hit) missed++;
  }
  return { wrong: bad / scenes.length, missed: missed / scenes.length };
}

const pct = (x: number, w: number): string => `${(100 * x).toFixed(1)}%`.padStart(w);
const rows: string[] = [];
function measure(name: string, scenes: SphereInput[], fmt: Format) {
  const textbook = failureRate(scenes, 'textbook', fmt);
  const rtg = failureRate(scenes, 'rtg', fmt);
  rows.push(
    `| ${name.padEnd(34)} | ${fmt.name} | ${pct(textbook.wrong, 14)} | ${pct(textbook.missed, 15)} | ${pct(rtg.wrong, 9)} |`,
  );
  return { textbook: textbook.wrong, textbookMissed: textbook.missed, rtg: rtg.wrong };
}

describe('the textbook formula fails the properties the library passes', () => {
  it('unit sphere 1e8 radii away, clear hits (ρ ≥ 0.19), float64: textbook wrong > 50% and misses > 5%, RTG 0%', () => {
    const scenes = fc.sample(clearHitAt(1e8), { seed: SEED, numRuns: N });
    const r = measure('far: 1e8 radii, clear hits', scenes, F64);
    expect(r.textbook).toBeGreaterThan(0.5);
    expect(r.textbookMissed).toBeGreaterThan(0.05);
    expect(r.rtg).toBe(0);
  });

  it('unit sphere 4096 radii away, clear hits, float32: textbook wrong > 50%, RTG < 1%', () => {
    const scenes = fc.sample(clearHitAt(4096), { seed: SEED, numRuns: N });
    const r = measure('far: 4096 radii, clear hits', scenes, F32);
    expect(r.textbook).toBeGreaterThan(0.5);
    expect(r.rtg).toBeLessThan(0.01);
  });

  it('origin inside, float64: min(t0, t1) is behind the ray, textbook fails > 99%, RTG 0%', () => {
    const scenes = fc.sample(inside, { seed: SEED, numRuns: N });
    const r = measure('origin inside (min of the roots)', scenes, F64);
    expect(r.textbook).toBeGreaterThan(0.99);
    expect(r.rtg).toBe(0);
  });

  it('prints the failure-rate table', () => {
    expect(rows.length).toBe(3);
    console.log(
      [
        `textbook-fails.test: ${N} scenes per row, judged by the exact oracle (seed ${SEED})`,
        '"wrong": misclassified, or t outside the bound; "missed": a clear hit reported as a miss',
        `| ${'family'.padEnd(34)} | fmt | textbook wrong | textbook missed | RTG wrong |`,
        `|${'-'.repeat(36)}|-----|${'-'.repeat(15)}:|${'-'.repeat(16)}:|${'-'.repeat(10)}:|`,
        ...rows,
      ].join('\n'),
    );
  });
});
