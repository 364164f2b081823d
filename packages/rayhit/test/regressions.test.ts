// Every counterexample the property tests ever shrank to, kept as a named case (earcut.hpp's
// habit: a fixture is named after the bug it caught). Each is judged by the exact oracle with
// the same allowances as the property tests.
import { describe, expect, it } from 'vitest';
import { intersectRayPlane, intersectRaySphere, intersectRaySphereF32 } from '../src/index.js';
import { F32, F64, type PlaneInput, type SphereInput } from '../../../vectors/oracle.js';
import { inDomain } from './support/families.js';
import { answerOf, judgePlane, judgeSphere, planeArgs, sphereArgs } from './support/judge.js';

interface Regression<T> {
  /** what went wrong, and where it was found */
  readonly name: string;
  readonly input: T;
  /** the float32 path (intersectRaySphereF32) against the float32 oracle */
  readonly f32?: boolean;
}

const R = { tMin: 0, tMax: Infinity };
const flat = (o: object): number[] => Object.values(o).flat() as number[];

const PLANES: Regression<PlaneInput>[] = [
  {
    name: 'normal components 1e-150 and 1e117: n·(P0 − O) underflows after rescaling n, t = 0 instead of 1e-147 (magnitudes family)',
    input: {
      origin: [0, 0, 0],
      direction: [0, -0.0010000000000000002, 0],
      point: [0, -1e-150, 0],
      normal: [0, -1e-150, -1.0000000000000002e117],
      ...R,
    },
  },
  {
    name: 'normal components 1e-150 and 1e86: a hit reported for a plane behind the ray (magnitudes family)',
    input: {
      origin: [0, 0, 0],
      direction: [0, 0.0010000000000000002, 0],
      point: [0, -1e-150, 0],
      normal: [0, 1e-150, 1.0000000000000003e86],
      ...R,
    },
  },
  {
    name: 'normal and direction components 1e-150 and 1e61: parallel reported for a plane behind the ray (magnitudes family)',
    input: {
      origin: [0, 0, 0],
      direction: [1.0000000000000001e-150, 0, 1.0000000000000002e61],
      point: [0, 1.0000000000000001e-150, 0],
      normal: [1.0000000000000001e-150, -1.0000000000000002e61, 0],
      ...R,
    },
  },
  {
    name: 'normal components 1e141 and 1e-150: in-plane reported for a parallel ray off the plane (magnitudes family)',
    input: {
      origin: [0, 0, 0],
      direction: [0.0010000000000000002, 0, 0],
      point: [0, 0, 1e-150],
      normal: [0, -1.0000000000000002e141, -1e-150],
      ...R,
    },
  },
  {
    name: 'plane at t = 1e186 with |D| = 1e138: the bound must not overflow (oracle tolerance fix)',
    input: {
      origin: [-5.3906234898744695e39, 0, 0],
      direction: [0, 0, -1.0362960402517433e138],
      point: [0, 0, 0],
      normal: [-7.683602570171019e141, 0, 3.7129290648019664e-143],
      ...R,
    },
  },
  {
    name: 'scale 0 and t = 0: a zero bound with a zero error passes (judge fix)',
    input: {
      origin: [0, 0, 0],
      direction: [-0.0010000000000000002, 0, 0],
      point: [0, 0, 0],
      normal: [2.47e-321, 0.0010000000000000002, 0],
      ...R,
    },
  },
  {
    name: 'beyond the domain: subnormal n·D, in-plane reported for a ray through the plane (origin on it, t = 0)',
    input: {
      origin: [0, 0, 0],
      direction: [0, 5e-324, 0],
      point: [-2, 0, 0],
      normal: [0, 4503599627370496, 0],
      ...R,
    },
  },
  {
    name: 'beyond the domain: subnormal normal, in-plane reported for a parallel ray off the plane',
    input: {
      origin: [0, 0, 0],
      direction: [-1.0587911840678703e-22, 0, 0],
      point: [0, 5e-324, 0],
      normal: [0, 5e-324, 0],
      ...R,
    },
  },
  {
    name: 'beyond the domain: subnormal point offset, in-plane reported for a parallel ray off the plane',
    input: {
      origin: [0, 0, 0],
      direction: [0, -2, 0],
      point: [5e-324, 0, 0],
      normal: [-1.6069380442589906e60, 0, 0],
      ...R,
    },
  },
  {
    name: 'beyond the domain: subnormal direction and normal, in-plane reported for a parallel ray',
    input: {
      origin: [0, 0, 0],
      direction: [0, 0, 5e-324],
      point: [-5e-324, 0, 0],
      normal: [-5e-324, 1.0587911840678703e-22, 0],
      ...R,
    },
  },
  {
    name: 'beyond the domain: |D| = 4.5e-308 and a subnormal normal, in-plane reported for a parallel ray 2 off the plane (seed 2026)',
    input: {
      origin: [0, 0, -2],
      direction: [0, 0, 4.4501477170144023e-308],
      point: [0, -5e-324, 0],
      normal: [0, -5e-324, 0],
      ...R,
    },
  },
  {
    name: 'beyond the domain: subnormal n·D rounding to 0, t = 0 vs exact −1e-323 is within rounding',
    input: {
      origin: [0, 0, 0],
      direction: [0, 5e-324, 0],
      point: [-5e-324, 0, 0],
      normal: [5e-324, 0.5000000000000001, 0],
      ...R,
    },
  },
  {
    name: 'beyond the domain: n·D = 2.5e-324 is not a double, so t = 5 (not 10) is within rounding',
    input: {
      origin: [0, 0, 0],
      direction: [0.0010000000000000002, 0, 5e-324],
      point: [0, 0, 5e-323],
      normal: [0, 0, 0.5000000000000001],
      ...R,
    },
  },
];

