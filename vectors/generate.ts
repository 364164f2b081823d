/**
 * Writes vectors/rayhit-vectors.json and vectors/rayhit-vectors.txt from the exact oracle.
 *
 *   npm run vectors              regenerate the files
 *   npm run vectors -- --check   regenerate in memory; exit 1 if the checked-in files differ
 *
 * Deterministic: fixed seeds, and only IEEE-exact operations (+ − × ÷ √) build the inputs, so
 * every platform produces the same bytes.
 */
import { readFileSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import {
  F32,
  F64,
  REASONS,
  analyzePlane,
  analyzeSphere,
  solvePlane,
  solveSphere,
  float32Safe,
  type Analysis,
  type PlaneInput,
  type PlaneSolution,
  type Reason,
  type Result,
  type SphereInput,
  type SphereSolution,
  type V3,
} from './oracle.js';

// ---------------------------------------------------------------------------------------------
// Deterministic helpers

/** mulberry32: a small, well-mixed 32-bit PRNG; integer ops only, so it is portable. */
export function prng(seed: number): () => number {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const buf = new DataView(new ArrayBuffer(8));

/** The next double above x (x finite). */
export function nextUp(x: number): number {
  if (x === 0) return Number.MIN_VALUE;
  buf.setFloat64(0, x);
  const bits = buf.getBigUint64(0);
  buf.setBigUint64(0, x > 0 ? bits + 1n : bits - 1n);
  return buf.getFloat64(0);
}

export function nextDown(x: number): number {
  return -nextUp(-x);
}

const sub3 = (a: V3, b: V3): V3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const add3 = (a: V3, b: V3): V3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const scale3 = (a: V3, s: number): V3 => [a[0] * s, a[1] * s, a[2] * s];
const dot3 = (a: V3, b: V3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross3 = (a: V3, b: V3): V3 => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
const unit3 = (a: V3): V3 => scale3(a, 1 / Math.sqrt(dot3(a, a)));

/** A random unit vector (rejection sampling in the cube: sqrt and division only). */
function randomUnit(rand: () => number): V3 {
  for (;;) {
    const v: V3 = [2 * rand() - 1, 2 * rand() - 1, 2 * rand() - 1];
    const n = dot3(v, v);
    if (n > 0.01 && n <= 1) return unit3(v);
  }
}

/** A unit vector perpendicular to w. */
function perpendicular(w: V3, rand: () => number): V3 {
  for (;;) {
    const p = cross3(w, randomUnit(rand));
    if (dot3(p, p) > 0.01) return unit3(p);
  }
}

/** 10^k from its decimal text, which parses correctly rounded (Math.pow is not exact). */
const pow10 = (k: number): number => Number(`1e${k}`);

/** Integer-valued test scenes for the textbook float32 failure (deterministic, like the rest). */
function textbookF32Disc(O: V3, D: V3, C: V3, r: number): number {
  const f = Math.fround;
  const L: V3 = [f(O[0] - C[0]), f(O[1] - C[1]), f(O[2] - C[2])];
  const a = f(f(f(D[0] * D[0]) + f(D[1] * D[1])) + f(D[2] * D[2]));
  const b = f(2 * f(f(f(D[0] * L[0]) + f(D[1] * L[1])) + f(D[2] * L[2])));
  const c = f(f(f(f(L[0] * L[0]) + f(L[1] * L[1])) + f(L[2] * L[2])) - f(r * r));
  return f(f(b * b) - f(4 * f(a * c)));
}

function textbookF64Disc(O: V3, D: V3, C: V3, r: number): number {
  const L = sub3(O, C);
  const a = dot3(D, D);
  const b = 2 * dot3(D, L);
  const c = dot3(L, L) - r * r;
  return b * b - 4 * a * c;
}

// ---------------------------------------------------------------------------------------------
// Case construction

type Flag =
  | 'either-acceptable'
  | 'either-acceptable-32'
  | 'any-acceptable'
  | 'any-acceptable-32'
  | 'front-face-either'
  | 'front-face-either-32'
  | 'f32-unsafe'
  | 'grazing'
  | 'tangent'
  | 'inside'
  | 'on-surface'
  | 'near-parallel'
  | 'far'
  | 'extreme-magnitude'
  | 'unnormalized'
  | 'range-edge'
  | 'point-overflow'
  | 't-overflow'
  | 'invalid'
  | 'regression';

const FLAG_ORDER: readonly Flag[] = [
  'either-acceptable',
  'either-acceptable-32',
  'any-acceptable',
  'any-acceptable-32',
  'front-face-either',
  'front-face-either-32',
  'f32-unsafe',
  'grazing',
  'tangent',
  'inside',
  'on-surface',
  'near-parallel',
  'far',
  'extreme-magnitude',
  'unnormalized',
  'range-edge',
  'point-overflow',
  't-overflow',
  'invalid',
  'regression',
];

type Json = null | boolean | number | string | Json[] | { [k: string]: Json };

interface Spec {
  readonly id: string;
  readonly comment: string;
  readonly flags?: readonly Flag[];
  /** the float64 reason the case was built to show; the generator fails if the oracle disagrees */
  readonly want?: Reason;
}

/** Finite numbers as JSON numbers, the rest as the strings "NaN", "Infinity", "-Infinity". */
const num = (x: number): number | string => (Number.isFinite(x) ? (x === 0 ? 0 : x) : String(x));
const vec = (v: V3): (number | string)[] => v.map(num);

function resultJson(r: Result, intermediate?: Record<string, number | undefined>): Json {
  const out: { [k: string]: Json } = { hit: r.hit, reason: r.reason };
  if (r.hit) {
    out.t = num(r.t);
    out.point = vec(r.point);
    out.normal = vec(r.normal);
    out.frontFace = r.frontFace;
  }
  if (intermediate) {
    const im: { [k: string]: Json } = {};
    for (const [k, v] of Object.entries(intermediate)) if (v !== undefined) im[k] = num(v);
    out.intermediate = im;
  }
  return out;
}

const ZERO_TOL = { t: 0, point: 0, normal: 0 };

interface Built {
  readonly json: { [k: string]: Json };
  readonly line: string;
}

const tolJson = (a: Analysis | null): Json => {
  const t = a ? a.tolerance : ZERO_TOL;
  return { t: t.t, point: t.point, normal: t.normal };
};

function expectationBlocks(
  sol64: SphereSolution | PlaneSolution,
  sol32: SphereSolution | PlaneSolution,
  an64: Analysis | null,
  an32: Analysis | null,
  kind: 'sphere' | 'plane',
  flags: Set<Flag>,
  inputs: readonly number[],
): { [k: string]: Json } {
  const out: { [k: string]: Json } = {};
  out.expected = resultJson(
    sol64.result,
    sol64.intermediate as unknown as Record<string, number | undefined>,
  );
  if (an64?.alternative) {
    out.alternative = resultJson(an64.alternative);
    flags.add('either-acceptable');
  }
  if (an64?.frontFaceEither) flags.add('front-face-either');
  if (an64?.anyAcceptable) flags.add('any-acceptable');
  out.tolerance = tolJson(an64);
  out.expected32 = resultJson(
    sol32.result,
    sol32.intermediate as unknown as Record<string, number | undefined>,
  );
  let alt32 = an32?.alternative;
  if (!float32Safe(inputs, sol32)) {
    // Products leave float32's normal range: a float32 kernel may answer invalid-input.
    flags.add('f32-unsafe');
    if (sol32.result.reason !== 'invalid-input') alt32 = { hit: false, reason: 'invalid-input' };
  }
  if (alt32) {
    out.alternative32 = resultJson(alt32);
    flags.add('either-acceptable-32');
  }
  if (an32?.frontFaceEither) flags.add('front-face-either-32');
  if (an32?.anyAcceptable) flags.add('any-acceptable-32');
  if (sol32.overflowHit || an32?.pointEdge) flags.add('point-overflow');
  if (tLost(sol32) || an32?.tEdge) flags.add('t-overflow');
  for (const [an, sol] of [
    [an64, sol64],
    [an32, sol32],
  ] as const) {
    // One alternative per expectation: an overflow edge must not hide behind another allowance.
    const edgeAlt = sol.result.hit ? 'invalid-input' : 'hit';
    if (an?.pointEdge && an.alternative?.reason !== edgeAlt) {
      throw new Error('generate: a case at the point-overflow edge has another alternative');
    }
    // The sphere's edge trades a finite t for behind / beyond, the plane's for parallel.
    const finiteT = sol.result.hit || 'overflowHit' in sol;
    const tAlt =
      kind === 'sphere'
        ? finiteT
          ? ['behind', 'beyond']
          : ['hit', 'invalid-input']
        : sol.result.reason === 'parallel'
          ? ['hit', 'behind', 'beyond', 'invalid-input']
          : ['parallel'];
    if (an?.tEdge && !an.anyAcceptable && !tAlt.includes(an.alternative?.reason ?? '')) {
      throw new Error(
        `generate: a case at the t-overflow edge has another alternative: ${JSON.stringify(an.alternative)} for ${JSON.stringify(sol.result)}`,
      );
    }
  }
  out.tolerance32 = tolJson(an32);
  return out;
}

const lineNum = (x: number): string => String(x === 0 ? 0 : x);

function lineResult(r: Result | undefined): string {
  if (!r) return 'none -';
  if (!r.hit) return `${r.reason} -`;
  return [r.reason, r.t, ...r.point, ...r.normal]
    .map((v) => (typeof v === 'number' ? lineNum(v) : v))
    .concat(r.frontFace ? '1' : '0')
    .join(' ');
}

function lineTol(a: Analysis | null): string {
  const t = a ? a.tolerance : ZERO_TOL;
  return [t.t, t.point, t.normal].map(lineNum).join(' ');
}

function finishFlags(
  flags: Set<Flag>,
  sol: SphereSolution | PlaneSolution,
  an: Analysis | null,
): Flag[] {
  if (!sol.valid) flags.add('invalid');
  if (an?.rangeEdge) flags.add('range-edge');
  if (sol.overflowHit || an?.pointEdge) flags.add('point-overflow');
  if (tLost(sol) || an?.tEdge) flags.add('t-overflow');
  return FLAG_ORDER.filter((f) => flags.has(f));
}

/** A sphere miss because the root the range picked rounds to ±∞ (behind or beyond). */
const tLost = (sol: SphereSolution | PlaneSolution): boolean =>
  'chosen' in sol && sol.chosen !== undefined && !sol.result.hit && !sol.overflowHit;

function checkWant(spec: Spec, r: Result): void {
  if (spec.want && spec.want !== r.reason) {
    throw new Error(
      `generate: ${spec.id} was built to show "${spec.want}" but the oracle says "${r.reason}"`,
    );
  }
}

function sphereCase(
  spec: Spec,
  origin: V3,
  direction: V3,
  center: V3,
  radius: number,
  tMin = 0,
  tMax = Infinity,
): Built {
  const input: SphereInput = { origin, direction, center, radius, tMin, tMax };
  const s64 = solveSphere(input, F64);
  const s32 = solveSphere(input, F32);
  checkWant(spec, s64.result);
  const a64 = analyzeSphere(s64);
  const a32 = analyzeSphere(s32);
  const flags = new Set<Flag>(spec.flags ?? []);
  if (s64.valid) {
    const x = s64.exact!;
    if (x.disc.m === 0n) flags.add('tangent');
    if (x.c.m < 0n) flags.add('inside');
    if (x.c.m === 0n) flags.add('on-surface');
    if (a64?.band || (x.disc.m !== 0n && Math.abs(s64.rho!) < 1e-6)) flags.add('grazing');
  }
  const blocks = expectationBlocks(s64, s32, a64, a32, 'sphere', flags, [
    ...origin,
    ...direction,
    ...center,
    radius,
  ]);
  const json: { [k: string]: Json } = {
    id: spec.id,
    primitive: 'sphere',
    comment: spec.comment,
    flags: finishFlags(flags, s64, a64),
    input: {
      ray: { origin: vec(origin), direction: vec(direction) },
      sphere: { center: vec(center), radius: num(radius) },
      range: { tMin: num(tMin), tMax: num(tMax) },
    },
    ...blocks,
  };
  if (s64.valid) json.metrics = { scale: s64.scale!, rho: s64.rho!, dirLength: s64.dirLength! };
  const line = [
    spec.id,
    'sphere',
    ...[...origin, ...direction, ...center, radius, tMin, tMax].map(lineNum),
    'E64',
    lineResult(s64.result),
    lineTol(a64),
    flags.has('either-acceptable') ? '1' : '0',
    'E32',
    lineResult(s32.result),
    lineTol(a32),
    flags.has('either-acceptable-32') ? '1' : '0',
    'A64',
    lineResult(a64?.alternative),
    'A32',
    lineResult(blocks.alternative32 ? alt32Of(blocks) : undefined),
    'FF',
    flags.has('front-face-either') ? '1' : '0',
    flags.has('front-face-either-32') ? '1' : '0',
    'ANY',
    flags.has('any-acceptable') ? '1' : '0',
    flags.has('any-acceptable-32') ? '1' : '0',
  ].join(' ');
  return { json, line };
}

/** Recover the alternative32 result from its JSON (it may be the f32-domain invalid-input). */
function alt32Of(blocks: { [k: string]: Json }): Result {
  const j = blocks.alternative32 as { [k: string]: Json };
  if (!j.hit) return { hit: false, reason: j.reason as Exclude<Reason, 'hit'> };
  const v = (a: Json): V3 => (a as number[]).map(Number) as unknown as V3;
  return {
    hit: true,
    reason: 'hit',
    t: Number(j.t),
    point: v(j.point!),
    normal: v(j.normal!),
    frontFace: j.frontFace as boolean,
  };
}

function planeCase(
  spec: Spec,
  origin: V3,
  direction: V3,
  point: V3,
  normal: V3,
  tMin = 0,
  tMax = Infinity,
): Built {
  const input: PlaneInput = { origin, direction, point, normal, tMin, tMax };
  const s64 = solvePlane(input, F64);
  const s32 = solvePlane(input, F32);
  checkWant(spec, s64.result);
  const a64 = analyzePlane(s64);
  const a32 = analyzePlane(s32);
  const flags = new Set<Flag>(spec.flags ?? []);
  if (s64.valid) {
    const x = s64.exact!;
    if (x.numer.m === 0n) flags.add('on-surface');
    if (x.denom.m !== 0n && s64.kappa! < 1e-4) flags.add('near-parallel');
  }
  const blocks = expectationBlocks(s64, s32, a64, a32, 'plane', flags, [
    ...origin,
    ...direction,
    ...point,
    ...normal,
  ]);
  const json: { [k: string]: Json } = {
    id: spec.id,
    primitive: 'plane',
    comment: spec.comment,
    flags: finishFlags(flags, s64, a64),
    input: {
      ray: { origin: vec(origin), direction: vec(direction) },
      plane: { point: vec(point), normal: vec(normal) },
      range: { tMin: num(tMin), tMax: num(tMax) },
    },
    ...blocks,
  };
  if (s64.valid) json.metrics = { scale: s64.scale!, kappa: s64.kappa!, dirLength: s64.dirLength! };
  const line = [
    spec.id,
    'plane',
    ...[...origin, ...direction, ...point, ...normal, tMin, tMax].map(lineNum),
    'E64',
    lineResult(s64.result),
    lineTol(a64),
    flags.has('either-acceptable') ? '1' : '0',
    'E32',
    lineResult(s32.result),
    lineTol(a32),
    flags.has('either-acceptable-32') ? '1' : '0',
    'A64',
    lineResult(a64?.alternative),
    'A32',
    lineResult(blocks.alternative32 ? alt32Of(blocks) : undefined),
    'FF',
    flags.has('front-face-either') ? '1' : '0',
    flags.has('front-face-either-32') ? '1' : '0',
    'ANY',
    flags.has('any-acceptable') ? '1' : '0',
    flags.has('any-acceptable-32') ? '1' : '0',
  ].join(' ');
  return { json, line };
}

// ---------------------------------------------------------------------------------------------
// The cases

function sphereCases(): Built[] {
  const out: Built[] = [];
  const S = (spec: Spec, o: V3, d: V3, c: V3, r: number, tMin?: number, tMax?: number): void => {
    out.push(sphereCase(spec, o, d, c, r, tMin, tMax));
  };
  const Z: V3 = [0, 0, 0];
  const Zp: V3 = [0, 0, 1];

  // --- the case table
  S(
    {
      id: 'sphere/hit-ahead',
      comment: 'both roots ahead: hit at the nearer (t = 4), frontFace true',
      want: 'hit',
    },
    [0, 0, -5],
    Zp,
    Z,
    1,
  );
  S(
    {
      id: 'sphere/hit-ahead-oblique',
      comment: 'both roots ahead, oblique unnormalised ray, centre off the axes',
      want: 'hit',
    },
    [1.25, -0.5, 2],
    [0.75, 0.5, -1.5],
    [4.5, 2, -4.25],
    1.5,
  );
  S(
    {
      id: 'sphere/hit-nearer-root',
      comment: 'both roots ahead, |D| = 2: t0 = 3.5 in units of |D|',
      want: 'hit',
    },
    [0, 0, -10],
    [0, 0, 2],
    Z,
    3,
  );
  S(
    {
      id: 'sphere/no-real-roots',
      comment: 'discriminant < 0: the line passes 3 from the centre of a unit sphere',
      want: 'no-real-roots',
    },
    [0, 3, -5],
    Zp,
    Z,
    1,
  );
  S(
    {
      id: 'sphere/no-real-roots-oblique',
      comment: 'discriminant < 0, oblique ray pointing away and missing',
      want: 'no-real-roots',
    },
    [3, -2, 1],
    [0.5, 1, 0.25],
    [-1, -1, -1],
    0.75,
  );
  S(
    {
      id: 'sphere/tangent',
      comment:
        'exactly tangent (discriminant exactly 0), every step exact: hit at the double root t = 5',
      want: 'hit',
    },
    [1, 0, -5],
    Zp,
    Z,
    1,
  );
  S(
    {
      id: 'sphere/tangent-inexact',
      comment:
        "exactly tangent (b'^2 = ac exactly) but b'/a = -10/3 is not a double: rounding may decide either way",
      want: 'hit',
    },
    [-13, -26, -60],
    [6, 9, 18],
    [1, 2, 3],
    7,
  );
  S(
    {
      id: 'sphere/origin-inside-center',
      comment:
        'origin at the centre: t0 = -2 < tMin <= t1 = 2, hit at the exit t1, frontFace false',
      want: 'hit',
    },
    Z,
    Zp,
    Z,
    2,
  );
  S(
    {
      id: 'sphere/origin-inside-offset',
      comment: 'origin inside, off-centre, oblique ray: hit at the exit root t1',
      want: 'hit',
    },
    [0.5, -0.25, 0.125],
    [1, 1, 1],
    [0.25, 0.5, -0.5],
    2,
  );
  S(
    { id: 'sphere/behind', comment: 'both roots before tMin = 0 (t = -6, -4)', want: 'behind' },
    [0, 0, 5],
    Zp,
    Z,
    1,
  );
  S(
    {
      id: 'sphere/behind-oblique',
      comment: 'both roots negative, oblique ray moving away',
      want: 'behind',
    },
    [2, 2, 2],
    [1, 0.5, 0.25],
    [0.5, 0.75, 1],
    1,
  );
  S(
    {
      id: 'sphere/beyond-tmax',
      comment: 'roots 4 and 6 exist, tMax = 3: none in range, some >= tMin',
      want: 'beyond',
    },
    [0, 0, -5],
    Zp,
    Z,
    1,
    0,
    3,
  );
  S(
    {
      id: 'sphere/beyond-inside',
      comment: 'origin inside, exit root 2 > tMax = 1',
      want: 'beyond',
    },
    Z,
    Zp,
    Z,
    2,
    0,
    1,
  );
  S(
    {
      id: 'sphere/beyond-between-roots',
      comment: 'range [4.5, 5.5] lies strictly between the roots 4 and 6',
      want: 'beyond',
    },
    [0, 0, -5],
    Zp,
    Z,
    1,
    4.5,
    5.5,
  );
  S(
    {
      id: 'sphere/on-surface-entering-tmin0',
      comment:
        'origin exactly on the surface moving in, tMin = 0: t = 0 is the hit, frontFace true',
      want: 'hit',
    },
    [0, 0, -1],
    Zp,
    Z,
    1,
  );
  S(
    {
      id: 'sphere/on-surface-entering-tmin-positive',
      comment: 'origin on the surface moving in, tMin = 1e-9: the far root t = 2',
      want: 'hit',
    },
    [0, 0, -1],
    Zp,
    Z,
    1,
    1e-9,
  );
  S(
    {
      id: 'sphere/on-surface-leaving-tmin0',
      comment:
        'origin on the surface moving out, tMin = 0: roots -2 and 0, the hit is t = 0, frontFace false',
      want: 'hit',
    },
    [0, 0, 1],
    Zp,
    Z,
    1,
  );
  S(
    {
      id: 'sphere/on-surface-leaving-tmin-positive',
      comment: 'origin on the surface moving out, tMin = 1e-9: both roots behind',
      want: 'behind',
    },
    [0, 0, 1],
    Zp,
    Z,
    1,
    1e-9,
  );
  // Pythagorean quadruples put the origin exactly on the surface with non-axis numbers.
  const quads: [V3, number][] = [
    [[2, 3, 6], 7],
    [[1, 4, 8], 9],
    [[-4, 4, -7], 9],
    [[2, -6, 9], 11],
  ];
  quads.forEach(([l, r], i) => {
    const c: V3 = [0.5, -1.25, 3];
    const o = add3(c, l);
    const d: V3 = [-l[0] + 0.5, -l[1] - 0.25, -l[2] + 1]; // roughly inward
    S(
      {
        id: `sphere/on-surface-quad-${i + 1}-tmin0`,
        comment: `origin exactly on the surface (|L| = ${r} = r), moving inward, tMin = 0: hit at t = 0`,
      },
      o,
      d,
      c,
      r,
    );
    S(
      {
        id: `sphere/on-surface-quad-${i + 1}-tmin-positive`,
        comment: `origin exactly on the surface (|L| = ${r} = r), moving inward, tMin = 1e-6: the far root`,
      },
      o,
      d,
      c,
      r,
      1e-6,
    );
  });

  // --- tMin / tMax edges: roots exactly 4 and 6, every step exact, so the closed range decides
  const eo: V3 = [0, 0, -5];
  S(
    {
      id: 'sphere/range-tmin-at-t0',
      comment: 'tMin = t0 = 4 exactly: closed interval, hit at 4',
      flags: ['range-edge'],
      want: 'hit',
    },
    eo,
    Zp,
    Z,
    1,
    4,
  );
  S(
    {
      id: 'sphere/range-tmax-at-t0',
      comment: 'tMax = t0 = 4 exactly: closed interval, hit at 4',
      flags: ['range-edge'],
      want: 'hit',
    },
    eo,
    Zp,
    Z,
    1,
    0,
    4,
  );
  S(
    {
      id: 'sphere/range-point-at-t0',
      comment: 'tMin = tMax = t0 = 4: a one-point range that holds the root',
      flags: ['range-edge'],
      want: 'hit',
    },
    eo,
    Zp,
    Z,
    1,
    4,
    4,
  );
  S(
    {
      id: 'sphere/range-tmin-just-past-t0',
      comment: 'tMin = nextUp(4): t0 is out, the exit t1 = 6 is the hit',
      flags: ['range-edge'],
      want: 'hit',
    },
    eo,
    Zp,
    Z,
    1,
    nextUp(4),
  );
  S(
    {
      id: 'sphere/range-tmax-just-before-t0',
      comment: 'tMax = nextDown(4): no root in range',
      flags: ['range-edge'],
      want: 'beyond',
    },
    eo,
    Zp,
    Z,
    1,
    0,
    nextDown(4),
  );
  S(
    {
      id: 'sphere/range-tmin-at-t1',
      comment: 'tMin = t1 = 6 exactly: hit at 6, frontFace false',
      flags: ['range-edge'],
      want: 'hit',
    },
    eo,
    Zp,
    Z,
    1,
    6,
  );
  S(
    {
      id: 'sphere/range-tmin-just-past-t1',
      comment: 'tMin = nextUp(6): both roots behind',
      flags: ['range-edge'],
      want: 'behind',
    },
    eo,
    Zp,
    Z,
    1,
    nextUp(6),
  );
  S(
    {
      id: 'sphere/range-tmax-at-t1',
      comment: 'tMin = 4.5, tMax = t1 = 6 exactly: hit at 6',
      flags: ['range-edge'],
      want: 'hit',
    },
    eo,
    Zp,
    Z,
    1,
    4.5,
    6,
  );
  S(
    {
      id: 'sphere/range-tmin-minus-infinity',
      comment: 'tMin = -Infinity is a valid bound: the smallest root t0 = -6 is the hit',
      want: 'hit',
    },
    [0, 0, 5],
    Zp,
    Z,
    1,
    -Infinity,
  );
  S(
    {
      id: 'sphere/range-infinite-point',
      comment: 'tMin = tMax = +Infinity: valid but empty of finite roots',
      want: 'behind',
    },
    eo,
    Zp,
    Z,
    1,
    Infinity,
    Infinity,
  );
  S(
    {
      id: 'sphere/range-minus-infinite-point',
      comment: 'tMin = tMax = -Infinity: valid, every root is past tMax',
      want: 'beyond',
    },
    eo,
    Zp,
    Z,
    1,
    -Infinity,
    -Infinity,
  );
  {
    // A root that is not a double: tMin set to its rounding may put it on either side.
    const o: V3 = [0.1, 0.2, -5.3];
    const d: V3 = [0.01, 0.02, 1.1];
    const c: V3 = [0.3, 0.1, 0.7];
    const t0 = solveSphere({
      origin: o,
      direction: d,
      center: c,
      radius: 0.9,
      tMin: 0,
      tMax: Infinity,
    }).intermediate!.t0!;
    S(
      {
        id: 'sphere/range-tmin-at-rounded-root',
        comment:
          'tMin = round(t0), t0 irrational: which side of tMin the computed t0 falls is rounding',
        flags: ['range-edge'],
      },
      o,
      d,
      c,
      0.9,
      t0,
    );
    S(
      {
        id: 'sphere/range-tmax-at-rounded-root',
        comment: 'tMax = round(t0), t0 irrational: hit at t0 or beyond, within rounding',
        flags: ['range-edge'],
      },
      o,
      d,
      c,
      0.9,
      0,
      t0,
    );
  }

  // --- invalid inputs
  const base = { o: [0, 0, -5] as V3, d: Zp, c: Z, r: 1 };
  const bad = [NaN, Infinity, -Infinity];
  const badName = (x: number): string => (Number.isNaN(x) ? 'nan' : x > 0 ? 'inf' : 'minus-inf');
  const fields: ['origin' | 'direction' | 'center', number][] = [
    ['origin', 0],
    ['direction', 1],
    ['center', 2],
  ];
  for (const [field, k] of fields) {
    for (const x of bad) {
      const v = (w: V3): V3 => w.map((c, i) => (i === k ? x : c)) as unknown as V3;
      const o = field === 'origin' ? v(base.o) : base.o;
      const d = field === 'direction' ? v(base.d) : base.d;
      const c = field === 'center' ? v(base.c) : base.c;
      S(
        {
          id: `sphere/invalid-${field}-${'xyz'[k]}-${badName(x)}`,
          comment: `${field}.${'xyz'[k]} = ${x}`,
          want: 'invalid-input',
        },
        o,
        d,
        c,
        base.r,
      );
    }
  }
  for (const [name, r] of [
    ['zero', 0],
    ['negative', -1],
    ['nan', NaN],
    ['inf', Infinity],
    ['minus-inf', -Infinity],
  ] as const) {
    S(
      {
        id: `sphere/invalid-radius-${name}`,
        comment: `radius = ${r}: radius must be finite and > 0`,
        want: 'invalid-input',
      },
      base.o,
      base.d,
      base.c,
      r,
    );
  }
  S(
    {
      id: 'sphere/invalid-direction-zero',
      comment: 'direction = (0, 0, 0)',
      want: 'invalid-input',
    },
    base.o,
    Z,
    base.c,
    1,
  );
  S(
    {
      id: 'sphere/invalid-tmin-greater-than-tmax',
      comment: 'tMin = 2 > tMax = 1',
      want: 'invalid-input',
    },
    base.o,
    base.d,
    base.c,
    1,
    2,
    1,
  );
  S(
    { id: 'sphere/invalid-tmin-nan', comment: 'tMin = NaN', want: 'invalid-input' },
    base.o,
    base.d,
    base.c,
    1,
    NaN,
  );
  S(
    { id: 'sphere/invalid-tmax-nan', comment: 'tMax = NaN', want: 'invalid-input' },
    base.o,
    base.d,
    base.c,
    1,
    0,
    NaN,
  );
  S(
    {
      id: 'sphere/invalid-tmin-inf-tmax-finite',
      comment: 'tMin = +Infinity > tMax = 10',
      want: 'invalid-input',
    },
    base.o,
    base.d,
    base.c,
    1,
    Infinity,
    10,
  );

  // --- small sphere far away: distance/radius 1e2 … 1e8, through the centre, half-way, and missing
  {
    const rand = prng(0x5eed_0001);
    for (let k = 2; k <= 8; k++) {
      const dist = pow10(k);
      const w = randomUnit(rand);
      const p = perpendicular(w, rand);
      const c: V3 = [0.375 * dist, -0.625 * dist, 0.25 * dist];
      for (const [tag, h, want] of [
        ['centre', 0, 'hit'],
        ['half', 0.5, 'hit'],
        ['miss', 1.5, 'no-real-roots'],
      ] as const) {
        const o = add3(sub3(c, scale3(w, dist)), scale3(p, h));
        S(
          {
            id: `sphere/far-1e${k}-${tag}`,
            comment: `unit sphere 1e${k} radii away, line ${h} radii from the centre`,
            flags: ['far'],
            want,
          },
          o,
          w,
          c,
          1,
        );
      }
    }
    // The same ratios with a tiny sphere near the origin.
    for (const k of [4, 8]) {
      const r = pow10(-k);
      const w = randomUnit(rand);
      const p = perpendicular(w, rand);
      const c: V3 = [0.5, 0.25, -0.75];
      const o = add3(sub3(c, w), scale3(p, 0.5 * r));
      S(
        {
          id: `sphere/far-tiny-radius-1e-${k}`,
          comment: `sphere of radius 1e-${k} at distance 1, line half a radius from the centre`,
          flags: ['far'],
          want: 'hit',
        },
        o,
        w,
        c,
        r,
      );
    }
  }

  // --- grazing: the line passes h = r·(1 ± δ) from the centre
  {
    const rand = prng(0x5eed_0002);
    for (const k of [1, 4, 8]) {
      const dist = pow10(k);
      const w = randomUnit(rand);
      const p = perpendicular(w, rand);
      const c: V3 = [-0.5 * dist, 0.125 * dist, 0.75 * dist];
      // Far away a tiny offset can round away: keep only cases whose inputs differ after rounding.
      const origins = new Set<string>();
      for (const [tag, f] of [
        ['inside-1e-4', 1 - 1e-4],
        ['inside-1e-8', 1 - 1e-8],
        ['inside-1e-12', 1 - 1e-12],
        ['outside-1e-12', 1 + 1e-12],
        ['outside-1e-8', 1 + 1e-8],
        ['outside-1e-4', 1 + 1e-4],
      ] as const) {
        const o = add3(sub3(c, scale3(w, dist)), scale3(p, f));
        if (origins.has(o.join())) continue;
        origins.add(o.join());
        const rho = solveSphere({
          origin: o,
          direction: w,
          center: c,
          radius: 1,
          tMin: 0,
          tMax: Infinity,
        }).rho!;
        S(
          {
            id: `sphere/grazing-1e${k}-${tag}`,
            comment: `unit sphere 1e${k} away, line built ${f} radii from the centre; after rounding the inputs the exact rho = (r^2 - h^2)/r^2 = ${rho.toPrecision(6)}`,
            flags: ['grazing'],
          },
          o,
          w,
          c,
          1,
        );
      }
    }
  }

  // --- unnormalised directions: |D| = 1e-9 … 1e9 (t scales as 1/|D|)
  for (const k of [-9, -6, -3, 3, 6, 9]) {
    const s = pow10(k);
    S(
      {
        id: `sphere/unnormalized-1e${k}-ahead`,
        comment: `|D| ~ 1e${k}: oblique hit, t in units of |D|`,
        flags: ['unnormalized'],
        want: 'hit',
      },
      [1.25, -0.5, 2],
      scale3([0.75, 0.5, -1.5], s),
      [4.5, 2, -4.25],
      1.5,
    );
    S(
      {
        id: `sphere/unnormalized-1e${k}-inside`,
        comment: `|D| ~ 1e${k}: origin inside, exit root`,
        flags: ['unnormalized'],
        want: 'hit',
      },
      [0.5, -0.25, 0.125],
      scale3([1, 1, 1], s),
      [0.25, 0.5, -0.5],
      2,
    );
  }

  // --- magnitudes 1e-150 … 1e150
  for (const k of [-150, -100, -50, 50, 100, 150]) {
    const s = pow10(k);
    const sc = (v: V3): V3 => scale3(v, s);
    const fl: Flag[] = ['extreme-magnitude'];
    S(
      {
        id: `sphere/magnitude-1e${k}-hit`,
        comment: `scene (positions and radius) scaled by 1e${k}, unit-ish direction: hit`,
        flags: fl,
        want: 'hit',
      },
      sc([1.25, -0.5, 2]),
      [0.75, 0.5, -1.5],
      sc([4.5, 2, -4.25]),
      1.5 * s,
    );
    S(
      {
        id: `sphere/magnitude-1e${k}-miss`,
        comment: `scene scaled by 1e${k}: no real roots`,
        flags: fl,
        want: 'no-real-roots',
      },
      sc([3, -2, 1]),
      [0.5, 1, 0.25],
      sc([-1, -1, -1]),
      0.75 * s,
    );
    S(
      {
        id: `sphere/magnitude-1e${k}-inside`,
        comment: `scene scaled by 1e${k}: origin inside`,
        flags: fl,
        want: 'hit',
      },
      sc([0.5, -0.25, 0.125]),
      [1, 1, 1],
      sc([0.25, 0.5, -0.5]),
      2 * s,
    );
  }
  for (const k of [-150, 150]) {
    const s = pow10(k);
    S(
      {
        id: `sphere/magnitude-direction-1e${k}`,
        comment: `unit-size scene, |D| ~ 1e${k}: t ~ 1e${-k}`,
        flags: ['extreme-magnitude', 'unnormalized'],
        want: 'hit',
      },
      [1.25, -0.5, 2],
      scale3([0.75, 0.5, -1.5], s),
      [4.5, 2, -4.25],
      1.5,
    );
    S(
      {
        id: `sphere/magnitude-all-1e${k}`,
        comment: `positions, radius and direction all scaled by 1e${k}`,
        flags: ['extreme-magnitude'],
        want: 'hit',
      },
      scale3([1.25, -0.5, 2], s),
      scale3([0.75, 0.5, -1.5], s),
      scale3([4.5, 2, -4.25], s),
      1.5 * s,
    );
  }
  S(
    {
      id: 'sphere/magnitude-mixed-far-1e150-d-1e-150',
      comment: 'positions ~1e150, |D| ~ 1e-150: t ~ 1e300',
      flags: ['extreme-magnitude', 'unnormalized'],
      want: 'hit',
    },
    scale3([1.25, -0.5, 2], 1e150),
    scale3([0.75, 0.5, -1.5], 1e-150),
    scale3([4.5, 2, -4.25], 1e150),
    1.5e150,
  );

  // --- the hit's point at the top of the float range (issue 2): O + t·D must be finite, and a
  // point that rounds to finite is finite. Every step below is exact after the implementations'
  // power-of-two rescaling, so the only rounding is the last addition, as in the oracle.
  const MAX = Number.MAX_VALUE;
  const F32_MAX = (2 - 2 ** -23) * 2 ** 127;
  const X: V3 = [1, 0, 0];
  S(
    {
      id: 'sphere/point-overflow-just-finite',
      comment:
        'origin at the centre (1.8e308, 0, 0), r = 2^969: the exit point MAX + 2^969 (a quarter ulp above MAX) rounds to MAX, a hit',
      flags: ['extreme-magnitude'],
      want: 'hit',
    },
    [MAX, 0, 0],
    X,
    [MAX, 0, 0],
    2 ** 969,
  );
  S(
    {
      id: 'sphere/point-overflow-just-past',
      comment:
        'the same with r = 2^970: the exit point MAX + 2^970 is halfway to 2^1024 and rounds to infinity: invalid-input, never a hit at infinity',
      flags: ['extreme-magnitude'],
      want: 'invalid-input',
    },
    [MAX, 0, 0],
    X,
    [MAX, 0, 0],
    2 ** 970,
  );
  S(
    {
      id: 'sphere/point-overflow-range-picks-far-root',
      comment:
        'tMin past the entry: the range picks the exit t1 = 3.5·2^1022, whose point 4.5·2^1022 overflows: invalid-input (the entry is not used instead)',
      flags: ['extreme-magnitude'],
      want: 'invalid-input',
    },
    [2 ** 1022, 0, 0],
    X,
    [3 * 2 ** 1022, 0, 0],
    1.5 * 2 ** 1022,
    2 ** 1022,
  );
  S(
    {
      id: 'sphere/point-overflow-near-root-finite',
      comment:
        'the same sphere from tMin = 0: the entry t0 = 2^1021 at x = 1.5·2^1022 is finite, a hit (the far side past the range does not matter)',
      flags: ['extreme-magnitude'],
      want: 'hit',
    },
    [2 ** 1022, 0, 0],
    X,
    [3 * 2 ** 1022, 0, 0],
    1.5 * 2 ** 1022,
  );
  S(
    {
      id: 'sphere/point-overflow-f32-just-finite',
      comment:
        'origin at the centre (3.4e38, 0, 0), r = 2^102: in float32 the exit point F32_MAX + 2^102 rounds to F32_MAX, a hit (float64: an ordinary hit)',
      flags: ['extreme-magnitude'],
      want: 'hit',
    },
    [F32_MAX, 0, 0],
    X,
    [F32_MAX, 0, 0],
    2 ** 102,
  );
  S(
    {
      id: 'sphere/point-overflow-f32-just-past',
      comment:
        'r = 2^103: in float32 the exit point is halfway to 2^128 and rounds to infinity, invalid-input; float64 holds it, a hit',
      flags: ['extreme-magnitude'],
      want: 'hit',
    },
    [F32_MAX, 0, 0],
    X,
    [F32_MAX, 0, 0],
    2 ** 103,
  );

  // --- a root whose t itself overflows (issue 2): the one the range picks and rounds to −∞ lies
  // before every finite t, so behind (as +∞ is beyond); never the other root, which is not the
  // smallest in range. A tiny |D| = 2^-1020 (2^-124 in float32) makes t = distance·2^1020.
  const DX = 2 ** -1020;
  S(
    {
      id: 'sphere/t-overflow-entry-behind',
      comment:
        'tMin = -Infinity, origin inside near the far wall, |D| = 2^-1020: the entry t0 = -(32 - 2^-7)·2^1020 rounds to -Infinity, behind; the exit t1 = 2^1013 is not the smallest root in range, so no hit',
      flags: ['extreme-magnitude', 'unnormalized'],
      want: 'behind',
    },
    [16 - 2 ** -7, 0, 0],
    [DX, 0, 0],
    [0, 0, 0],
    16,
    -Infinity,
  );
  S(
    {
      id: 'sphere/t-overflow-entry-tmin-finite',
      comment:
        'the same scene with tMin = -MAX: the exact entry lies before tMin, so the exit t1 = 2^1013 is the hit (at x = 16)',
      flags: ['extreme-magnitude', 'unnormalized'],
      want: 'hit',
    },
    [16 - 2 ** -7, 0, 0],
    [DX, 0, 0],
    [0, 0, 0],
    16,
    -MAX,
  );
  S(
    {
      id: 'sphere/t-overflow-entry-oblique',
      comment:
        'an oblique ray, |D| ~ 2^-1020, tMin = -Infinity: the entry t0 ~ -1.4·2^1024 overflows (behind), the exit is finite',
      flags: ['extreme-magnitude', 'unnormalized'],
      want: 'behind',
    },
    [8.5, 5.25, -3],
    [0.75 * DX, 0.5 * DX, -0.25 * DX],
    [-1.5, 0.5, 2],
    12.5,
    -Infinity,
  );
  S(
    {
      id: 'sphere/t-overflow-both-behind',
      comment:
        'tMin = -Infinity, sphere far behind: both roots ~ -2^1025 round to -Infinity, behind',
      flags: ['extreme-magnitude', 'unnormalized'],
      want: 'behind',
    },
    [40, 0, 0],
    [DX, 0, 0],
    [0, 0, 0],
    8,
    -Infinity,
  );
  S(
    {
      id: 'sphere/t-overflow-both-beyond',
      comment: 'sphere far ahead: the entry t0 = 24·2^1020 rounds to +Infinity, beyond',
      flags: ['extreme-magnitude', 'unnormalized'],
      want: 'beyond',
    },
    [-32, 0, 0],
    [DX, 0, 0],
    [0, 0, 0],
    8,
  );
  S(
    {
      id: 'sphere/t-overflow-entry-at-max',
      comment:
        'tMin = -Infinity: the exact entry t0 = -MAX is a double, a hit at -MAX (point x = -8); the computed root is inexact and within its tolerance of the overflow, so behind is also accepted',
      flags: ['extreme-magnitude', 'unnormalized'],
      want: 'hit',
    },
    [8 - 2 ** -49, 0, 0],
    [DX, 0, 0],
    [0, 0, 0],
    8,
    -Infinity,
  );
  S(
    {
      id: 'sphere/t-overflow-entry-halfway',
      comment:
        'tMin = -Infinity: the exact entry t0 = -(2^1024 - 2^970) is halfway past MAX and rounds to -Infinity, behind; within rounding of the edge, so the hit at -MAX is also accepted',
      flags: ['extreme-magnitude', 'unnormalized'],
      want: 'behind',
    },
    [8 - 2 ** -50, 0, 0],
    [DX, 0, 0],
    [0, 0, 0],
    8,
    -Infinity,
  );
  S(
    {
      id: 'sphere/t-overflow-f32-entry-behind',
      comment:
        'float32: |D| = 2^-124, tMin = -Infinity: the entry t0 = -(32 - 2^-7)·2^124 overflows float32 (behind; no hit at the exit); float64 holds it, a hit at t0',
      flags: ['extreme-magnitude', 'unnormalized'],
      want: 'hit',
    },
    [16 - 2 ** -7, 0, 0],
    [2 ** -124, 0, 0],
    [0, 0, 0],
    16,
    -Infinity,
  );

  S(
    {
      id: 'sphere/t-overflow-f32-scalings-both-extreme',
      comment:
        'float32: |L| = 2^64 beside |D| = 2^-70, origin 2^40 inside the wall: the exit t1 = 2^110 is a finite hit although 2^64·2^70 overflows float32 (scale in steps); the entry -(2^65 - 2^40)·2^70 is before tMin = 0',
      flags: ['extreme-magnitude', 'unnormalized'],
      want: 'hit',
    },
    [2 ** 64 - 2 ** 40, 0, 0],
    [2 ** -70, 0, 0],
    [0, 0, 0],
    2 ** 64,
  );

  // --- regressions: the defects the usual formulas have
  S(
    {
      id: 'sphere/regression-min-root-inside',
      comment: 'min(t0, t1) returns t0 = -3, behind the ray; the hit is the exit t1 = 5',
      flags: ['regression'],
      want: 'hit',
    },
    [0, 0, -1],
    Zp,
    Z,
    4,
  );
  {
    // A far small sphere the textbook b^2 - 4ac (float64) reports as a miss.
    const rand = prng(0x5eed_0003);
    let found = 0;
    for (let i = 0; i < 400 && found < 2; i++) {
      const w = randomUnit(rand);
      const p = perpendicular(w, rand);
      const c: V3 = [1e8 * 0.6, -1e8 * 0.3, 1e8 * 0.7];
      const o = add3(sub3(c, scale3(w, 1e8)), scale3(p, 0.9 + 0.09 * rand()));
      const exact = solveSphere({
        origin: o,
        direction: w,
        center: c,
        radius: 1,
        tMin: 0,
        tMax: Infinity,
      });
      if (exact.result.hit && textbookF64Disc(o, w, c, 1) < 0 && Math.abs(exact.rho!) > 1e-3) {
        found++;
        S(
          {
            id: `sphere/regression-textbook-far-1e8-${found}`,
            comment:
              'unit sphere 1e8 away, clearly hit (rho > 1e-3); the textbook b^2 - 4ac in float64 is negative',
            flags: ['regression', 'far'],
            want: 'hit',
          },
          o,
          w,
          c,
          1,
        );
      }
    }
    if (found < 2) throw new Error('generate: no textbook far-sphere failure found');
  }
  {
    // 4096 radii away in float32: the textbook discriminant is garbage there.
    const rand = prng(0x5eed_0004);
    let found = 0;
    for (let i = 0; i < 400 && found < 2; i++) {
      const w = randomUnit(rand).map(Math.fround) as unknown as V3;
      const p = perpendicular(w, rand);
      const c: V3 = [1024, -2048, 512];
      const o = add3(sub3(c, scale3(w, 4096)), scale3(p, 0.5)).map(Math.fround) as unknown as V3;
      const exact = solveSphere(
        { origin: o, direction: w, center: c, radius: 1, tMin: 0, tMax: Infinity },
        F32,
      );
      if (exact.result.hit && !(textbookF32Disc(o, w, c, 1) > 0)) {
        found++;
        S(
          {
            id: `sphere/regression-float32-4096-radii-${found}`,
            comment:
              'unit sphere 4096 radii away, line half a radius from the centre: the float32 textbook discriminant is <= 0',
            flags: ['regression', 'far'],
            want: 'hit',
          },
          o,
          w,
          c,
          1,
        );
      }
    }
    if (found < 2) throw new Error('generate: no textbook float32 failure found');
  }
  // Found by the float32 property tests: far spheres where a float32 kernel returned a hit with
  // a NaN normal (the normal of a hit must be a unit vector, even when the point is rounding).
  S(
    {
      id: 'sphere/regression-float32-far-nan-normal-1',
      comment:
        'unit sphere 9.4e6 away: in float32 a hit (or a miss) is acceptable, a NaN normal is not',
      flags: ['regression', 'far'],
      want: 'hit',
    },
    [5018424.556415312, 6114773.75000314, 6115773.75000314],
    [-0.5019424556415312, -0.6115773750003141, -0.6115773750003141],
    [-1000, -1000, 0],
    1,
  );
  S(
    {
      id: 'sphere/regression-float32-far-nan-normal-2',
      comment: 'unit sphere 2.9e7 away, grazing in float32: a NaN normal is never acceptable',
      flags: ['regression', 'far'],
    },
    [-8410633.70921518, 8003120.849908325, 26372223],
    [0.29188321530819195, -0.27774765486741254, -0.915237908326029],
    [-100, -100, -100],
    1,
  );
  S(
    {
      id: 'sphere/regression-fixed-tmin-0.001',
      comment:
        'a 1e-4-sized scene: the hit at t = 4e-4 is below the fixed tMin = 0.001 many renderers use',
      flags: ['regression'],
      want: 'hit',
    },
    [0, 0, -5e-4],
    Zp,
    Z,
    1e-4,
  );
  return out;
}

function planeCases(): Built[] {
  const out: Built[] = [];
  const P = (spec: Spec, o: V3, d: V3, p: V3, n: V3, tMin?: number, tMax?: number): void => {
    out.push(planeCase(spec, o, d, p, n, tMin, tMax));
  };
  const Z: V3 = [0, 0, 0];
  const Zp: V3 = [0, 0, 1];
  const P5: V3 = [0, 0, 5];

  // --- the case table
  P(
    {
      id: 'plane/hit-ahead',
      comment: 'ray along +z, plane z = 5 with normal +z: t = 5, frontFace false (D·n > 0)',
      want: 'hit',
    },
    Z,
    Zp,
    P5,
    Zp,
  );
  P(
    {
      id: 'plane/hit-ahead-front-face',
      comment: 'the same plane with normal -z: t = 5, frontFace true',
      want: 'hit',
    },
    Z,
    Zp,
    P5,
    [0, 0, -1],
  );
  P(
    {
      id: 'plane/hit-oblique',
      comment: 'oblique ray, unnormalised normal, t = n·(P0 - O)/(n·D)',
      want: 'hit',
    },
    [0.1, 0.2, 0.3],
    [1, 2, 3],
    [4, 5, 6],
    [0.3, -0.2, 1],
  );
  P(
    {
      id: 'plane/hit-oblique-2',
      comment: 'oblique ray from below a tilted plane, normal facing the ray',
      want: 'hit',
    },
    [-2, 1.5, -3],
    [0.25, -0.125, 1],
    [1, 1, 1],
    [-0.5, 0.25, -2],
  );
  P(
    {
      id: 'plane/behind',
      comment: 'plane at z = -5 behind the ray: t = -5 < tMin',
      want: 'behind',
    },
    Z,
    Zp,
    [0, 0, -5],
    Zp,
  );
  P(
    { id: 'plane/beyond', comment: 'plane at t = 5, tMax = 4', want: 'beyond' },
    Z,
    Zp,
    P5,
    Zp,
    0,
    4,
  );
  P(
    {
      id: 'plane/parallel',
      comment: 'D·n = 0 exactly, origin off the plane: parallel, never t = ±Infinity',
      want: 'parallel',
    },
    Z,
    [1, 0, 0],
    P5,
    Zp,
  );
  P(
    {
      id: 'plane/parallel-oblique',
      comment: 'D = (1, 1, 0), n = (1, -1, 3): D·n = 0 exactly, origin off the plane',
      want: 'parallel',
    },
    [0.5, 0.25, -1],
    [1, 1, 0],
    [2, 3, 4],
    [1, -1, 3],
  );
  P(
    {
      id: 'plane/in-plane',
      comment: 'D·n = 0 and the origin on the plane: every t solves it',
      want: 'in-plane',
    },
    [1, 2, 5],
    [1, 0, 0],
    P5,
    Zp,
  );
  P(
    {
      id: 'plane/in-plane-oblique',
      comment: 'n = (1, -1, 3), origin on the plane (n·(P0 - O) = 0 exactly), D in the plane',
      want: 'in-plane',
    },
    [1, 1, 0],
    [2, 2, 0],
    [4, 1, -1],
    [1, -1, 3],
  );
  P(
    {
      id: 'plane/origin-on-plane-tmin0',
      comment: 'origin exactly on the plane, tMin = 0: hit at t = 0',
      want: 'hit',
    },
    [1, 2, 5],
    [0.5, 0.25, -1],
    P5,
    Zp,
  );
  P(
    {
      id: 'plane/origin-on-plane-tmin-positive',
      comment: 'origin exactly on the plane, tMin = 1e-9: t = 0 is behind',
      want: 'behind',
    },
    [1, 2, 5],
    [0.5, 0.25, -1],
    P5,
    Zp,
    1e-9,
  );

  // --- near-parallel
  for (const k of [5, 10, 15, 20, 100, 300]) {
    P(
      {
        id: `plane/near-parallel-1e-${k}`,
        comment: `D = (1, 0, 1e-${k}), plane z = 1: t = 1e${k}, n·D exact`,
        flags: ['near-parallel'],
        want: 'hit',
      },
      Z,
      [1, 0, pow10(-k)],
      Zp,
      Zp,
    );
  }
  P(
    {
      id: 'plane/near-parallel-overflow',
      comment:
        'D·n = 1e-300, n·(P0 - O) = 1e10: t = 1e310 overflows, so parallel (never an infinite t)',
      flags: ['near-parallel'],
      want: 'parallel',
    },
    Z,
    [1, 0, 1e-300],
    [0, 0, 1e10],
    Zp,
  );
  P(
    {
      id: 'plane/near-parallel-behind',
      comment: 'near-parallel, plane behind: t = -1e15',
      flags: ['near-parallel'],
      want: 'behind',
    },
    Z,
    [1, 0, 1e-15],
    [0, 0, -1],
    Zp,
  );
  {
    const rand = prng(0x5eed_0011);
    for (let i = 1; i <= 6; i++) {
      const n = randomUnit(rand);
      const q = perpendicular(n, rand);
      // Direction almost in the plane: cosine ~ 1e-(2i).
      const eps = pow10(-2 * i);
      const d = add3(q, scale3(n, eps));
      const o = scale3(randomUnit(rand), 3);
      const p = add3(o, scale3(n, 0.5 + rand()));
      P(
        {
          id: `plane/near-parallel-oblique-${i}`,
          comment: `oblique direction at cosine ~1e-${2 * i} to the plane, n·D not exact`,
          flags: ['near-parallel'],
        },
        o,
        d,
        p,
        n,
      );
    }
  }

  // --- tMin / tMax edges (t = 5 exactly)
  P(
    {
      id: 'plane/range-tmin-at-t',
      comment: 'tMin = t = 5: closed interval, hit',
      flags: ['range-edge'],
      want: 'hit',
    },
    Z,
    Zp,
    P5,
    Zp,
    5,
  );
  P(
    {
      id: 'plane/range-tmax-at-t',
      comment: 'tMax = t = 5: closed interval, hit',
      flags: ['range-edge'],
      want: 'hit',
    },
    Z,
    Zp,
    P5,
    Zp,
    0,
    5,
  );
  P(
    {
      id: 'plane/range-point-at-t',
      comment: 'tMin = tMax = t = 5',
      flags: ['range-edge'],
      want: 'hit',
    },
    Z,
    Zp,
    P5,
    Zp,
    5,
    5,
  );
  P(
    {
      id: 'plane/range-tmin-just-past-t',
      comment: 'tMin = nextUp(5): behind',
      flags: ['range-edge'],
      want: 'behind',
    },
    Z,
    Zp,
    P5,
    Zp,
    nextUp(5),
  );
  P(
    {
      id: 'plane/range-tmax-just-before-t',
      comment: 'tMax = nextDown(5): beyond',
      flags: ['range-edge'],
      want: 'beyond',
    },
    Z,
    Zp,
    P5,
    Zp,
    0,
    nextDown(5),
  );
  P(
    {
      id: 'plane/range-tmin-minus-infinity',
      comment: 'tMin = -Infinity: a plane behind the origin is hit at t = -5',
      want: 'hit',
    },
    Z,
    Zp,
    [0, 0, -5],
    Zp,
    -Infinity,
  );
  {
    const o: V3 = [0.1, 0.2, 0.3];
    const d: V3 = [1, 2, 3];
    const p: V3 = [4, 5, 6];
    const n: V3 = [0.3, -0.2, 1];
    const t = solvePlane({ origin: o, direction: d, point: p, normal: n, tMin: 0, tMax: Infinity })
      .intermediate!.t!;
    P(
      {
        id: 'plane/range-tmin-at-rounded-t',
        comment: 'tMin = round(t), t = 5.91/2.9 not a double: either side within rounding',
        flags: ['range-edge'],
      },
      o,
      d,
      p,
      n,
      t,
    );
    P(
      {
        id: 'plane/range-tmax-at-rounded-t',
        comment: 'tMax = round(t), t not a double: hit or beyond within rounding',
        flags: ['range-edge'],
      },
      o,
      d,
      p,
      n,
      0,
      t,
    );
  }

  // --- invalid inputs
  const bad = [NaN, Infinity, -Infinity];
  const badName = (x: number): string => (Number.isNaN(x) ? 'nan' : x > 0 ? 'inf' : 'minus-inf');
  const fields: ['origin' | 'direction' | 'point' | 'normal', number][] = [
    ['origin', 0],
    ['direction', 1],
    ['point', 2],
    ['normal', 0],
  ];
  for (const [field, k] of fields) {
    for (const x of bad) {
      const v = (w: V3): V3 => w.map((c, i) => (i === k ? x : c)) as unknown as V3;
      P(
        {
          id: `plane/invalid-${field}-${'xyz'[k]}-${badName(x)}`,
          comment: `${field}.${'xyz'[k]} = ${x}`,
          want: 'invalid-input',
        },
        field === 'origin' ? v(Z) : Z,
        field === 'direction' ? v(Zp) : Zp,
        field === 'point' ? v(P5) : P5,
        field === 'normal' ? v(Zp) : Zp,
      );
    }
  }
  P(
    { id: 'plane/invalid-normal-zero', comment: 'normal = (0, 0, 0)', want: 'invalid-input' },
    Z,
    Zp,
    P5,
    Z,
  );
  P(
    { id: 'plane/invalid-direction-zero', comment: 'direction = (0, 0, 0)', want: 'invalid-input' },
    Z,
    Z,
    P5,
    Zp,
  );
  P(
    {
      id: 'plane/invalid-tmin-greater-than-tmax',
      comment: 'tMin = 2 > tMax = 1',
      want: 'invalid-input',
    },
    Z,
    Zp,
    P5,
    Zp,
    2,
    1,
  );
  P(
    { id: 'plane/invalid-tmin-nan', comment: 'tMin = NaN', want: 'invalid-input' },
    Z,
    Zp,
    P5,
    Zp,
    NaN,
  );
  P(
    { id: 'plane/invalid-tmax-nan', comment: 'tMax = NaN', want: 'invalid-input' },
    Z,
    Zp,
    P5,
    Zp,
    0,
    NaN,
  );

  // --- unnormalised directions and extreme magnitudes
  const ho: V3 = [-2, 1.5, -3];
  const hd: V3 = [0.25, -0.125, 1];
  const hp: V3 = [1, 1, 1];
  const hn: V3 = [-0.5, 0.25, -2];
  for (const k of [-9, -6, -3, 3, 6, 9]) {
    P(
      {
        id: `plane/unnormalized-1e${k}`,
        comment: `|D| ~ 1e${k}: t scales as 1/|D|`,
        flags: ['unnormalized'],
        want: 'hit',
      },
      ho,
      scale3(hd, pow10(k)),
      hp,
      hn,
    );
  }
  for (const k of [-150, -100, -50, 50, 100, 150]) {
    const s = pow10(k);
    P(
      {
        id: `plane/magnitude-1e${k}-hit`,
        comment: `positions scaled by 1e${k}: hit`,
        flags: ['extreme-magnitude'],
        want: 'hit',
      },
      scale3(ho, s),
      hd,
      scale3(hp, s),
      hn,
    );
    P(
      {
        id: `plane/magnitude-1e${k}-normal`,
        comment: `positions and the normal scaled by 1e${k}`,
        flags: ['extreme-magnitude'],
        want: 'hit',
      },
      scale3(ho, s),
      hd,
      scale3(hp, s),
      scale3(hn, s),
    );
    P(
      {
        id: `plane/magnitude-1e${k}-behind`,
        comment: `positions scaled by 1e${k}: plane behind`,
        flags: ['extreme-magnitude'],
        want: 'behind',
      },
      scale3(ho, s),
      scale3(hd, -1),
      scale3(hp, s),
      hn,
    );
  }
  for (const k of [-150, 150]) {
    const s = pow10(k);
    P(
      {
        id: `plane/magnitude-direction-1e${k}`,
        comment: `|D| ~ 1e${k}`,
        flags: ['extreme-magnitude', 'unnormalized'],
        want: 'hit',
      },
      ho,
      scale3(hd, s),
      hp,
      hn,
    );
    P(
      {
        id: `plane/magnitude-all-1e${k}`,
        comment: `every vector scaled by 1e${k}`,
        flags: ['extreme-magnitude'],
        want: 'hit',
      },
      scale3(ho, s),
      scale3(hd, s),
      scale3(hp, s),
      scale3(hn, s),
    );
  }

  // --- the hit's point at the top of the float range (issue 2), t and t·D exact as above
  const MAX = Number.MAX_VALUE;
  const F32_MAX = (2 - 2 ** -23) * 2 ** 127;
  P(
    {
      id: 'plane/point-overflow-just-finite',
      comment:
        'origin (MAX, 0, -1), D = (2^969, 0, 1), plane z = 0: t = 1 and the point MAX + 2^969 rounds to MAX, a hit',
      flags: ['extreme-magnitude'],
      want: 'hit',
    },
    [MAX, 0, -1],
    [2 ** 969, 0, 1],
    [MAX, 0, 0],
    Zp,
  );
  P(
    {
      id: 'plane/point-overflow-just-past',
      comment:
        'the same with D = (2^970, 0, 1): t = 1 is finite but the point MAX + 2^970 rounds to infinity: invalid-input, not parallel and never a hit',
      flags: ['extreme-magnitude'],
      want: 'invalid-input',
    },
    [MAX, 0, -1],
    [2 ** 970, 0, 1],
    [MAX, 0, 0],
    Zp,
  );
  P(
    {
      id: 'plane/point-overflow-far-t',
      comment:
        'D = (1e10, 0, 1e-300), plane z = 1: t = 1e300 is finite, t·D_x = 1e310 is not: invalid-input (float32: D_z rounds to 0, parallel)',
      flags: ['near-parallel'],
      want: 'invalid-input',
    },
    Z,
    [1e10, 0, 1e-300],
    Zp,
    Zp,
  );
  P(
    {
      id: 'plane/point-overflow-f32-far-t',
      comment:
        'D = (2^15, 0, 2^-15), plane z = 2^100: t = 2^115 and the point x = 2^130 is past float32 (invalid-input there), an ordinary hit in float64',
      flags: ['near-parallel'],
      want: 'hit',
    },
    Z,
    [2 ** 15, 0, 2 ** -15],
    [0, 0, 2 ** 100],
    Zp,
  );
  P(
    {
      id: 'plane/point-overflow-f32-just-finite',
      comment:
        'origin (F32_MAX, 0, -1), D = (2^102, 0, 1): t = 1, in float32 the point F32_MAX + 2^102 rounds to F32_MAX, a hit',
      flags: ['extreme-magnitude'],
      want: 'hit',
    },
    [F32_MAX, 0, -1],
    [2 ** 102, 0, 1],
    [F32_MAX, 0, 0],
    Zp,
  );
  P(
    {
      id: 'plane/point-overflow-f32-just-past',
      comment:
        'D = (2^103, 0, 1): in float32 the point is halfway to 2^128 and rounds to infinity, invalid-input; float64 holds it, a hit',
      flags: ['extreme-magnitude'],
      want: 'hit',
    },
    [F32_MAX, 0, -1],
    [2 ** 103, 0, 1],
    [F32_MAX, 0, 0],
    Zp,
  );

  // --- regressions
  P(
    {
      id: 'plane/regression-parallel-infinity',
      comment:
        'the unguarded formula gives t = 5/0 = +Infinity, a false hit; the answer is parallel',
      flags: ['regression'],
      want: 'parallel',
    },
    Z,
    [0, 1, 0],
    P5,
    Zp,
  );
  P(
    {
      id: 'plane/regression-in-plane-nan',
      comment: 'the unguarded formula gives t = 0/0 = NaN; the answer is in-plane',
      flags: ['regression'],
      want: 'in-plane',
    },
    P5,
    [0, 1, 0],
    P5,
    Zp,
  );
  // Found by the property tests: normals whose components span 1e-150 … 1e141 (all inside the
  // domain) lose n·(P0 − O) or n·D to underflow when n is rescaled as a whole.
  P(
    {
      id: 'plane/regression-normal-span-1e-150-1e117',
      comment: 'n = (0, -1e-150, -1e117): n·(P0 - O) = 1e-300 must survive, t = 1e-147 (not 0)',
      flags: ['regression', 'extreme-magnitude'],
      want: 'hit',
    },
    Z,
    [0, -0.001, 0],
    [0, -1e-150, 0],
    [0, -1e-150, -1e117],
  );
  P(
    {
      id: 'plane/regression-normal-span-1e-150-1e86',
      comment: 'n = (0, 1e-150, 1e86): the plane is behind (t = -1e-147), not a hit',
      flags: ['regression', 'extreme-magnitude'],
      want: 'behind',
    },
    Z,
    [0, 0.001, 0],
    [0, -1e-150, 0],
    [0, 1e-150, 1e86],
  );
  P(
    {
      id: 'plane/regression-normal-span-1e-150-1e61',
      comment:
        'n and D with components 1e-150 and 1e61: n·D = 1e-300 is not 0, the plane is behind (not parallel)',
      flags: ['regression', 'extreme-magnitude'],
      want: 'behind',
    },
    Z,
    [1e-150, 0, 1e61],
    [0, 1e-150, 0],
    [1e-150, -1e61, 0],
  );
  P(
    {
      id: 'plane/regression-normal-span-1e141-1e-150',
      comment:
        'n = (0, -1e141, -1e-150), D·n = 0: the origin is 1e-300 off the plane, so parallel (not in-plane)',
      flags: ['regression', 'extreme-magnitude'],
      want: 'parallel',
    },
    Z,
    [0.001, 0, 0],
    [0, 0, 1e-150],
    [0, -1e141, -1e-150],
  );
  P(
    {
      id: 'plane/regression-fixed-tmin-0.001',
      comment:
        'a 1e-4-sized scene: the hit at t = 5e-4 is below the fixed tMin = 0.001 many renderers use',
      flags: ['regression'],
      want: 'hit',
    },
    Z,
    Zp,
    [0, 0, 5e-4],
    Zp,
  );
  return out;
}

// ---------------------------------------------------------------------------------------------
// Output

/** JSON with one key per line, but short arrays and small objects kept on one line. */
function pretty(v: Json, indent = ''): string {
  const flat = JSON.stringify(v);
  if (
    flat.length <= 96 &&
    !(Array.isArray(v) && v.some((x) => typeof x === 'object' && x !== null && !Array.isArray(x)))
  )
    return flat;
  const inner = indent + '  ';
  if (Array.isArray(v))
    return `[\n${v.map((x) => inner + pretty(x, inner)).join(',\n')}\n${indent}]`;
  if (v !== null && typeof v === 'object') {
    const parts = Object.entries(v).map(
      ([k, x]) => `${inner}${JSON.stringify(k)}: ${pretty(x, inner)}`,
    );
    return `{\n${parts.join(',\n')}\n${indent}}`;
  }
  return flat;
}

export function generate(): { json: string; txt: string; count: number } {
  const built = [...sphereCases(), ...planeCases()];
  const ids = new Set<string>();
  for (const b of built) {
    const id = b.json.id as string;
    if (ids.has(id)) throw new Error(`generate: duplicate id ${id}`);
    ids.add(id);
  }
  const doc: Json = {
    format: 'rayhit-vectors',
    version: 1,
    generator: 'vectors/generate.ts (npm run vectors)',
    reasons: [...REASONS],
    cases: built.map((b) => b.json),
  };
  const header = [
    '# rayhit test vectors, line form (see vectors/README.md). Generated by vectors/generate.ts; do not edit.',
    `# ${built.length} cases. Fields:`,
    '# <id> <primitive> ox oy oz dx dy dz <px py pz nx ny nz | cx cy cz r> tMin tMax',
    '#   E64 <reason> <t px py pz nx ny nz frontFace | -> tolT tolP tolN either',
    '#   E32 <reason> <t px py pz nx ny nz frontFace | -> tolT tolP tolN either',
    '#   A64 <reason t px py pz nx ny nz frontFace | reason - | none -> A32 <same>',
    '#   FF <ffEither64> <ffEither32> ANY <anyAcceptable64> <anyAcceptable32>',
  ];
  return {
    json: pretty(doc) + '\n',
    txt: [...header, ...built.map((b) => b.line)].join('\n') + '\n',
    count: built.length,
  };
}

const here = dirname(fileURLToPath(import.meta.url));
export const JSON_PATH = join(here, 'rayhit-vectors.json');
export const TXT_PATH = join(here, 'rayhit-vectors.txt');

/** The first line where two texts differ, for a readable drift message. */
export function firstDifference(a: string, b: string): string | null {
  if (a === b) return null;
  const la = a.split('\n');
  const lb = b.split('\n');
  for (let i = 0; i < Math.max(la.length, lb.length); i++) {
    if (la[i] !== lb[i])
      return `line ${i + 1}:\n  checked in: ${la[i] ?? '<end of file>'}\n  generated:  ${lb[i] ?? '<end of file>'}`;
  }
  return 'files differ';
}

function readOr(path: string): string {
  try {
    return readFileSync(path, 'utf8');
  } catch {
    return '';
  }
}

function main(argv: readonly string[]): number {
  const g = generate();
  if (argv.includes('--check')) {
    let bad = 0;
    for (const [path, text] of [
      [JSON_PATH, g.json],
      [TXT_PATH, g.txt],
    ] as const) {
      const diff = firstDifference(readOr(path), text);
      if (diff) {
        bad++;
        console.error(
          `vectors: ${path} differs from a fresh generation (run \`npm run vectors\`), first difference at ${diff}`,
        );
      }
    }
    if (bad === 0)
      console.log(`vectors: ${g.count} cases, checked-in files match a fresh generation`);
    return bad === 0 ? 0 : 1;
  }
  writeFileSync(JSON_PATH, g.json);
  writeFileSync(TXT_PATH, g.txt);
  console.log(`vectors: wrote ${g.count} cases to ${JSON_PATH} and ${TXT_PATH}`);
  return 0;
}

const invokedDirectly = process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1];
if (invokedDirectly) process.exitCode = main(process.argv.slice(2));
