// Property tests of the batch kernels: over random batches (every edge case mixed in, empty and
// length-1 batches, sub-ranges, both storage types), each element must be exactly what the
// scalar function answers on the same inputs as read from storage (float32 widened to float64):
// batch.ts computes in float64 whatever the storage, so the reason code is the same and t (and
// the optional normal) is bit-identical in a Float64Array and Math.fround of it in a
// Float32Array; a miss stores NaN. Mismatched lengths throw the documented RangeError.
// The seed is printed; replay with RAYHIT_SEED=<seed>.
import fc from 'fast-check';
import { afterAll, describe, expect, it } from 'vitest';
import {
  REASONS,
  REASON_CODE,
  intersectPlaneBatch,
  intersectRayPlane,
  intersectRaySphere,
  intersectSphereBatch,
  type BatchOutput,
  type Intersection,
  type Plane,
  type Range,
  type RayBatch,
  type Sphere,
} from '../src/index.js';
import type { V3 } from '../../../vectors/oracle.js';
import { SEED, pow10, uniform } from './support/families.js';

console.log(`batch.property.test: fast-check seed ${SEED} (replay with RAYHIT_SEED=${SEED})`);

type Storage = Float64ArrayConstructor | Float32ArrayConstructor;
const STORAGES: readonly Storage[] = [Float64Array, Float32Array];

interface RayEl {
  readonly o: V3;
  readonly d: V3;
}

const add3 = (a: V3, b: V3): V3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const scale3 = (a: V3, s: number): V3 => [a[0] * s, a[1] * s, a[2] * s];
const sub3 = (a: V3, b: V3): V3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const cross3 = (a: V3, b: V3): V3 => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
const isZero3 = (a: V3): boolean => a[0] === 0 && a[1] === 0 && a[2] === 0;

const vec = (m: number) => fc.tuple(uniform(-m, m), uniform(-m, m), uniform(-m, m));
const ivec = (m: number) =>
  fc.tuple(
    fc.integer({ min: -m, max: m }),
    fc.integer({ min: -m, max: m }),
    fc.integer({ min: -m, max: m }),
  );
const nonzero = (a: fc.Arbitrary<V3>) => a.filter((v) => !isZero3(v));
const axis = fc.integer({ min: 0, max: 2 });
const sign = fc.constantFrom(-1, 1);
const unitAxis = (i: number, s: number): V3 => [i === 0 ? s : 0, i === 1 ? s : 0, i === 2 ? s : 0];

/** A ray made invalid in one way: a NaN or infinite component, or a zero direction. */
const spoil = fc
  .record({
    slot: fc.integer({ min: 0, max: 6 }),
    bad: fc.constantFrom(NaN, Infinity, -Infinity),
  })
  .map(({ slot, bad }) => (el: RayEl): RayEl => {
    if (slot === 6) return { o: el.o, d: [0, 0, 0] };
    const v = [...el.o, ...el.d];
    v[slot] = bad;
    return { o: [v[0]!, v[1]!, v[2]!], d: [v[3]!, v[4]!, v[5]!] };
  });

