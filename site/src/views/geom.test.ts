import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  add,
  anyPerpendicular,
  closestTOnLine,
  cross,
  currentValue,
  dot,
  dragValue,
  handlesFor,
  keyMove,
  keyValue,
  len,
  onDragPlane,
  pickNearest,
  rayExtent,
  roundToStep,
  scale,
  sceneBounds,
  stepsFor,
  sub,
  transformPoint,
  v3,
} from './geom';
import type { ViewModel } from './types';

const seed = Number(process.env.FC_SEED ?? Date.now() % 2 ** 31);
console.log(`geom.test.ts fast-check seed ${seed} (rerun with FC_SEED=${seed})`);

const coord = fc.double({ min: -100, max: 100, noNaN: true });
const vec = fc.tuple(coord, coord, coord).map(([x, y, z]) => v3(x, y, z));
const nonZero = vec.filter((p) => len(p) > 1e-3);

const base: ViewModel = {
  kind: 'sphere',
  origin: v3(0, 0, 5),
  direction: v3(0, 0, -1),
  tMin: 0,
  tMax: Infinity,
  sphere: { center: v3(0, 0, 0), radius: 1 },
  markers: [
    { t: 4, point: v3(0, 0, 1), label: 'entry', kind: 'hit', normal: v3(0, 0, 1) },
    { t: 6, point: v3(0, 0, -1), label: 'exit', kind: 'root' },
  ],
  caseName: 'two-ahead',
};

describe('onDragPlane', () => {
  it('lands on the camera-facing plane through the handle', () => {
    const p = onDragPlane(v3(0, 0, 10), v3(0.1, 0.2, -1), v3(3, 3, 2), v3(0, 0, 1));
    expect(p).not.toBeNull();
    expect(p!.z).toBeCloseTo(2, 12);
    expect(p!.x).toBeCloseTo(0.8, 12);
    expect(p!.y).toBeCloseTo(1.6, 12);
  });
  it('refuses a pointer ray parallel to the plane or pointing away from it', () => {
    expect(onDragPlane(v3(0, 0, 10), v3(1, 0, 0), v3(0, 0, 0), v3(0, 0, 1))).toBeNull();
    expect(onDragPlane(v3(0, 0, 10), v3(0, 0, 1), v3(0, 0, 0), v3(0, 0, 1))).toBeNull();
  });
  it('refuses a grazing pointer ray whose meeting point overflows (found by seed 1845243270)', () => {
    const eye = v3(0, -4.914254369788404e-18, 0);
    const dir = v3(0, 5e-323, 29.821484375433737);
    expect(onDragPlane(eye, dir, v3(0, 0, 0), v3(0, 6.0605679868171904, -1e-323))).toBeNull();
  });
  it(`returns a point on both the pointer ray and the plane (seed ${seed})`, () => {
    fc.assert(
      fc.property(vec, nonZero, vec, nonZero, (eye, dir, p, n) => {
        const x = onDragPlane(eye, dir, p, n);
        if (!x) return;
        const scaleN = len(n) * (len(sub(p, eye)) + len(sub(x, eye)) + 1);
        expect(Math.abs(dot(sub(x, p), n))).toBeLessThan(1e-9 * scaleN);
        const along = cross(sub(x, eye), dir);
        expect(len(along)).toBeLessThan(1e-9 * len(dir) * (len(sub(x, eye)) + 1));
      }),
      { seed, numRuns: 300 },
    );
  });
});

