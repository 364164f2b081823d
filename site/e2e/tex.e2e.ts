// Every derivation line is TeX built from formatted numbers; KaTeX must typeset every one of
// them for every scene the page accepts — tiny, huge, negative and scientific numbers included.
// (A line KaTeX rejects is shown as raw TeX source with the class tex-error.)
import { beforeAll, describe, expect, test } from 'vitest';
import fc from 'fast-check';
import type { Scene } from '../src/state/scene';
import { encodeScene } from '../src/state/url';
import { allProblems, texErrors, useSession } from './harness';
import { sceneArb, sceneWith } from './arbitraries';

// A new seed each run, printed below; E2E_SEED=<n> replays one. (Seed 1850611136 found the
// plane view that drew no handles for a subnormal plane normal: fixed in the view's units.)
const SEED = Number(process.env.E2E_SEED ?? Math.floor(Math.random() * 2 ** 31));

const session = useSession();

beforeAll(() => {
  console.log(`tex.e2e.ts: fast-check seed ${SEED} (rerun with E2E_SEED=${SEED})`);
});

/** The TeX lines KaTeX rejected for this scene, loaded from its link. */
async function errorsFor(scene: Scene): Promise<string[]> {
  const o = await session.open({ hash: encodeScene(scene) });
  try {
    const errors = await texErrors(o.page);
    expect(allProblems(o.problems)).toEqual([]);
    return errors;
  } finally {
    await o.close();
  }
}

describe('every derivation line typesets, with no page error', () => {
  test('in the default scene', async () => {
    expect(await errorsFor(sceneWith())).toEqual([]);
  });

  // A number in scientific form (|x| < 1e-4 or |x| ≥ 1e6) that the derivation squares: the
  // line must read (m × 10^{e})^2, not m × 10^{e}^2 (a double superscript KaTeX rejects).
  test.each([
    ['a small radius', sceneWith(['sphere.radius', 1e-5])],
    ['a large radius', sceneWith(['sphere.radius', 1e6])],
    [
      'a large b (far origin)',
      sceneWith(
        ['ray.origin', { x: -1e6, y: 1e6, z: 5e5 }],
        ['ray.direction', { x: -3, y: 1, z: 2 }],
      ),
    ],
    [
      'tiny coordinates',
      sceneWith(
        ['ray.origin', { x: -3e-7, y: 2e-7, z: 0 }],
        ['plane.normal', { x: 0, y: 1e-9, z: 0 }],
      ),
    ],
    // Found by the random sweep below: a range of subnormal numbers (tMin > tMax).
    ['a subnormal range', sceneWith(['range.tMin', 9.4e-323], ['range.tMax', 6.4e-323])],
  ])('with %s', async (_what, scene) => {
    expect(await errorsFor(scene)).toEqual([]);
  });

  test('for random scenes inside every documented range', async () => {
    const failures: string[] = [];
    for (const scene of fc.sample(sceneArb, { seed: SEED, numRuns: 5 })) {
      const errors = await errorsFor(scene);
      if (errors.length) failures.push(`#${encodeScene(scene)}: ${errors.join(' | ')}`);
    }
    expect(failures).toEqual([]);
  });
});