// Rays for a sphere of centre C and radius r, built in the sphere's frame (offsets in units of
// r) so that every kind lands where it should whatever the sphere. With an integer C and r the
// tangent and on-surface rays are exact in both storage types (integers below 2^24).
const sphereRayKinds = (c: V3, r: number): fc.Arbitrary<RayEl> =>
  fc.oneof(
    // anywhere: mostly misses of every kind
    fc.record({ o: vec(6), d: nonzero(vec(1)) }).map(({ o, d }) => ({
      o: add3(c, scale3(o, r)),
      d,
    })),
    // aimed at a point within 1.2 r of the centre from up to 20 r away: hit or just miss
    fc.record({ o: vec(20), aim: vec(1.2), k: uniform(0.01, 3) }).map(({ o, aim, k }) => {
      const O = add3(c, scale3(o, r));
      const d = scale3(sub3(add3(c, scale3(aim, r)), O), k);
      return { o: O, d: isZero3(d) ? ([1, 0, 0] as V3) : d };
    }),
    // tangent: the line x_i = c_i ± r through the plane of two axes, disc = 0
    fc
      .record({
        i: axis,
        s: sign,
        y: fc.integer({ min: -5, max: 5 }),
        m: fc.integer({ min: -4, max: 4 }),
      })
      .filter(({ m }) => m !== 0)
      .map(({ i, s, y, m }) => {
        const j = (i + 1) % 3;
        return {
          o: add3(add3(c, unitAxis(i, s * r)), unitAxis(j, y * r)),
          d: unitAxis(j, m),
        };
      }),
    // origin inside (t1 is the exit), or exactly on the surface
    fc
      .record({ u: nonzero(vec(1)), k: uniform(0, 0.999), d: nonzero(vec(1)) })
      .map(({ u, k, d }) => {
        const n = Math.hypot(...u);
        return { o: add3(c, scale3(u, (r * k) / n)), d };
      }),
    fc
      .record({ i: axis, s: sign, d: nonzero(ivec(3)) })
      .map(({ i, s, d }) => ({ o: add3(c, unitAxis(i, s * r)), d })),
    // behind: outside and pointing away from the centre
    fc.record({ u: nonzero(vec(1)), k: uniform(1.5, 10) }).map(({ u, k }) => {
      const n = Math.hypot(...u);
      return { o: add3(c, scale3(u, (r * k) / n)), d: u };
    }),
    // far, aimed at the centre: roots near 10^k (beyond a short tMax)
    fc
      .record({ u: nonzero(vec(1)), k: fc.integer({ min: 1, max: 8 }) })
      .map(({ u, k }) => ({ o: add3(c, scale3(u, r * pow10(k))), d: scale3(u, -1) })),
    // extreme magnitudes: the kernel's rescaling path (float32 storage overflows to ±∞ or 0)
    fc
      .record({
        o: vec(1),
        d: nonzero(vec(1)),
        ko: fc.integer({ min: -150, max: 150 }),
        kd: fc.integer({ min: -150, max: 150 }),
      })
      .map(({ o, d, ko, kd }) => ({ o: scale3(o, pow10(ko)), d: scale3(d, pow10(kd)) })),
  );

// Rays for a plane through P with an integer normal n: parallel and in-plane rays are exact
// (n·D = 0 with integer cross products), as long as P is an integer point too.
const planeRayKinds = (p: V3, n: V3): fc.Arbitrary<RayEl> =>
  fc.oneof(
    fc.record({ o: vec(50), d: nonzero(vec(1)) }).map(({ o, d }) => ({ o: add3(p, o), d })),
    // exactly parallel, off the plane or in it
    fc
      .record({ k1: ivec(5), k2: ivec(5), off: fc.integer({ min: -3, max: 3 }) })
      .filter(({ k1 }) => !isZero3(cross3(n, k1)))
      .map(({ k1, k2, off }) => ({
        o: add3(add3(p, cross3(n, k2)), scale3(n, off)),
        d: cross3(n, k1),
      })),
    // near-parallel: in-plane direction tilted by 10^-k along n
    fc
      .record({ k1: ivec(5), k: fc.integer({ min: 1, max: 17 }), o: vec(20) })
      .filter(({ k1 }) => !isZero3(cross3(n, k1)))
      .map(({ k1, k, o }) => ({ o: add3(p, o), d: add3(cross3(n, k1), scale3(n, pow10(-k))) })),
    // facing the plane from either side, or moving away from it (behind)
    fc.record({ off: uniform(-30, 30), d: vec(1), away: fc.boolean() }).map(({ off, d, away }) => {
      const o = add3(p, scale3(n, off));
      const toward = scale3(n, off > 0 !== away ? -1 : 1);
      return { o, d: add3(toward, scale3(d, 0.5)) };
    }),
    fc
      .record({
        o: vec(1),
        d: nonzero(vec(1)),
        ko: fc.integer({ min: -150, max: 150 }),
        kd: fc.integer({ min: -150, max: 150 }),
      })
      .map(({ o, d, ko, kd }) => ({ o: scale3(o, pow10(ko)), d: scale3(d, pow10(kd)) })),
  );

/** A list of rays of the given kinds, one in eight spoiled, empty and length 1 included. */
const rayList = (kinds: fc.Arbitrary<RayEl>) =>
  fc
    .oneof(
      { weight: 1, arbitrary: fc.constant([] as RayEl[]) },
      { weight: 2, arbitrary: fc.array(kinds, { minLength: 1, maxLength: 1 }) },
      { weight: 12, arbitrary: fc.array(kinds, { minLength: 2, maxLength: 48, size: 'max' }) },
    )
    .chain((list) =>
      fc.tuple(
        fc.constant(list),
        fc.array(
          fc.oneof({ weight: 7, arbitrary: fc.constant(null) }, { weight: 1, arbitrary: spoil }),
          { minLength: list.length, maxLength: list.length },
        ),
      ),
    )
    .map(([list, spoils]) => list.map((el, i) => (spoils[i] ? spoils[i](el) : el)));

