// ViewModels of the plane, sphere and geometric sections (see views.ts for why they are apart).
import { at, type Intersection } from 'rayhit';
import type { Marker, ViewModel } from '../views/types';
import type { SceneParts } from '../state/scene';
import type { PlaneInput } from './plane';
import type { SphereInput } from './sphere';
import type { GeometricDerivation } from './geometric';
import type { PlaneDerivation } from './plane';
import type { SphereDerivation } from './sphere';
import { base } from './views';
import { times2 } from './scaled';

function hitMarker(r: Intersection, label: string): Marker[] {
  return r.hit ? [{ t: r.t, point: r.point, label, kind: 'hit', normal: r.normal }] : [];
}

export function planeView(scene: PlaneInput, d: PlaneDerivation): ViewModel {
  const s = d.solved;
  const markers: Marker[] = hitMarker(s.result, 'hit');
  if (!s.result.hit && (s.case === 'behind' || s.case === 'beyond') && Number.isFinite(s.tRaw)) {
    markers.push({
      t: s.tRaw,
      point: at(scene.ray.origin, scene.ray.direction, s.tRaw),
      label: s.case,
      kind: 'miss',
    });
  }
  return { ...base(scene, 'plane'), plane: scene.plane, markers, caseName: s.case };
}

export function sphereView(scene: SphereInput, d: SphereDerivation): ViewModel {
  const s = d.solved;
  const markers: Marker[] = [];
  if (s.valid && s.discSign >= 0) {
    const roots: ['t0' | 't1', number, string][] = [
      ['t0', s.t0, s.t0 === s.t1 ? 'tangent' : 'entry'],
      ['t1', s.t1, 'exit'],
    ];
    for (const [name, t, label] of roots) {
      if (name === 't1' && s.t0 === s.t1) continue;
      const chosen = s.chosen === name && s.result.hit;
      markers.push({
        t,
        point:
          chosen && s.result.hit ? s.result.point : at(scene.ray.origin, scene.ray.direction, t),
        label: chosen ? `hit (${label})` : label,
        kind: chosen ? 'hit' : 'root',
        ...(chosen && s.result.hit ? { normal: s.result.normal } : {}),
      });
    }
  }
  return { ...base(scene, 'sphere'), sphere: scene.sphere, markers, caseName: s.case };
}

export function geometricView(
  scene: SphereInput,
  g: GeometricDerivation,
  d: SphereDerivation,
): ViewModel {
  return {
    ...sphereView(scene, d),
    kind: 'geometric',
    geometric: { tca: g.tca, closest: g.closest, halfChord: g.halfChord },
  };
}

/** What the f(t) plot draws: the library's a, b, c and roots, or, scaled, its ã, b̃, c̃ and t̃. */
export interface FtPlotInput {
  a: number;
  b: number;
  c: number;
  roots: number[];
  tMin: number;
  tMax: number;
  chosen: number | null;
  /** Set for the scaled problem: t = 2^scaledBy·t̃, and every t above is a t̃. */
  scaledBy?: number;
}

/**
 * The f(t) plot's input. When the library scaled, a, b and c at your scale are 0 or ∞ as doubles
 * and the curve would be meaningless: the plot is of f̃(t̃), which has the same roots (t̃ = 2^−k·t)
 * and the same sign everywhere (f(t) = f̃(t̃)/2^(2·scaleL)).
 */
export function ftPlotOf(scene: SceneParts<'range'>, d: SphereDerivation): FtPlotInput {
  const s = d.solved;
  const z = s.scaled;
  const chosenRoot = (t0: number, t1: number): number | null =>
    !s.result.hit ? null : s.chosen === 't0' ? t0 : s.chosen === 't1' ? t1 : null;
  const { tMin, tMax } = scene.range;
  if (z === null) {
    return {
      a: s.a,
      b: s.b,
      c: s.c,
      roots: s.valid && s.disc >= 0 ? [s.t0, s.t1] : [],
      tMin,
      tMax,
      chosen: s.result.hit ? s.result.t : null,
    };
  }
  return {
    a: z.a,
    b: z.b,
    c: z.c,
    roots: z.disc >= 0 ? [z.t0, z.t1] : [],
    tMin: times2(tMin, -z.tExp),
    tMax: times2(tMax, -z.tExp),
    chosen: chosenRoot(z.t0, z.t1),
    scaledBy: z.tExp,
  };
}
