// ViewModels of the plane, sphere and geometric sections (see views.ts for why they are apart).
import { at, type Intersection } from 'rayhit';
import type { Marker, ViewModel } from '../views/types';
import type { Scene } from '../state/scene';
import type { GeometricDerivation } from './geometric';
import type { PlaneDerivation } from './plane';
import type { SphereDerivation } from './sphere';
import { base } from './views';

function hitMarker(r: Intersection, label: string): Marker[] {
  return r.hit ? [{ t: r.t, point: r.point, label, kind: 'hit', normal: r.normal }] : [];
}

export function planeView(scene: Scene, d: PlaneDerivation): ViewModel {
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

export function sphereView(scene: Scene, d: SphereDerivation): ViewModel {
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
  scene: Scene,
  g: GeometricDerivation,
  d: SphereDerivation,
): ViewModel {
  return {
    ...sphereView(scene, d),
    kind: 'geometric',
    geometric: { tca: g.tca, closest: g.closest, halfChord: g.halfChord },
  };
}
