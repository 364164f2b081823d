// Metamorphic tests: relations between the answers to related questions, which hold without
// knowing either answer. Seeded like the property tests (RAYHIT_SEED to replay).
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  intersectRayPlane,
  intersectRaySphere,
  type Intersection,
  type Vec3,
} from '../src/index.js';
import {
  analyzeSphere,
  solveSphere,
  ulp,
  type PlaneInput,
  type SphereInput,
  type V3,
} from '../../../vectors/oracle.js';
import { SEED, arbitraries as A, clampPlane, clampSphere } from './support/families.js';
import { planeArgs, sphereArgs } from './support/judge.js';

console.log(`metamorphic.test: fast-check seed ${SEED} (replay with RAYHIT_SEED=${SEED})`);
const opts = (numRuns: number) => ({ seed: SEED, numRuns });

const scaleV = (v: V3, s: number): V3 => [v[0] * s, v[1] * s, v[2] * s];
const sphere = (s: SphereInput): Intersection => intersectRaySphere(...sphereArgs(s));
const plane = (p: PlaneInput): Intersection => intersectRayPlane(...planeArgs(p));
const same = (a: Intersection, b: Intersection): boolean => JSON.stringify(a) === JSON.stringify(b);

/** Scenes whose directions stay inside the 1e±150 domain after scaling by 2^±40. */
const sphereScenes = fc
  .oneof(
    A.sphereRandom,
    A.sphereFar,
    A.sphereInside,
    A.sphereOnSurface,
    A.sphereGrazing,
    A.sphereUnnormalized,
  )
  .map(clampSphere);
const planeScenes = fc
  .oneof(A.planeRandom, A.planeNearParallel, A.planeExactDegenerate, A.planeUnnormalized)
  .map(clampPlane);
const pow2 = fc.integer({ min: -40, max: 40 });

describe('scaling the direction by 2^k scales t by exactly 2^-k', () => {
  it('sphere: same reason, t·2^k identical, same normal and frontFace (20000 cases)', () => {
    fc.assert(
      fc.property(sphereScenes, pow2, (s, k) => {
        const a = sphere(s);
        // The range scales with t; skip the rare bound that would underflow when scaled.
        fc.pre(s.tMin * 2 ** -k * 2 ** k === s.tMin && s.tMax * 2 ** -k * 2 ** k === s.tMax);
        const b = sphere({
          ...s,
          direction: scaleV(s.direction, 2 ** k),
          tMin: s.tMin * 2 ** -k,
          tMax: s.tMax * 2 ** -k,
        });
        expect(b.hit ? 'hit' : b.reason).toBe(a.hit ? 'hit' : a.reason);
        if (a.hit && b.hit) {
          expect(b.t).toBe(a.t * 2 ** -k);
          expect(b.normal).toEqual(a.normal);
          expect(b.frontFace).toBe(a.frontFace);
        }
      }),
      opts(20_000),
    );
  });

  it('plane: same reason, t·2^k identical, same normal and frontFace (20000 cases)', () => {
    fc.assert(
      fc.property(planeScenes, pow2, (p, k) => {
        const a = plane(p);
        fc.pre(p.tMin * 2 ** -k * 2 ** k === p.tMin && p.tMax * 2 ** -k * 2 ** k === p.tMax);
        const b = plane({
          ...p,
          direction: scaleV(p.direction, 2 ** k),
          tMin: p.tMin * 2 ** -k,
          tMax: p.tMax * 2 ** -k,
        });
        expect(b.hit ? 'hit' : b.reason).toBe(a.hit ? 'hit' : a.reason);
        if (a.hit && b.hit) {
          expect(b.t).toBe(a.t * 2 ** -k);
          expect(b.normal).toEqual(a.normal);
          expect(b.frontFace).toBe(a.frontFace);
        }
      }),
      opts(20_000),
    );
  });
});

