import { describe, expect, it } from 'vitest';
import { presetById } from '../state/presets';
import { DEFAULT_SCENE } from '../state/scene';
import { geometricDerivation } from './geometric';
import { planeDerivation } from './plane';
import { rayDerivation } from './ray';
import { sphereDerivation } from './sphere';
import { transformDerivation } from './transform';
import { ftPlotOf, geometricView, planeView, sphereView } from './shapeViews';
import { times2 } from './scaled';
import { decodeScene } from '../state/url';
import { marksOf, rayView } from './views';
import { transformView } from './transformView';

const scene = (id: string) => presetById(id)!.scene;

describe('view models', () => {
  it('mark the entry as the hit and the exit as a root for two roots ahead', () => {
    const m = sphereView(DEFAULT_SCENE, sphereDerivation(DEFAULT_SCENE));
    expect(m.markers.map((x) => [x.t, x.kind, x.label])).toEqual([
      [2, 'hit', 'hit (entry)'],
      [3.6, 'root', 'exit'],
    ]);
    // the library's unit normal, exact to rounding (it is computed, not looked up)
    const n = m.markers[0]?.normal;
    expect(n?.x).toBeCloseTo(-1, 14);
    expect(n?.y).toBeCloseTo(0, 14);
    expect(n?.z).toBeCloseTo(0, 14);
    expect(m.caseName).toBe('hit');
  });

  it('mark the exit as the hit when the origin is inside, and nothing on a miss', () => {
    const s = scene('sphere-inside');
    const m = sphereView(s, sphereDerivation(s));
    expect(m.markers.find((x) => x.kind === 'hit')?.label).toBe('hit (exit)');
    const miss = scene('sphere-miss');
    expect(sphereView(miss, sphereDerivation(miss)).markers).toEqual([]);
  });

  it('draw a behind plane at its negative t as a miss, and list the unchecked quotient', () => {
    const s = scene('plane-behind');
    const d = planeDerivation(s);
    const m = planeView(s, d);
    expect(m.caseName).toBe('behind');
    expect(m.markers).toHaveLength(1);
    expect(m.markers[0]?.kind).toBe('miss');
    expect(m.markers[0]?.t).toBeCloseTo(-7 / 3, 12);
    const par = scene('plane-parallel');
    const dp = planeDerivation(par);
    const marks = marksOf(planeView(par, dp), dp.solved.tRaw);
    expect(marks).toEqual([{ t: -Infinity, label: 'unchecked n·(P₀−O)/(n·D)', kind: 'miss' }]);
  });

  it('carry the geometric overlay and the transform with its wrong normal', () => {
    const g = geometricView(
      DEFAULT_SCENE,
      geometricDerivation(DEFAULT_SCENE),
      sphereDerivation(DEFAULT_SCENE),
    );
    expect(g.kind).toBe('geometric');
    expect(g.geometric?.tca).toBeCloseTo(2.8, 12);
    expect(g.geometric?.halfChord).toBeCloseTo(0.8, 12);
    const t = transformView(DEFAULT_SCENE, transformDerivation(DEFAULT_SCENE));
    expect(t.matrix).toHaveLength(16);
    expect(t.markers.map((x) => x.label)).toEqual([
      'plane hit',
      'M·n (wrong)',
      'ellipsoid hit',
      'M·n (wrong)',
    ]);
    const r = rayView(DEFAULT_SCENE, rayDerivation(DEFAULT_SCENE).probe);
    expect(r.markers[0]).toEqual({
      t: 1.5,
      point: { x: -1.5, y: 1.25, z: 0.5 },
      label: 't = 1.5',
      kind: 'probe',
    });
  });
});

describe('the f(t) plot input', () => {
  const tiny = decodeScene(
    'o=-3e-160,2e-160,5e-161&d=1e-160,-5e-161,2.5e-161&c=0,1e-160,5e-161&r=1e-160',
  ).scene;

  it('is the library a, b, c, roots and hit t for an ordinary scene', () => {
    const d = sphereDerivation(DEFAULT_SCENE);
    const p = ftPlotOf(DEFAULT_SCENE, d);
    expect(p).toEqual({
      a: d.solved.a,
      b: d.solved.b,
      c: d.solved.c,
      roots: [d.solved.t0, d.solved.t1],
      tMin: 0,
      tMax: Infinity,
      chosen: 2,
    });
  });

  it('has no roots and no chosen root on a miss', () => {
    const miss = scene('sphere-miss');
    const p = ftPlotOf(miss, sphereDerivation(miss));
    expect(p.roots).toEqual([]);
    expect(p.chosen).toBeNull();
  });

  it('is the scaled problem at 1e-160, whose roots map back to the library t exactly', () => {
    const d = sphereDerivation(tiny);
    const s = d.solved;
    expect(s.scaled).not.toBeNull();
    // at your scale the coefficients are 0 as doubles; the plot must not use them
    expect(s.a).toBe(0);
    const p = ftPlotOf(tiny, d);
    const k = p.scaledBy!;
    expect(k).toBe(s.scaled!.tExp);
    for (const x of [p.a, p.b, p.c]) expect(Number.isFinite(x) && x !== 0).toBe(true);
    expect(p.roots.map((t) => times2(t, k))).toEqual([s.t0, s.t1]);
    expect(s.result.hit).toBe(true);
    expect(times2(p.chosen!, k)).toBe(s.result.hit ? s.result.t : NaN);
    expect([p.tMin, p.tMax]).toEqual([0, Infinity]);
  });
});