const SPHERES: Regression<SphereInput>[] = [
  {
    name: 'beyond the domain: radius 2.4e-209 at 1.2e115 with |D| = 1e-193, a hit with a NaN normal',
    input: {
      origin: [0, 0, 0],
      direction: [0, 0, 1.0959046752471515e-193],
      center: [0, 0, 1.1864612375198093e115],
      radius: 2.433397204857805e-209,
      ...R,
    },
  },
  {
    name: 'beyond the domain: radius 1.4e-222 at 9.5e101, a hit with a NaN normal',
    input: {
      origin: [0, 9.484339929056461e101, 0],
      direction: [0, -5.363970335419366e-27, 0],
      center: [0, 0, 0],
      radius: 1.3832261657045166e-222,
      ...R,
    },
  },
  {
    name: 'beyond the domain: radius 5e-324 at 7.7e-149, a hit with a NaN normal',
    input: {
      origin: [7.723293823751652e-149, 0, 0],
      direction: [-4.323513809298334e-22, 0, 0],
      center: [0, 0, 0],
      radius: 5e-324,
      ...R,
    },
  },
  {
    name: 'beyond the domain: radius 5e-324 at 1.6e16, a hit with a NaN normal (so frontFace false)',
    input: {
      origin: [15969762846305454, 0, 0],
      direction: [-5.276397783548443e-10, 0, 0],
      center: [0, 0, 0],
      radius: 5e-324,
      ...R,
    },
  },
  {
    name: 'float32: unit-ish sphere 1.4e6 away (far family), a hit with a NaN normal',
    input: {
      origin: [-618765.2812500001, -1046731.1839762318, 1039673.6003496135],
      direction: [0.3863970631595066, 0.65407928076307, -0.6502903997893353],
      center: [-1000, -1000, 0],
      radius: 0.22993764632719796,
      ...R,
    },
    f32: true,
  },
  {
    name: 'float32: sphere 2.8e8 away (grazing family), a hit with a NaN normal',
    input: {
      origin: [35100567.19127895, 230674824.2519331, -159501912],
      direction: [-0.12418981902308518, -0.8161519418416125, 0.5643340293471396],
      center: [-100, -100, -100],
      radius: 2.341938939123238,
      ...R,
    },
    f32: true,
  },
  {
    name: 'float32: unit sphere 9.4e6 away (far family, seed 2026), a hit with a NaN normal',
    input: {
      origin: [5018424.556415312, 6114773.75000314, 6115773.75000314],
      direction: [-0.5019424556415312, -0.6115773750003141, -0.6115773750003141],
      center: [-1000, -1000, 0],
      radius: 1,
      ...R,
    },
    f32: true,
  },
  {
    name: 'float32: unit sphere 2.9e7 away (grazing family, seed 2026), a hit with a NaN normal',
    input: {
      origin: [-8410633.70921518, 8003120.849908325, 26372223],
      direction: [0.29188321530819195, -0.27774765486741254, -0.915237908326029],
      center: [-100, -100, -100],
      radius: 1,
      ...R,
    },
    f32: true,
  },
  {
    name: 'beyond the domain: radius 1e-115 at 6.7e208 with |D| = 4.6e-100, a hit with a NaN normal (seed 2026)',
    input: {
      origin: [0, 0, 0],
      direction: [0, 0, 4.572111864606412e-100],
      center: [0, 0, 6.660915134015466e208],
      radius: 1.01517673492626e-115,
      ...R,
    },
  },
  {
    name: '|D| at the edge of overflow (1.8e308): the bound must not divide by an infinite |D| (oracle fix)',
    input: {
      origin: [0, 0, 0],
      direction: [7.67438627882874e307, 1.625650195941415e308, 0],
      center: [0, 0, 0],
      radius: 4.0841104957232435e136,
      ...R,
    },
  },
];

describe('regressions: intersectRayPlane', () => {
  it.each(PLANES.map((r) => [r.name, r.input] as const))('%s', (_name, input) => {
    const got = answerOf(intersectRayPlane(...planeArgs(input)));
    if (got.reason === 'invalid-input' && !inDomain(flat(input))) return; // allowed out there
    const { verdict, solution } = judgePlane(input, got);
    expect(verdict.why, `oracle: ${JSON.stringify(solution.result)}`).toBeNull();
  });
});

describe('regressions: intersectRaySphere', () => {
  it.each(SPHERES.map((r) => [r.name, r] as const))('%s', (_name, { input, f32 }) => {
    const run = f32 ? intersectRaySphereF32 : intersectRaySphere;
    const got = answerOf(run(...sphereArgs(input)));
    if (got.reason === 'invalid-input' && !inDomain(flat(input))) return;
    const { verdict, solution } = judgeSphere(input, got, f32 ? F32 : F64);
    expect(verdict.why, `oracle: ${JSON.stringify(solution.result)}`).toBeNull();
  });
});