describe("flipping or rescaling the plane's normal", () => {
  it('keeps t, flips frontFace and negates the unit normal (20000 cases)', () => {
    fc.assert(
      fc.property(planeScenes, (p) => {
        const a = plane(p);
        const b = plane({ ...p, normal: scaleV(p.normal, -1) });
        expect(b.hit ? 'hit' : b.reason).toBe(a.hit ? 'hit' : a.reason);
        if (a.hit && b.hit) {
          expect(b.t).toBe(a.t);
          expect(b.frontFace).toBe(!a.frontFace);
          // == so that 0 and -0 count as the same component
          const n = [
            b.normal.x == -a.normal.x,
            b.normal.y == -a.normal.y,
            b.normal.z == -a.normal.z,
          ];
          expect(n).toEqual([true, true, true]);
        }
      }),
      opts(20_000),
    );
  });

  it('scaling the normal by 2^k changes nothing (10000 cases)', () => {
    fc.assert(
      fc.property(planeScenes, pow2, (p, k) => {
        expect(same(plane({ ...p, normal: scaleV(p.normal, 2 ** k) }), plane(p))).toBe(true);
      }),
      opts(10_000),
    );
  });
});

/** Integer scenes on a 2^e grid, so translating by a coarser grid step is exact. */
const gridSphere = fc
  .record({
    o: fc.tuple(
      fc.integer({ min: -1000, max: 1000 }),
      fc.integer({ min: -1000, max: 1000 }),
      fc.integer({ min: -1000, max: 1000 }),
    ),
    c: fc.tuple(
      fc.integer({ min: -1000, max: 1000 }),
      fc.integer({ min: -1000, max: 1000 }),
      fc.integer({ min: -1000, max: 1000 }),
    ),
    d: fc.tuple(
      fc.integer({ min: -50, max: 50 }),
      fc.integer({ min: -50, max: 50 }),
      fc.integer({ min: -50, max: 50 }),
    ),
    r: fc.integer({ min: 1, max: 800 }),
    e: fc.integer({ min: -30, max: 30 }),
    t: fc.tuple(
      fc.integer({ min: -1048576, max: 1048576 }),
      fc.integer({ min: -1048576, max: 1048576 }),
      fc.integer({ min: -1048576, max: 1048576 }),
    ),
  })
  .filter(({ d }) => d.some((x) => x !== 0));

describe('translating the whole scene', () => {
  it('by an exactly representable offset gives the identical t and normal (sphere, 10000 cases)', () => {
    fc.assert(
      fc.property(gridSphere, ({ o, c, d, r, e, t }) => {
        const g = 2 ** e;
        const base: SphereInput = {
          origin: scaleV(o, g),
          direction: d,
          center: scaleV(c, g),
          radius: r * g,
          tMin: 0,
          tMax: Infinity,
        };
        const T = scaleV(t, g);
        const moved: SphereInput = {
          ...base,
          origin: add(base.origin, T),
          center: add(base.center, T),
        };
        const a = sphere(base);
        const b = sphere(moved);
        expect(b.hit ? 'hit' : b.reason).toBe(a.hit ? 'hit' : a.reason);
        if (a.hit && b.hit) {
          expect(b.t).toBe(a.t);
          expect(b.normal).toEqual(a.normal);
        }
      }),
      opts(10_000),
    );
  });

  it('by an exactly representable offset gives the identical t (plane, 10000 cases)', () => {
    fc.assert(
      fc.property(gridSphere, ({ o, c, d, e, t }) => {
        const g = 2 ** e;
        const base: PlaneInput = {
          origin: scaleV(o, g),
          direction: d,
          point: scaleV(c, g),
          normal: [d[1] + 1, -d[0], 3],
          tMin: 0,
          tMax: Infinity,
        };
        const T = scaleV(t, g);
        const a = plane(base);
        const b = plane({ ...base, origin: add(base.origin, T), point: add(base.point, T) });
        expect(b.hit ? 'hit' : b.reason).toBe(a.hit ? 'hit' : a.reason);
        if (a.hit && b.hit) expect(b.t).toBe(a.t);
      }),
      opts(10_000),
    );
  });

  it('by any offset keeps t within both bounds plus the exact effect of rounding the moved inputs (10000 cases)', () => {
    const offset = fc.tuple(
      fc.double({ min: -1e3, max: 1e3, noNaN: true }),
      fc.double({ min: -1e3, max: 1e3, noNaN: true }),
      fc.double({ min: -1e3, max: 1e3, noNaN: true }),
    );
    fc.assert(
      fc.property(
        fc.oneof(A.sphereRandom, A.sphereInside, A.sphereFar).map(clampSphere),
        offset,
        (s, u) => {
          const scale = Math.hypot(...s.origin.map((x, i) => x - s.center[i]!)) + s.radius;
          const T = clampV(scaleV(u, scale));
          const m: SphereInput = { ...s, origin: add(s.origin, T), center: add(s.center, T) };
          const [a, b] = [sphere(s), sphere(m)];
          const [ea, eb] = [solveSphere(s, undefined, 't'), solveSphere(m, undefined, 't')];
          const [na, nb] = [analyzeSphere(ea)!, analyzeSphere(eb)!];
          if (!a.hit || !b.hit || !ea.result.hit || !eb.result.hit) {
            // Different classifications only inside the documented bands of either scene.
            const banded = na.band || na.rangeEdge || nb.band || nb.rangeEdge;
            if (!banded) expect(b.hit ? 'hit' : b.reason).toBe(a.hit ? 'hit' : a.reason);
            return;
          }
          const allowed = na.tolerance.t + nb.tolerance.t + Math.abs(eb.result.t - ea.result.t);
          expect(Math.abs(b.t - a.t)).toBeLessThanOrEqual(allowed);
        },
      ),
      opts(10_000),
    );
  });
});

