// Runs every shared vector through the library: the float64 public API against `expected`,
// the float32 paths against `expected32`. Also: the JSON conforms to vectors/schema.json, the
// line form carries the same cases, and the checked-in files equal a fresh generation.
import { readFileSync } from 'node:fs';
import { afterAll, describe, expect, it } from 'vitest';
import {
  intersectRayPlane,
  intersectRayPlaneF32,
  intersectRaySphere,
  intersectRaySphereF32,
  sphereVariant,
} from '../src/index.js';
import { generate, JSON_PATH, TXT_PATH, firstDifference } from '../../../vectors/generate.js';
import { validate } from '../../../vectors/schema-check.js';
import {
  SCHEMA_JSON,
  caseRange,
  casePlane,
  caseRay,
  caseSphere,
  judge,
  loadVectors,
  observe,
  type Observed,
  type VectorCase,
} from './support/vectors.js';

const file = loadVectors();
const spheres = file.cases.filter((c) => c.primitive === 'sphere');
const planes = file.cases.filter((c) => c.primitive === 'plane');

type Runner = (c: VectorCase) => Observed;

const runners: { name: string; precision: 'f64' | 'f32'; cases: VectorCase[]; run: Runner }[] = [
  {
    name: 'intersectRaySphere',
    precision: 'f64',
    cases: spheres,
    run: (c) => observe(intersectRaySphere(caseRay(c), caseSphere(c), caseRange(c))),
  },
  {
    name: 'intersectRayPlane',
    precision: 'f64',
    cases: planes,
    run: (c) => observe(intersectRayPlane(caseRay(c), casePlane(c), caseRange(c))),
  },
  {
    name: 'intersectRaySphereF32',
    precision: 'f32',
    cases: spheres,
    run: (c) => observe(intersectRaySphereF32(caseRay(c), caseSphere(c), caseRange(c))),
  },
  {
    name: 'intersectRayPlaneF32',
    precision: 'f32',
    cases: planes,
    run: (c) => observe(intersectRayPlaneF32(caseRay(c), casePlane(c), caseRange(c))),
  },
  {
    name: "sphereVariant('rtg', 'f32')",
    precision: 'f32',
    cases: spheres,
    run: (c) => {
      const v = sphereVariant('rtg', 'f32', caseRay(c), caseSphere(c), caseRange(c));
      return v.hit ? { reason: 'hit', t: v.t } : { reason: v.reason };
    },
  },
  {
    name: "sphereVariant('rtg', 'f64')",
    precision: 'f64',
    cases: spheres,
    run: (c) => {
      const v = sphereVariant('rtg', 'f64', caseRay(c), caseSphere(c), caseRange(c));
      return v.hit ? { reason: 'hit', t: v.t } : { reason: v.reason };
    },
  },
];

// Counted as the cases run, printed once for `npm test` (the page's Code section shows it).
const tally = { passed: 0, failed: 0 };

describe('shared vectors', () => {
  afterAll(() => console.log(`vectors: ${tally.passed} passed, ${tally.failed} failed`));

  it('has a case for every primitive and about 150–400 in all', () => {
    expect(spheres.length).toBeGreaterThan(50);
    expect(planes.length).toBeGreaterThan(50);
    expect(file.cases.length).toBeGreaterThanOrEqual(150);
    expect(file.cases.length).toBeLessThanOrEqual(400);
  });

  for (const r of runners) {
    describe(`${r.name} vs ${r.precision === 'f64' ? 'expected' : 'expected32'}`, () => {
      it.each(r.cases.map((c) => [c.id, c] as const))('%s', (_id, c) => {
        const got = r.run(c);
        const why = judge(c, got, r.precision);
        tally[why === null ? 'passed' : 'failed']++;
        expect(why, `${c.id}: ${c.comment}`).toBeNull();
      });
    });
  }
});

describe('vector files', () => {
  it('conform to vectors/schema.json', () => {
    const schema = JSON.parse(readFileSync(SCHEMA_JSON, 'utf8')) as Record<string, unknown>;
    expect(validate(file, schema)).toEqual([]);
  });

  it('the schema check rejects a malformed case', () => {
    const schema = JSON.parse(readFileSync(SCHEMA_JSON, 'utf8')) as Record<string, unknown>;
    const broken = structuredClone(file) as unknown as { cases: Record<string, unknown>[] };
    delete broken.cases[0]!.tolerance;
    (broken.cases[1]!.expected as Record<string, unknown>).reason = 'maybe';
    const errors = validate(broken, schema);
    expect(errors.some((e) => e.includes('/cases/0') && e.includes('tolerance'))).toBe(true);
    expect(errors.some((e) => e.startsWith('/cases/1/expected'))).toBe(true);
  });

  it('ids are unique and the line form has the same cases in the same order', () => {
    const ids = file.cases.map((c) => c.id);
    expect(new Set(ids).size).toBe(ids.length);
    const lines = readFileSync(TXT_PATH, 'utf8')
      .split('\n')
      .filter((l) => l !== '' && !l.startsWith('#'));
    expect(lines.map((l) => l.split(' ')[0])).toEqual(ids);
    for (const [i, l] of lines.entries()) {
      const c = file.cases[i]!;
      const f = l.split(' ');
      const e64 = f.indexOf('E64');
      expect(e64, c.id).toBe(c.primitive === 'sphere' ? 14 : 16);
      expect(f[e64 + 1], c.id).toBe(c.expected.reason);
      expect(f[f.indexOf('E32') + 1], c.id).toBe(c.expected32.reason);
    }
  });

  it('equal a fresh generation (drift check: run `npm run vectors` after changing the oracle)', () => {
    const g = generate();
    expect(firstDifference(readFileSync(JSON_PATH, 'utf8'), g.json)).toBeNull();
    expect(firstDifference(readFileSync(TXT_PATH, 'utf8'), g.txt)).toBeNull();
  });
});