const ranges: fc.Arbitrary<Range | undefined> = fc.oneof(
  { weight: 3, arbitrary: fc.constantFrom(undefined, {}, { tMin: 0, tMax: Infinity }) },
  { weight: 2, arbitrary: fc.record({ tMin: uniform(-20, 20) }) },
  { weight: 2, arbitrary: fc.record({ tMax: uniform(0, 200) }) },
  { weight: 2, arbitrary: fc.record({ tMin: uniform(-20, 20), tMax: uniform(20, 1e9) }) },
  { weight: 2, arbitrary: fc.record({ tMin: fc.constant(-Infinity), tMax: uniform(0, 50) }) },
  // a single point: a hit only on a root exactly there
  {
    weight: 1,
    arbitrary: fc.integer({ min: -5, max: 5 }).map((t) => ({ tMin: t, tMax: t })),
  },
  // invalid ranges: every ray is invalid-input
  { weight: 1, arbitrary: fc.constantFrom({ tMin: NaN }, { tMax: NaN }, { tMin: 5, tMax: 1 }) },
);

const spheres: fc.Arbitrary<Sphere> = fc.oneof(
  {
    weight: 4,
    arbitrary: fc
      .record({ c: ivec(50), r: fc.integer({ min: 1, max: 20 }) })
      .map(({ c, r }) => ({ center: { x: c[0], y: c[1], z: c[2] }, radius: r })),
  },
  {
    weight: 4,
    arbitrary: fc
      .record({ c: vec(100), k: fc.integer({ min: -3, max: 3 }), m: uniform(1, 9.99) })
      .map(({ c, k, m }) => ({ center: { x: c[0], y: c[1], z: c[2] }, radius: m * pow10(k) })),
  },
  // invalid spheres: every ray is invalid-input
  {
    weight: 1,
    arbitrary: fc
      .constantFrom(0, -1, NaN, Infinity)
      .map((r) => ({ center: { x: 0, y: 0, z: 0 }, radius: r })),
  },
);

const planes: fc.Arbitrary<Plane> = fc.oneof(
  {
    weight: 8,
    arbitrary: fc.record({ p: ivec(50), n: nonzero(ivec(4)) }).map(({ p, n }) => ({
      point: { x: p[0], y: p[1], z: p[2] },
      normal: { x: n[0], y: n[1], z: n[2] },
    })),
  },
  {
    weight: 1,
    arbitrary: fc
      .constantFrom<[number, number, number]>([0, 0, 0], [NaN, 1, 0], [0, Infinity, 0])
      .map((n) => ({
        point: { x: 0, y: 0, z: 0 },
        normal: { x: n[0], y: n[1], z: n[2] },
      })),
  },
);

/** Where in the batch to run: the default (whole batch, a third of the time) or a sub-range. */
const window = fc.option(fc.tuple(uniform(0, 1), uniform(0, 1)), { freq: 3 });

/** Output layout: float type of t and of the normals, which normals, how much spare room. */
const outLayout = fc.record({
  t32: fc.boolean(),
  n32: fc.boolean(),
  normals: fc.constantFrom('none', 'all', 'x', 'yz'),
  spare: fc.integer({ min: 0, max: 3 }),
});
type OutLayout = typeof outLayout extends fc.Arbitrary<infer T> ? T : never;

// A value no kernel writes: cells outside [start, end) must still hold it afterwards.
const SENTINEL = -7.5;
const SENTINEL_REASON = 99;

function pack(storage: Storage, list: readonly RayEl[]): RayBatch {
  const n = list.length;
  const b = {
    ox: new storage(n),
    oy: new storage(n),
    oz: new storage(n),
    dx: new storage(n),
    dy: new storage(n),
    dz: new storage(n),
  };
  list.forEach((el, i) => {
    [b.ox[i], b.oy[i], b.oz[i]] = el.o;
    [b.dx[i], b.dy[i], b.dz[i]] = el.d;
  });
  return b;
}