// ---------------------------------------------------------------------------------------------
// Secondary rays: the recommended tMin

/**
 * The recommended tMin for a secondary ray: K·ulp(s)/|N·D'|, with N the unit normal at the hit
 * point P and s = |O| + |P| + |C| + r (sphere) or |O| + |P| + |P₀| (plane), O the origin of the
 * ray that found P (P = O + t·D carries rounding of the size of O's coordinates).
 */
export const SPAWN_K = 64;

const len = (v: Vec3): number => Math.hypot(v.x, v.y, v.z);
const dotV = (a: Vec3, b: Vec3): number => a.x * b.x + a.y * b.y + a.z * b.z;
const add = (a: V3, b: V3): V3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const clampV = (v: V3): V3 => v.map((x) => (Math.abs(x) < 1e-150 ? 0 : x)) as unknown as V3;
const toV3 = (v: Vec3): V3 => [v.x, v.y, v.z];

export function spawnTMin(
  primaryOrigin: V3,
  point: Vec3,
  normal: Vec3,
  dir: Vec3,
  surfaceScale: number,
): number {
  const s = Math.hypot(...primaryOrigin) + len(point) + surfaceScale;
  return (SPAWN_K * ulp(s)) / Math.abs(dotV(normal, dir));
}

const direction = fc
  .tuple(
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
  )
  .filter((v) => v[0] * v[0] + v[1] * v[1] + v[2] * v[2] > 1e-6);
/** How far from tangent the spawned direction is allowed to be: down to 1e-12 of grazing. */
const tilt = fc.oneof(
  fc.double({ min: 1e-12, max: 1, noNaN: true }),
  fc.integer({ min: 3, max: 12 }).map((k) => Number(`1e-${k}`)),
);

/** Turns e into a direction whose component along N is +tiltAmount·|e| (outgoing). */
function outgoing(e: V3, n: Vec3, amount: number): Vec3 {
  const ev = { x: e[0], y: e[1], z: e[2] };
  const en = dotV(ev, n);
  const lt = len(ev);
  // Remove the normal part, then add back a positive one of the chosen size.
  const k = amount * lt - en;
  return { x: ev.x + k * n.x, y: ev.y + k * n.y, z: ev.z + k * n.z };
}