describe('closestTOnLine', () => {
  it('finds the t under a pointer ray crossing the line', () => {
    // Line along x through the origin; pointer ray straight down through x = 3.
    expect(closestTOnLine(v3(0, 0, 0), v3(2, 0, 0), v3(3, 5, 0), v3(0, -1, 0))).toBeCloseTo(
      1.5,
      12,
    );
  });
  it('returns null for parallel lines', () => {
    expect(closestTOnLine(v3(0, 0, 0), v3(1, 0, 0), v3(0, 1, 0), v3(2, 0, 0))).toBeNull();
  });
  it(`makes the connecting segment perpendicular to the line (seed ${seed})`, () => {
    fc.assert(
      fc.property(vec, nonZero, vec, nonZero, (o, d, eye, dir) => {
        const t = closestTOnLine(o, d, eye, dir);
        if (t === null) return;
        const p = add(o, scale(d, t));
        // The closest point of the pointer line to p: the segment between them is ⟂ to both.
        const s = dot(sub(p, eye), dir) / dot(dir, dir);
        const q = add(eye, scale(dir, s));
        const gap = sub(p, q);
        const tol = 1e-6 * (len(gap) + len(sub(o, eye)) + len(p) + 1);
        expect(Math.abs(dot(gap, d)) / len(d)).toBeLessThan(tol);
      }),
      { seed, numRuns: 300 },
    );
  });
});

describe('handlesFor', () => {
  const b = sceneBounds(base);
  it('shows O, D, C and r for a sphere, r on the outline along the camera right', () => {
    const hs = handlesFor(base, b, v3(1, 0, 0));
    expect(hs.map((h) => h.id)).toEqual(['O', 'D', 'C', 'r']);
    expect(hs.find((h) => h.id === 'D')!.point).toEqual(v3(0, 0, 4));
    expect(hs.find((h) => h.id === 'r')!.point).toEqual(v3(1, 0, 0));
  });
  it('shows O, D, P₀ and the normal tip for a plane', () => {
    const m: ViewModel = {
      ...base,
      kind: 'plane',
      sphere: undefined,
      plane: { point: v3(0, 1, 0), normal: v3(0, 2, 0) },
    };
    const hs = handlesFor(m, sceneBounds(m), v3(1, 0, 0));
    expect(hs.map((h) => h.path)).toEqual([
      'ray.origin',
      'ray.direction',
      'plane.point',
      'plane.normal',
    ]);
    const n = hs.find((h) => h.id === 'n')!;
    expect(n.point.x).toBe(0);
    expect(n.point.y).toBeGreaterThan(1);
  });
  it('adds the probe handle when the model has a probe marker', () => {
    const m: ViewModel = {
      ...base,
      markers: [...base.markers, { t: 2, point: v3(0, 0, 3), label: 'probe', kind: 'probe' }],
    };
    expect(handlesFor(m, b, v3(1, 0, 0)).map((h) => h.id)).toContain('probe');
  });
  it('gives a transformed primitive no handles of its own', () => {
    const m: ViewModel = {
      ...base,
      kind: 'transform',
      matrix: [2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1],
    };
    expect(handlesFor(m, b, v3(1, 0, 0)).map((h) => h.id)).toEqual(['O', 'D']);
  });
});

describe('dragValue', () => {
  const hs = handlesFor(base, sceneBounds(base), v3(1, 0, 0));
  const h = (id: string) => hs.find((k) => k.id === id)!;
  it('moves O to the dragged point, rounded to the fine step', () => {
    expect(dragValue(h('O'), v3(1.23456, 2, 3), base, 0.01)).toEqual(v3(1.23, 2, 3));
  });
  it('turns the tip of D into D = tip − O', () => {
    expect(dragValue(h('D'), v3(1, 0, 4), base, 0.01)).toEqual(v3(1, 0, -1));
  });
  it('turns a point on the sphere into the radius |X − C|', () => {
    expect(dragValue(h('r'), v3(0, 3, 4), base, 0.01)).toBe(5);
  });
});