function makeOut(n: number, layout: OutLayout): BatchOutput {
  const len = n + layout.spare;
  const nt = layout.n32 ? Float32Array : Float64Array;
  const normal = (on: boolean) => (on ? new nt(len).fill(SENTINEL) : undefined);
  const all = layout.normals === 'all';
  return {
    t: new (layout.t32 ? Float32Array : Float64Array)(len).fill(SENTINEL),
    reason: new Uint8Array(len).fill(SENTINEL_REASON),
    nx: normal(all || layout.normals === 'x'),
    ny: normal(all || layout.normals === 'yz'),
    nz: normal(all || layout.normals === 'yz'),
  };
}

/** What a cell of this array holds after storing x: x itself, or Math.fround(x). */
const stored = (a: Float64Array | Float32Array, x: number): number =>
  a instanceof Float32Array ? Math.fround(x) : x;

/** The ray of element i as the scalar function sees it: the stored values, widened. */
const rayAt = (b: RayBatch, i: number) => ({
  origin: { x: b.ox[i]!, y: b.oy[i]!, z: b.oz[i]! },
  direction: { x: b.dx[i]!, y: b.dy[i]!, z: b.dz[i]! },
});

/** Reason codes seen per primitive and storage: every code must have come up in the run. */
const seen = new Map<string, number[]>();

/**
 * Runs one batch and checks every element against `scalar`; returns null when all agree, or
 * the first disagreement, readable.
 */
function checkBatch(
  batch: typeof intersectSphereBatch | typeof intersectPlaneBatch,
  scalar: (ray: ReturnType<typeof rayAt>) => Intersection,
  rays: RayBatch,
  prim: Sphere | Plane,
  range: Range | undefined,
  layout: OutLayout,
  win: [number, number] | null,
  tally: number[],
): string | null {
  const n = rays.ox.length;
  const out = makeOut(n, layout);
  let start = 0;
  let end = n;
  let hits: number;
  if (win) {
    start = Math.floor(win[0] * n);
    end = start + Math.floor(win[1] * (n - start + 1));
    end = Math.min(end, n);
    hits = (batch as typeof intersectSphereBatch)(rays, prim as never, range, out, start, end);
  } else {
    hits = (batch as typeof intersectSphereBatch)(rays, prim as never, range, out);
  }
  let counted = 0;
  const len = out.t.length;
  for (let i = 0; i < len; i++) {
    const normals = [out.nx, out.ny, out.nz];
    if (i < start || i >= end) {
      if (out.t[i] !== SENTINEL || out.reason[i] !== SENTINEL_REASON)
        return `element ${i} outside [${start}, ${end}) was written`;
      if (normals.some((a) => a !== undefined && a[i] !== SENTINEL))
        return `normal of element ${i} outside [${start}, ${end}) was written`;
      continue;
    }
    const s = scalar(rayAt(rays, i));
    const code = s.hit ? REASON_CODE.hit : REASON_CODE[s.reason];
    tally[code] = (tally[code] ?? 0) + 1;
    if (out.reason[i] !== code)
      return `element ${i}: reason ${out.reason[i]}, scalar ${code} (${s.hit ? 'hit' : s.reason})`;
    const wantT = s.hit ? stored(out.t, s.t) : NaN;
    if (!Object.is(out.t[i], wantT)) return `element ${i}: t ${out.t[i]}, expected ${wantT}`;
    const sn = s.hit ? [s.normal.x, s.normal.y, s.normal.z] : [NaN, NaN, NaN];
    for (let k = 0; k < 3; k++) {
      const a = normals[k];
      if (a === undefined) continue;
      const want = stored(a, sn[k]!);
      if (!Object.is(a[i], want)) return `element ${i}: normal[${k}] ${a[i]}, expected ${want}`;
    }
    if (s.hit) counted++;
  }
  if (hits !== counted) return `returned ${hits} hits, the elements hold ${counted}`;
  return null;
}

const describeInput = (rays: RayBatch, prim: unknown, range: unknown): string =>
  JSON.stringify({
    prim,
    range,
    rays: Array.from(rays.ox, (_, i) => rayAt(rays, i)),
  });

const RUNS = 1000;