describe('a ray spawned from a hit point never re-hits the convex surface at its own origin', () => {
  it(`sphere exit point, outgoing directions, tMin = ${SPAWN_K}·ulp(|O| + |P| + |C| + r)/|N·D'| (20000 cases)`, () => {
    let rehitsAtZero = 0;
    fc.assert(
      fc.property(A.sphereInside.map(clampSphere), direction, tilt, (s, e, amount) => {
        const h = sphere(s); // from inside: the hit is the exit point, on the far side
        fc.pre(h.hit);
        if (!h.hit) return;
        const d = outgoing(e, h.normal, amount);
        fc.pre(dotV(d, h.normal) > 0);
        const spawn: SphereInput = {
          ...s,
          origin: toV3(h.point),
          direction: clampV(toV3(d)),
          tMin: 0,
          tMax: Infinity,
        };
        if (sphere(spawn).hit) rehitsAtZero++;
        const sceneScale = Math.hypot(...s.center) + s.radius;
        const tMin = spawnTMin(s.origin, h.point, h.normal, d, sceneScale);
        const r = sphere({ ...spawn, tMin });
        expect(r.hit, `re-hit at t = ${r.hit ? r.t : '-'} with tMin = ${tMin}`).toBe(false);
      }),
      opts(20_000),
    );
    // The rule has teeth: with tMin = 0 many of these rays re-hit at their own origin.
    console.log(
      `metamorphic.test: sphere exit spawns re-hitting at t ≈ 0 with tMin = 0: ${rehitsAtZero}`,
    );
    expect(rehitsAtZero).toBeGreaterThan(1000);
  });

  it('sphere entry point, inward directions: the far side is still found (3000 cases)', () => {
    fc.assert(
      fc.property(
        A.sphereFar.map(clampSphere),
        direction,
        fc.double({ min: 1e-3, max: 1, noNaN: true }),
        (s, e, amount) => {
          const h = sphere({ ...s, tMin: 0, tMax: Infinity });
          fc.pre(h.hit && h.frontFace);
          if (!h.hit) return;
          const inward = { x: -h.normal.x, y: -h.normal.y, z: -h.normal.z };
          const d = outgoing(e, inward, amount);
          const spawn: SphereInput = {
            ...s,
            origin: toV3(h.point),
            direction: clampV(toV3(d)),
            tMin: 0,
            tMax: Infinity,
          };
          const sceneScale = Math.hypot(...s.center) + s.radius;
          const tMin = spawnTMin(s.origin, h.point, h.normal, d, sceneScale);
          const r = sphere({ ...spawn, tMin });
          const exact = solveSphere({ ...spawn, tMin }, undefined, 't');
          expect(r.hit).toBe(true);
          if (r.hit && exact.result.hit) {
            // The chord's far end, not a root at the origin.
            expect(Math.abs(r.t - exact.result.t)).toBeLessThanOrEqual(
              analyzeSphere(exact)!.tolerance.t + 1e-9 * exact.result.t,
            );
          }
        },
      ),
      opts(3000),
    );
  });

  it(`plane hit point, directions on either side, tMin = ${SPAWN_K}·ulp(|O| + |P| + |P0|)/|N·D'| (20000 cases)`, () => {
    let rehitsAtZero = 0;
    fc.assert(
      fc.property(
        A.planeRandom.map(clampPlane),
        direction,
        tilt,
        fc.boolean(),
        (p, e, amount, flip) => {
          const h = plane({ ...p, tMin: -Infinity, tMax: Infinity });
          fc.pre(h.hit);
          if (!h.hit) return;
          const side = flip ? { x: -h.normal.x, y: -h.normal.y, z: -h.normal.z } : h.normal;
          const d = outgoing(e, side, amount);
          fc.pre(dotV(d, side) > 0);
          const spawn: PlaneInput = {
            ...p,
            origin: toV3(h.point),
            direction: clampV(toV3(d)),
            tMin: 0,
            tMax: Infinity,
          };
          if (plane(spawn).hit) rehitsAtZero++;
          const tMin = spawnTMin(p.origin, h.point, h.normal, d, Math.hypot(...p.point));
          const r = plane({ ...spawn, tMin });
          expect(r.hit, `re-hit at t = ${r.hit ? r.t : '-'} with tMin = ${tMin}`).toBe(false);
        },
      ),
      opts(20_000),
    );
    console.log(
      `metamorphic.test: plane spawns re-hitting at t ≈ 0 with tMin = 0: ${rehitsAtZero}`,
    );
    expect(rehitsAtZero).toBeGreaterThan(1000);
  });
});