describe('keyboard steps', () => {
  it('maps arrows to x and y, Page Up/Down to z', () => {
    expect(keyMove('ArrowLeft')).toEqual({ axis: 'x', sign: -1 });
    expect(keyMove('ArrowUp')).toEqual({ axis: 'y', sign: 1 });
    expect(keyMove('PageDown')).toEqual({ axis: 'z', sign: -1 });
    expect(keyMove('a')).toBeNull();
  });
  it('moves one component by the step without float noise', () => {
    expect(keyValue(v3(0.2, 0, 0), { axis: 'x', sign: 1 }, 0.1)).toEqual(v3(0.3, 0, 0));
    expect(keyValue(1, { axis: 'x', sign: -1 }, 0.01)).toBe(0.99);
    // No snapping to the step's grid: −2.25 + 0.1 is −2.15, not −2.1.
    expect(keyValue(v3(-2.25, 0, 0), { axis: 'x', sign: 1 }, 0.1)).toEqual(v3(-2.15, 0, 0));
  });
  it('reads the current value a handle controls', () => {
    const hs = handlesFor(base, sceneBounds(base), v3(1, 0, 0));
    expect(currentValue(hs[0]!, base)).toEqual(base.origin);
    expect(currentValue(hs[3]!, base)).toBe(1);
  });
  it('scales the step with the scene: 0.1 for a scene of radius 5, 1e6 for 1e8', () => {
    expect(stepsFor({ center: v3(0, 0, 0), radius: 5 })).toEqual({ coarse: 0.1, fine: 0.01 });
    expect(stepsFor({ center: v3(0, 0, 0), radius: 1e8 }).coarse).toBe(1e6);
  });
  it('rounds to the step’s decimals and leaves huge values alone', () => {
    expect(roundToStep(0.1 + 0.2, 0.01)).toBe(0.3);
    expect(roundToStep(-0.001, 0.01)).toBe(0);
    expect(roundToStep(1e22 + 1, 0.1)).toBe(1e22 + 1);
  });
});

describe('sceneBounds and rayExtent', () => {
  it('covers O, the tip of D, the sphere and the markers', () => {
    const b = sceneBounds(base);
    for (const p of [base.origin, v3(0, 0, 4), v3(0, 0, -1), v3(1, 0, 0), v3(0, 1, 0)])
      expect(len(sub(p, b.center))).toBeLessThanOrEqual(b.radius + 1e-12);
  });
  it('scales a transformed sphere by the matrix', () => {
    const m: ViewModel = { ...base, matrix: [3, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 10, 0, 0, 1] };
    const b = sceneBounds(m);
    expect(len(sub(v3(13, 0, 0), b.center))).toBeLessThanOrEqual(b.radius + 1e-9);
    expect(transformPoint(m.matrix!, v3(1, 0, 0))).toEqual(v3(13, 0, 0));
  });
  it('draws the ray far enough to cross the whole scene', () => {
    const b = sceneBounds(base);
    const { tBack, tFar } = rayExtent(base, b);
    const far = add(base.origin, scale(base.direction, tFar));
    expect(len(sub(far, b.center))).toBeGreaterThan(b.radius);
    expect(tBack).toBeGreaterThan(0);
  });
  it('stays finite for a zero direction or non-finite points', () => {
    const m: ViewModel = { ...base, direction: v3(0, 0, 0), origin: v3(NaN, 0, 0) };
    const b = sceneBounds(m);
    expect(Number.isFinite(b.radius) && b.radius > 0).toBe(true);
    expect(rayExtent(m, b)).toEqual({ tBack: 0, tFar: 0 });
  });
});

describe('anyPerpendicular and pickNearest', () => {
  it(`is unit and perpendicular (seed ${seed})`, () => {
    fc.assert(
      fc.property(nonZero, (p) => {
        const q = anyPerpendicular(p)!;
        expect(len(q)).toBeCloseTo(1, 12);
        expect(Math.abs(dot(p, q))).toBeLessThan(1e-12 * len(p));
      }),
      { seed, numRuns: 300 },
    );
  });
  it('picks the nearest visible point within the radius', () => {
    const pts = [
      { x: 10, y: 10, visible: true },
      { x: 14, y: 10, visible: true },
      { x: 12, y: 10, visible: false },
    ];
    expect(pickNearest(pts, 13, 10, 8)).toBe(1);
    expect(pickNearest(pts, 100, 100, 8)).toBe(-1);
  });
});