describe('intersectSphereBatch equals intersectRaySphere element by element', () => {
  for (const storage of STORAGES) {
    it(`${storage.name} rays, both output types, sub-ranges: ${RUNS} batches`, () => {
      const tally: number[] = [];
      seen.set(`sphere ${storage.name}`, tally);
      const arb = spheres.chain((sphere) =>
        fc.record({
          sphere: fc.constant(sphere),
          list: rayList(
            sphereRayKinds(
              [sphere.center.x, sphere.center.y, sphere.center.z],
              Number.isFinite(sphere.radius) && sphere.radius > 0 ? sphere.radius : 1,
            ),
          ),
          range: ranges,
          layout: outLayout,
          win: window,
        }),
      );
      fc.assert(
        fc.property(arb, ({ sphere, list, range, layout, win }) => {
          const rays = pack(storage, list);
          const why = checkBatch(
            intersectSphereBatch,
            (ray) => intersectRaySphere(ray, sphere, range),
            rays,
            sphere,
            range,
            layout,
            win,
            tally,
          );
          if (why) throw new Error(`${why}\n  input: ${describeInput(rays, sphere, range)}`);
        }),
        { seed: SEED, numRuns: RUNS },
      );
      // The generator must have reached every sphere outcome, or the equality proved little.
      for (const code of [0, 3, 4, 5, 6])
        expect(tally[code] ?? 0, `elements with reason ${REASONS[code]}`).toBeGreaterThan(0);
    });
  }
});

describe('intersectPlaneBatch equals intersectRayPlane element by element', () => {
  for (const storage of STORAGES) {
    it(`${storage.name} rays, both output types, sub-ranges: ${RUNS} batches`, () => {
      const tally: number[] = [];
      seen.set(`plane ${storage.name}`, tally);
      const arb = planes.chain((plane) => {
        const n: V3 = [plane.normal.x, plane.normal.y, plane.normal.z];
        return fc.record({
          plane: fc.constant(plane),
          list: rayList(
            planeRayKinds(
              [plane.point.x, plane.point.y, plane.point.z],
              n.every(Number.isFinite) && !isZero3(n) ? n : [0, 1, 0],
            ),
          ),
          range: ranges,
          layout: outLayout,
          win: window,
        });
      });
      fc.assert(
        fc.property(arb, ({ plane, list, range, layout, win }) => {
          const rays = pack(storage, list);
          const why = checkBatch(
            intersectPlaneBatch,
            (ray) => intersectRayPlane(ray, plane, range),
            rays,
            plane,
            range,
            layout,
            win,
            tally,
          );
          if (why) throw new Error(`${why}\n  input: ${describeInput(rays, plane, range)}`);
        }),
        { seed: SEED, numRuns: RUNS },
      );
      for (const code of [0, 1, 2, 4, 5, 6])
        expect(tally[code] ?? 0, `elements with reason ${REASONS[code]}`).toBeGreaterThan(0);
    });
  }
});

// ---------------------------------------------------------------------------------------------
// Bad shapes: the RangeError batch.ts documents, naming the field, and nothing written.

const RAY_KEYS = ['ox', 'oy', 'oz', 'dx', 'dy', 'dz'] as const;
const OUT_KEYS = ['t', 'reason', 'nx', 'ny', 'nz'] as const;

type Defect =
  | { kind: 'ray'; key: (typeof RAY_KEYS)[number]; delta: number }
  | { kind: 'out'; key: (typeof OUT_KEYS)[number]; short: number }
  | { kind: 'window'; start: number; end: number };

const defects = (n: number): fc.Arbitrary<Defect> =>
  fc.oneof(
    // ox sets the batch length, so a wrong ox shows up as every other array mismatching
    fc.record({
      kind: fc.constant('ray' as const),
      key: fc.constantFrom(...RAY_KEYS.slice(1)),
      delta: fc.integer({ min: -n, max: 5 }).filter((d) => d !== 0),
    }),
    fc.record({
      kind: fc.constant('out' as const),
      key: fc.constantFrom(...OUT_KEYS),
      short: fc.integer({ min: 1, max: n }),
    }),
    fc.oneof(
      fc.record({
        kind: fc.constant('window' as const),
        start: fc.integer({ min: -5, max: -1 }),
        end: fc.constant(n),
      }),
      fc.record({
        kind: fc.constant('window' as const),
        start: fc.constant(0),
        end: fc.integer({ min: n + 1, max: n + 5 }),
      }),
      fc.record({
        kind: fc.constant('window' as const),
        start: fc.constant(n),
        end: fc.integer({ min: 0, max: n - 1 }),
      }),
      fc.record({
        kind: fc.constant('window' as const),
        start: fc.constant(0.5),
        end: fc.constant(n),
      }),
      fc.record({
        kind: fc.constant('window' as const),
        start: fc.constant(0),
        end: fc.constant(NaN),
      }),
    ),
  );

