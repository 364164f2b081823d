// The page builds KaTeX from the TypeScript sources it ships (site/vite.config.ts: a smaller first
// chunk); the unit tests use the package's prebuilt bundle. Both must typeset every formula the
// page can show identically: every TeX line of every derivation, for the default scene and for
// every preset, inline and in display mode, with the page's KaTeX options.
import { expect, test } from 'vitest';
import katexDist from 'katex';
import { PRESETS } from '../state/presets';
import { DEFAULT_SCENE } from '../state/scene';
import { rayDerivation } from '../derivation/ray';
import { planeDerivation } from '../derivation/plane';
import { sphereDerivation } from '../derivation/sphere';
import { geometricDerivation } from '../derivation/geometric';
import { transformDerivation } from '../derivation/transform';

type Katex = typeof katexDist;

/** KaTeX's own entry module, with the version its build would have written in. */
async function katexFromSource(): Promise<Katex> {
  const pkg = (await import('katex/package.json')) as { version: string };
  (globalThis as { __VERSION__?: string }).__VERSION__ = pkg.version;
  // A variable specifier: the type checker must not follow it into KaTeX's sources.
  const entry = 'katex/katex.ts';
  return ((await import(/* @vite-ignore */ entry)) as { default: Katex }).default;
}

/** Every step's symbolic and numeric TeX line. */
function texLines(): string[] {
  const lines = new Set<string>();
  const derivations = [
    rayDerivation,
    planeDerivation,
    sphereDerivation,
    geometricDerivation,
    transformDerivation,
  ] as const;
  for (const scene of [DEFAULT_SCENE, ...PRESETS.map((p) => p.scene)]) {
    for (const derive of derivations) {
      for (const step of derive(scene).steps) {
        lines.add(step.sym);
        lines.add(step.num);
      }
    }
  }
  return [...lines];
}

test('KaTeX built from its sources renders every derivation line as the prebuilt bundle does', async () => {
  const katexSrc = await katexFromSource();
  expect(katexSrc.version).toBe(katexDist.version);
  const lines = texLines();
  expect(lines.length).toBeGreaterThan(100);
  for (const tex of lines) {
    for (const displayMode of [false, true]) {
      const options = {
        displayMode,
        trust: false,
        strict: 'error',
        throwOnError: true,
        output: 'htmlAndMathml',
      } as const;
      const source = `\\displaystyle ${tex}`;
      expect(katexSrc.renderToString(source, options), tex).toBe(
        katexDist.renderToString(source, options),
      );
    }
  }
});
