// ViewModels for the 3D views, built only from the library's results (views draw, never solve).
// Only what the first screen (section 1) uses lives here; the plane and sphere views are in
// shapeViews.ts, so that they load with their sections instead of before the first render.
import type { TMark, V3, ViewModel } from '../views/types';
import type { SceneParts } from '../state/scene';
import { plain } from './fmt';

/** What every view model starts from: the ray and the range. */
export function base(scene: SceneParts<'ray' | 'range'>, kind: ViewModel['kind']) {
  return {
    kind,
    origin: scene.ray.origin,
    direction: scene.ray.direction,
    tMin: scene.range.tMin,
    tMax: scene.range.tMax,
  };
}

export function rayView(scene: SceneParts<'ray' | 'range' | 'tProbe'>, probe: V3): ViewModel {
  return {
    ...base(scene, 'ray'),
    markers: [
      { t: scene.tProbe, point: probe, label: `t = ${plain(scene.tProbe)}`, kind: 'probe' },
    ],
    caseName: scene.tProbe < 0 ? 'behind the origin' : 'on the ray',
  };
}

/** Marks for the t number line: the view's markers, plus (plane) the unchecked quotient. */
export function marksOf(model: ViewModel, unchecked?: number): TMark[] {
  const marks: TMark[] = model.markers
    .filter((m) => m.label !== 'M·n (wrong)')
    .map((m) => ({ t: m.t, label: m.label, kind: m.kind }));
  if (unchecked !== undefined)
    marks.push({ t: unchecked, label: 'unchecked n·(P₀−O)/(n·D)', kind: 'miss' });
  return marks;
}