describe('mismatched shapes throw a RangeError naming the field, and write nothing', () => {
  it('one defect per call, both kernels, both storage types: 600 cases', () => {
    const arb = fc
      .record({
        n: fc.integer({ min: 1, max: 12 }),
        storage: fc.constantFrom(...STORAGES),
        plane: fc.boolean(),
      })
      .chain(({ n, storage, plane }) =>
        fc.record({
          n: fc.constant(n),
          storage: fc.constant(storage),
          plane: fc.constant(plane),
          defect: defects(n),
        }),
      );
    fc.assert(
      fc.property(arb, ({ n, storage, plane, defect }) => {
        const lens = Object.fromEntries(RAY_KEYS.map((k) => [k, n])) as Record<
          (typeof RAY_KEYS)[number],
          number
        >;
        if (defect.kind === 'ray') lens[defect.key] = n + defect.delta;
        const rays = Object.fromEntries(
          RAY_KEYS.map((k) => [k, new storage(lens[k]).fill(1)]),
        ) as unknown as RayBatch;
        const out = makeOut(n, {
          t32: false,
          n32: storage === Float32Array,
          normals: 'all',
          spare: 0,
        });
        const sized = {
          ...out,
          ...(defect.kind === 'out'
            ? {
                [defect.key]:
                  defect.key === 'reason'
                    ? new Uint8Array(n - defect.short).fill(SENTINEL_REASON)
                    : new storage(n - defect.short).fill(SENTINEL),
              }
            : {}),
        } as BatchOutput;
        const [start, end] = defect.kind === 'window' ? [defect.start, defect.end] : [0, n];
        const call = () =>
          plane
            ? intersectPlaneBatch(
                rays,
                { point: { x: 0, y: 0, z: 0 }, normal: { x: 0, y: 0, z: 1 } },
                undefined,
                sized,
                start,
                end,
              )
            : intersectSphereBatch(
                rays,
                { center: { x: 0, y: 0, z: 5 }, radius: 1 },
                undefined,
                sized,
                start,
                end,
              );
        const name =
          defect.kind === 'ray'
            ? new RegExp(
                `^rayhit: rays\\.${defect.key} has length ${n + defect.delta}, expected ${n}$`,
              )
            : defect.kind === 'out'
              ? new RegExp(
                  `^rayhit: out\\.${defect.key} has length ${n - defect.short}, needs ${n}$`,
                )
              : /^rayhit: batch range \[.*\) is not inside \[0, \d+\)$/;
        expect(call).toThrow(RangeError);
        expect(call).toThrow(name);
        for (const k of OUT_KEYS) {
          const a = sized[k];
          const fill = k === 'reason' ? SENTINEL_REASON : SENTINEL;
          if (a !== undefined)
            expect(
              Array.from(a).every((x) => x === fill),
              `out.${k} untouched`,
            ).toBe(true);
        }
      }),
      { seed: SEED, numRuns: 600 },
    );
  });

  it('an empty batch returns 0 hits and writes nothing, with or without room', () => {
    for (const storage of STORAGES) {
      const rays = pack(storage, []);
      for (const spare of [0, 2]) {
        const out = makeOut(0, {
          t32: storage === Float32Array,
          n32: false,
          normals: 'all',
          spare,
        });
        expect(
          intersectSphereBatch(rays, { center: { x: 0, y: 0, z: 0 }, radius: 1 }, undefined, out),
        ).toBe(0);
        expect(
          intersectPlaneBatch(
            rays,
            { point: { x: 0, y: 0, z: 0 }, normal: { x: 0, y: 1, z: 0 } },
            undefined,
            out,
          ),
        ).toBe(0);
        expect(Array.from(out.t).every((x) => x === SENTINEL)).toBe(true);
        expect(Array.from(out.reason).every((x) => x === SENTINEL_REASON)).toBe(true);
      }
    }
  });
});

afterAll(() => {
  const rows = [...seen].map(
    ([name, counts]) =>
      `  ${name}: ${counts
        .map((k, code) => `${REASONS[code]} ${k}`)
        .filter(Boolean)
        .join(', ')}`,
  );
  console.log(
    [`batch.property.test: seed ${SEED}; elements checked by reason`, ...rows].join('\n'),
  );
});
