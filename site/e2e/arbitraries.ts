// fast-check arbitraries shared by the URL and TeX tests: scenes the page can hold.
import fc from 'fast-check';
import {
  DEFAULT_SCENE,
  NUM_PATHS,
  NUM_SPECS,
  VEC_PATHS,
  VEC_SPECS,
  applySet,
  type Path,
  type Scene,
  type Spec,
} from '../src/state/scene';

/** The default scene with these changes, through the page's validated setter. */
export function sceneWith(...changes: ReadonlyArray<readonly [Path, unknown]>): Scene {
  let s = DEFAULT_SCENE;
  for (const [p, v] of changes) {
    const r = applySet(s, p, v);
    if (!r.ok) throw new Error(r.error);
    s = r.scene;
  }
  return s;
}

/** A number inside a field's documented range: anywhere, near zero, or a small integer. */
export function specNumber(spec: Spec): fc.Arbitrary<number> {
  const inRange = fc.double({ min: spec.min, max: spec.max, noNaN: true });
  const small = fc.double({ min: -1, max: 1, noNaN: true }).filter((x) => x >= spec.min);
  const exact = fc.integer({
    min: Math.ceil(Math.max(spec.min, -1e4)),
    max: Math.floor(Math.min(spec.max, 1e4)),
  });
  const parts = [inRange, small, exact];
  return spec.allowInfinity ? fc.oneof(...parts, fc.constant(Infinity)) : fc.oneof(...parts);
}

/** Any scene the page can hold: every field inside its documented range. */
export const sceneArb: fc.Arbitrary<Scene> = fc
  .tuple(
    fc.tuple(...VEC_PATHS.map((p) => fc.tuple(...[0, 1, 2].map(() => specNumber(VEC_SPECS[p]))))),
    fc.tuple(...NUM_PATHS.map((p) => specNumber(NUM_SPECS[p]))),
  )
  .map(([vecs, nums]) =>
    sceneWith(
      ...VEC_PATHS.map((p, i) => [p, { x: vecs[i]![0], y: vecs[i]![1], z: vecs[i]![2] }] as const),
      ...NUM_PATHS.map((p, i) => [p, nums[i]] as const),
    ),
  );
