// Property tests: the library against the exact oracle over every hard family of the issue.
// The classification must equal the oracle's except inside the documented bands (grazing,
// near-parallel, range edge); a hit's position error along the ray |Δt|·|D| must stay within
// 64 ulps of the scene's scale, widened as 1/√ρ near grazing (vectors/README.md "Tolerances").
// The seed is printed; replay with RAYHIT_SEED=<seed>. Prints the worst error per family.
import fc from 'fast-check';
import { afterAll, describe, it } from 'vitest';
import {
  intersectRayPlane,
  intersectRayPlaneF32,
  intersectRaySphere,
  intersectRaySphereF32,
} from '../src/index.js';
import { F32, float32Safe, solvePlane, solveSphere } from '../../../vectors/oracle.js';
import {
  PLANE_FAMILIES,
  SEED,
  SPHERE_FAMILIES,
  arbitraries as A,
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
const sphere32Stats: [string, FamilyStats][] = [];
const plane32Stats: [string, FamilyStats][] = [];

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

// The float32 paths against the oracle on the float32-rounded scene (what a GPU sees), with
// float32 tolerances; scenes a plain float32 kernel cannot hold (float32Safe) are skipped.
const flat = (o: object): number[] => Object.values(o).flat() as number[];
const F32_SPHERES = [
  { name: 'random', arb: A.sphereRandom },
  { name: 'far (d/r 1e2…1e8)', arb: A.sphereFar },
  { name: 'origin inside', arb: A.sphereInside },
  { name: 'grazing', arb: A.sphereGrazing },
  { name: 'unnormalised |D|', arb: A.sphereUnnormalized },
  { name: 'tMin/tMax edges', arb: A.sphereEdges },
];
const F32_PLANES = [
  { name: 'random', arb: A.planeRandom },
  { name: 'near-parallel', arb: A.planeNearParallel },
  { name: 'parallel / on-plane exact', arb: A.planeExactDegenerate },
  { name: 'unnormalised |D|', arb: A.planeUnnormalized },
];

describe('intersectRaySphereF32 agrees with the float32 oracle', () => {
  for (const fam of F32_SPHERES) {
    const stats = new FamilyStats();
    sphere32Stats.push([fam.name, stats]);
    it(`${fam.name}: 5000 cases`, () => {
      const arb = fam.arb.filter((s) => float32Safe(flat(s), solveSphere(s, F32, 't')));
      fc.assert(
        fc.property(arb, (input) => {
          const got = answerOf(intersectRaySphereF32(...sphereArgs(input)));
          const j = judgeSphere(input, got, F32);
          stats.add(j.verdict, j, input);
          if (j.verdict.why) throw new Error(`${j.verdict.why}\n  input: ${JSON.stringify(input)}`);
        }),
        { seed: SEED, numRuns: 5000 },
      );
    });
  }
});

describe('intersectRayPlaneF32 agrees with the float32 oracle', () => {
  for (const fam of F32_PLANES) {
    const stats = new FamilyStats();
    plane32Stats.push([fam.name, stats]);
    it(`${fam.name}: 5000 cases`, () => {
      const arb = fam.arb.filter((p) => float32Safe(flat(p), solvePlane(p, F32, 't')));
      fc.assert(
        fc.property(arb, (input) => {
          const got = answerOf(intersectRayPlaneF32(...planeArgs(input)));
          const j = judgePlane(input, got, F32);
          stats.add(j.verdict, j, input);
          if (j.verdict.why) throw new Error(`${j.verdict.why}\n  input: ${JSON.stringify(input)}`);
        }),
        { seed: SEED, numRuns: 5000 },
      );
    });
  }
});

// Beyond [1e-150, 1e150] the contract is weaker: the right answer or invalid-input, and never
// a wrong hit. Any finite doubles, subnormals and 1e308 included.
describe('beyond the 1e±150 domain: correct or invalid-input, never a wrong hit', () => {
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
  const tables: [string, [string, FamilyStats][]][] = [
    [
      'ray–sphere: |Δt|·|D| in ulps of |O − C| + r; bound 64 ulps, widened as 1/√ρ near grazing',
      sphereStats,
    ],
    [
      'ray–plane: |Δt|·|D| in ulps of |O| + |P₀| + distance to the hit; bound 64 ulps, widened as n·D cancels',
      planeStats,
    ],
    ['float32 ray–sphere (intersectRaySphereF32), in float32 ulps', sphere32Stats],
    ['float32 ray–plane (intersectRayPlaneF32), in float32 ulps', plane32Stats],
  ];
  const shown = tables.filter(([, rows]) => total(rows) > 0); // a -t filter may skip some
  console.log(
    [
      `property.test: seed ${SEED}; ${total(sphereStats)} sphere and ${total(planeStats)} plane cases (float64), ${total(sphere32Stats)} and ${total(plane32Stats)} (float32)`,
      ...shown.flatMap(([title, rows]) => ['', formatTable(title, rows)]),
      '"banded": the classification differed from the oracle inside a documented band (either answer is acceptable there).',
    ].join('\n'),
  );
});
