// Property tests: the library against the exact oracle over every hard family of the issue.
// The classification must equal the oracle's except inside the documented bands (grazing,
// near-parallel, range edge); a hit's position error along the ray |Δt|·|D| must stay within
// 64 ulps of the scene's scale, widened as 1/√ρ near grazing (vectors/README.md "Tolerances").
// The seed is printed; replay with RAYHIT_SEED=<seed>. Prints the worst error per family.
import fc from 'fast-check';
import { afterAll, describe, it } from 'vitest';
import { intersectRayPlane, intersectRaySphere } from '../src/index.js';
import {
  PLANE_FAMILIES,
  SEED,
  SPHERE_FAMILIES,
  inDomain,
  planeAnywhere,
  sphereAnywhere,
} from './support/families.js';
import {
  FamilyStats,
  answerOf,
  formatTable,
  judgePlane,
  judgeSphere,
  planeArgs,
  sphereArgs,
} from './support/judge.js';

console.log(`property.test: fast-check seed ${SEED} (replay with RAYHIT_SEED=${SEED})`);

const sphereStats: [string, FamilyStats][] = [];
const planeStats: [string, FamilyStats][] = [];

describe('intersectRaySphere agrees with the exact oracle', () => {
  for (const fam of SPHERE_FAMILIES) {
    const stats = new FamilyStats();
    sphereStats.push([fam.name, stats]);
    it(`${fam.name}: ${fam.runs} cases`, () => {
      fc.assert(
        fc.property(fam.arb, (input) => {
          const got = answerOf(intersectRaySphere(...sphereArgs(input)));
          const j = judgeSphere(input, got);
          const verdict = j.verdict;
          stats.add(verdict, j, input);
          if (verdict.why) throw new Error(`${verdict.why}\n  input: ${JSON.stringify(input)}`);
        }),
        { seed: SEED, numRuns: fam.runs },
      );
    });
  }
});

describe('intersectRayPlane agrees with the exact oracle', () => {
  for (const fam of PLANE_FAMILIES) {
    const stats = new FamilyStats();
    planeStats.push([fam.name, stats]);
    it(`${fam.name}: ${fam.runs} cases`, () => {
      fc.assert(
        fc.property(fam.arb, (input) => {
          const got = answerOf(intersectRayPlane(...planeArgs(input)));
          const j = judgePlane(input, got);
          const verdict = j.verdict;
          stats.add(verdict, j, input);
          if (verdict.why) throw new Error(`${verdict.why}\n  input: ${JSON.stringify(input)}`);
        }),
        { seed: SEED, numRuns: fam.runs },
      );
    });
  }
});

// Beyond [1e-150, 1e150] the contract is weaker: the right answer or invalid-input, and never
// a wrong hit. Any finite doubles, subnormals and 1e308 included.
describe('beyond the 1e±150 domain: correct or invalid-input, never a wrong hit', () => {
  const flat = (o: object): number[] => Object.values(o).flat() as number[];
  it('intersectRaySphere on any finite doubles: 5000 cases', () => {
    fc.assert(
      fc.property(sphereAnywhere, (input) => {
        const got = answerOf(intersectRaySphere(...sphereArgs(input)));
        if (got.reason === 'invalid-input' && !inDomain(flat(input))) return;
        const { verdict } = judgeSphere(input, got);
        if (verdict.why) throw new Error(`${verdict.why}\n  input: ${JSON.stringify(input)}`);
      }),
      { seed: SEED, numRuns: 5000 },
    );
  });
  it('intersectRayPlane on any finite doubles: 5000 cases', () => {
    fc.assert(
      fc.property(planeAnywhere, (input) => {
        const got = answerOf(intersectRayPlane(...planeArgs(input)));
        if (got.reason === 'invalid-input' && !inDomain(flat(input))) return;
        const { verdict } = judgePlane(input, got);
        if (verdict.why) throw new Error(`${verdict.why}\n  input: ${JSON.stringify(input)}`);
      }),
      { seed: SEED, numRuns: 5000 },
    );
  });
});

afterAll(() => {
  const total = (rows: [string, FamilyStats][]) => rows.reduce((n, [, s]) => n + s.cases, 0);
  console.log(
    [
      `property.test: seed ${SEED}; ${total(sphereStats)} sphere and ${total(planeStats)} plane cases`,
      formatTable(
        'ray–sphere (scale = |O − C| + r; bound = 64 ulps, widened as 1/√ρ near grazing)',
        sphereStats,
      ),
      '',
      formatTable(
        'ray–plane (scale = |O| + |P₀|; bound = 64 ulps, widened when n·D cancels)',
        planeStats,
      ),
      '"banded": the classification differed from the oracle inside a documented band (either answer is acceptable there).',
    ].join('\n'),
  );
});
