import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { PerspectiveCamera, Vector3 } from 'three';
import { intersectRayPlane, type Vec3 } from '../../../packages/rayhit/src/index';
import {
  add,
  anyPerpendicular,
  clipPlanes,
  closestTOnLine,
  cross,
  currentValue,
  dot,
  dragValue,
  framingDistance,
  fromView,
  handlesFor,
  keyMove,
  keyValue,
  len,
  normalize,
  onDragPlane,
  pickNearest,
  rayExtent,
  roundToStep,
  scale,
  sceneBounds,
  stepsFor,
  sub,
  toView,
  toViewBounds,
  toViewModel,
  transformPoint,
  v3,
  viewRay,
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
    const { back, far, tBack, tFar } = rayExtent(base.origin, len(base.direction), b);
    const end = add(base.origin, scale(base.direction, tFar));
    expect(len(sub(end, b.center))).toBeGreaterThan(b.radius);
    expect(tBack).toBeGreaterThan(0);
    expect(far).toBe(tFar * len(base.direction));
    expect(back).toBeCloseTo(0.6 * far, 12);
  });
  it('stays finite for a zero direction or non-finite points', () => {
    const m: ViewModel = { ...base, direction: v3(0, 0, 0), origin: v3(NaN, 0, 0) };
    const b = sceneBounds(m);
    expect(Number.isFinite(b.radius) && b.radius > 0).toBe(true);
    expect(rayExtent(m.origin, len(m.direction), b)).toEqual({
      back: 0,
      far: 0,
      tBack: 0,
      tFar: 0,
    });
  });
  it('draws a ray whose t does not reach across the scene, with no t at its ends', () => {
    // |D| = 5e-324 in a scene of radius 1: the far end would be t ≈ 4e323, past MAX_VALUE.
    const r = rayExtent(v3(0, 0, 0), Number.MIN_VALUE, { center: v3(0, 0, 0), radius: 1 });
    expect(r.far).toBeCloseTo(1.15, 12);
    expect(r.tFar).toBe(Infinity);
  });
  it('covers a scene spanning ±Number.MAX_VALUE with a finite radius', () => {
    const M = Number.MAX_VALUE;
    const m: ViewModel = {
      ...base,
      origin: v3(-M, -M, 0),
      direction: v3(1, 1, 0),
      sphere: { center: v3(M, M, 0), radius: 1 },
      markers: [],
    };
    const b = sceneBounds(m);
    expect(b.radius).toBe(M);
    expect(b.center).toEqual(v3(0, 0, 0));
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

/** The plane section's model for a scene, its marker from the library (as the section does). */
function planeModel(o: Vec3, d: Vec3, p: Vec3, n: Vec3): ViewModel {
  const r = intersectRayPlane({ origin: o, direction: d }, { point: p, normal: n });
  return {
    kind: 'plane',
    origin: o,
    direction: d,
    tMin: 0,
    tMax: Infinity,
    plane: { point: p, normal: n },
    markers: r.hit ? [{ t: r.t, point: r.point, label: 'hit', kind: 'hit', normal: r.normal }] : [],
    caseName: r.hit ? 'hit' : r.reason,
  };
}

/**
 * Where the 3D view's camera puts each handle, in normalised device coordinates: the model is
 * mapped to view units, framed as SceneRenderer.frame does, and projected by three.js.
 */
function handleNdc(model: ViewModel, aspect = 4 / 3): Array<{ id: string; p: Vector3 }> {
  const wb = sceneBounds(model);
  const vm = toViewModel(model, wb);
  const b = toViewBounds(wb, wb);
  const cam = new PerspectiveCamera(40, aspect);
  const dist = framingDistance(b, 40, aspect);
  const dir = new Vector3(0.85, 0.55, 1.45).normalize();
  const c = new Vector3(b.center.x, b.center.y, b.center.z);
  cam.position.copy(c).addScaledVector(dir, dist);
  cam.lookAt(c);
  Object.assign(cam, clipPlanes(dist, b.radius));
  cam.updateProjectionMatrix();
  cam.updateMatrixWorld();
  const right = new Vector3().crossVectors(cam.getWorldDirection(new Vector3()), cam.up);
  return handlesFor(vm, b, v3(right.x, right.y, right.z)).map((h) => ({
    id: h.id,
    p: new Vector3(h.point.x, h.point.y, h.point.z).project(cam),
  }));
}

/** A handle three.js draws and the label layer shows: finite, in front of the camera, on screen. */
const onScreen = (p: Vector3, slack = 1): boolean =>
  Number.isFinite(p.x) &&
  Number.isFinite(p.y) &&
  p.z > -1 &&
  p.z < 1 &&
  Math.abs(p.x) <= slack &&
  Math.abs(p.y) <= slack;

describe('the view frame (scenes of any magnitude are drawn in units near 1)', () => {
  // Regression: urls.e2e.ts seed 1850611136. A subnormal plane normal puts the hit near 1e201;
  // framed in world units, near·far overflowed the projection and no handle label was drawn.
  it('frames the subnormal-normal plane scene of seed 1850611136 with every handle on screen', () => {
    const m = planeModel(
      v3(8.227601955695333e-237, -1.5e-323, 9992),
      v3(9271, -9992, 1.4899152655811837e-225),
      v3(4e-323, -3.5e-323, -5e-323),
      v3(7.4e-323, 0, -2.3492232863414e-125),
    );
    expect(m.markers[0]?.kind).toBe('hit');
    const hs = handleNdc(m);
    expect(hs.map((h) => h.id)).toEqual(['O', 'D', 'P0', 'n']);
    for (const h of hs) expect(onScreen(h.p, 1.5), `${h.id} at ${h.p.toArray()}`).toBe(true);
  });

  it('frames a scene made only of subnormal numbers', () => {
    const m = planeModel(
      v3(5e-324, 0, -1e-322),
      v3(1e-323, 5e-324, 2e-323),
      v3(0, 3e-323, 0),
      v3(0, 1, 0),
    );
    const hs = handleNdc(m);
    expect(hs.length).toBe(4);
    for (const h of hs) expect(onScreen(h.p, 1.5), `${h.id} at ${h.p.toArray()}`).toBe(true);
  });

  it('frames a subnormal D beside an O near 1e293, where O + D rounds back to O (seed 1898502740)', () => {
    const m = planeModel(
      v3(0, -8.999999999999977e292, 0),
      v3(0, 5e-323, 0),
      v3(5e-324, -8.999999999999977e292, 0),
      v3(0, 0, 5e-324),
    );
    const hs = handleNdc(m);
    expect(hs.map((h) => h.id)).toEqual(['O', 'D', 'P0', 'n']);
    for (const h of hs.filter((h) => h.id !== 'n'))
      expect(onScreen(h.p, 1.001), `${h.id} at ${h.p.toArray()}`).toBe(true);
  });

  it(`puts O, the tip of D and P0 on screen for scenes from 1e-323 to 1e300 (seed ${seed})`, () => {
    // Each coordinate m × 10^e with its own exponent: scenes mixing subnormal and huge numbers.
    const big = fc
      .tuple(fc.double({ min: -9, max: 9, noNaN: true }), fc.integer({ min: -323, max: 300 }))
      .map(([mant, e]) => mant * 10 ** e)
      .filter(Number.isFinite);
    const p3 = fc.tuple(big, big, big).map(([x, y, z]) => v3(x, y, z));
    const nz = p3.filter((p) => len(p) > 0);
    fc.assert(
      fc.property(p3, nz, p3, nz, (o, d, p, n) => {
        const hs = handleNdc(planeModel(o, d, p, n));
        for (const h of hs) {
          if (h.id === 'n') continue; // its tip may stick out past the framed bounds
          expect(onScreen(h.p, 1.001), `${h.id} at ${h.p.toArray()}`).toBe(true);
        }
      }),
      { seed, numRuns: 400 },
    );
  });

  // Found by urls.e2e.ts seed 1850611136 too: O + D rounds to O in world units (|D| ≈ 1e-298
  // beside |O| ≈ 1e4), so the world bounds fall back to a radius of |O|/1000; in view units the
  // two differ by 1e-299, and bounds recomputed there framed the camera on nothing.
  it('frames the ray view of a D far shorter than O with O, the tip of D and the probe on screen', () => {
    const o = v3(-3.721198365414719e-118, -5434, -9993);
    const d = v3(-5.677706692752053e-306, -6e-323, 1.5955033303765473e-298);
    const m: ViewModel = {
      kind: 'ray',
      origin: o,
      direction: d,
      tMin: 0,
      tMax: Infinity,
      markers: [{ t: -9, point: o, label: 't = -9', kind: 'probe' }],
      caseName: 'behind the origin',
    };
    const hs = handleNdc(m);
    expect(hs.map((h) => h.id)).toEqual(['O', 'D', 'probe']);
    for (const h of hs) expect(onScreen(h.p, 1.001), `${h.id} at ${h.p.toArray()}`).toBe(true);
    expect(toViewBounds(sceneBounds(m), sceneBounds(m))).toEqual({
      center: v3(0, 0, 0),
      radius: 1,
    });
  });

  it('maps points into view units and back', () => {
    const f = { center: v3(1e300, -1e300, 5), radius: 1e300 };
    const p = v3(2e300, 0, 5);
    expect(toView(p, f)).toEqual(v3(1, 1, 0));
    expect(fromView(toView(p, f), f)).toEqual(p);
    // x − c overflows here; the halves do not.
    const M = Number.MAX_VALUE;
    expect(toView(v3(M, 0, 0), { center: v3(-M, 0, 0), radius: M }).x).toBe(2);
    const tiny = { center: v3(0, 0, 0), radius: 2e-323 };
    expect(toView(v3(1e-323, -2e-323, 0), tiny)).toEqual(v3(0.5, -1, 0));
  });

  it('keeps the ray and its t when D is far shorter than the scene', () => {
    const f = { center: v3(0, 0, 0), radius: 1e4 };
    const { u, perT } = viewRay(v3(5e-324, 0, 0), f);
    expect(u).toEqual(v3(1, 0, 0));
    expect(perT).toBe(Number.MIN_VALUE); // 5e-328 underflows; kept at the least positive
    const r = viewRay(v3(0, 3e-4, 4e-4), f);
    expect(r.u).toEqual(v3(0, 0.6, 0.8));
    expect(r.perT).toBeCloseTo(5e-8, 20);
  });

  it('places an ellipsoid by the object-to-view matrix', () => {
    const m: ViewModel = {
      ...base,
      kind: 'transform',
      matrix: [2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 100, 200, 300, 1],
    };
    const f = { center: v3(100, 200, 300), radius: 10 };
    const vm = toViewModel(m, f);
    for (const q of [v3(1, 0, 0), v3(0, -1, 0), v3(0.3, 0.2, 0.1)]) {
      const w = transformPoint(m.matrix!, q);
      const v = transformPoint(vm.matrix!, q);
      const want = toView(w, f);
      expect(v.x).toBeCloseTo(want.x, 12);
      expect(v.y).toBeCloseTo(want.y, 12);
      expect(v.z).toBeCloseTo(want.z, 12);
    }
  });
});

describe('normalize', () => {
  it('returns a unit vector for a subnormal one (1 / |p| would overflow)', () => {
    expect(normalize(v3(3e-323, 0, 0))).toEqual(v3(1, 0, 0));
    const u = normalize(v3(-2e-323, 0, 2e-323))!;
    expect(len(u)).toBeCloseTo(1, 15);
    expect(normalize(v3(0, 0, 0))).toBeNull();
    expect(normalize(v3(Infinity, 0, 0))).toBeNull();
  });
});
