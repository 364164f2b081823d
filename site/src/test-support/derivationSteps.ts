// Every derivation step the page can show, over the default scene and every preset: the one
// enumeration the TeX tests share. Only tests import this module, so the page never bundles it.
import { PRESETS } from '../state/presets';
import { DEFAULT_SCENE, type Scene } from '../state/scene';
import { decodeScene } from '../state/url';
import { rayDerivation } from '../derivation/ray';
import { planeDerivation } from '../derivation/plane';
import { transformDerivation } from '../derivation/transform';
import { sphereDerivation } from '../derivation/sphere';
import { geometricDerivation } from '../derivation/geometric';
import type { Step } from '../derivation/types';

/** The five derivations, in the article's order. */
export const DERIVATIONS = {
  ray: rayDerivation,
  plane: planeDerivation,
  transform: transformDerivation,
  sphere: sphereDerivation,
  geometric: geometricDerivation,
} as const;

// Every length near 1e-160: the library scales, and the derivations write its scaled problem.
const TINY = decodeScene(
  'o=-3e-160,2e-160,5e-161&d=1e-160,-5e-161,2.5e-161&p=0,-5e-161,0&n=2.5e-161,1e-160,5e-161&c=0,1e-160,5e-161&r=1e-160',
).scene;

/** The default scene, then each preset's, then one at 1e-160. */
export const SCENES: readonly Scene[] = [DEFAULT_SCENE, ...PRESETS.map((p) => p.scene), TINY];

function isStep(x: unknown): x is Step {
  return (
    typeof x === 'object' &&
    x !== null &&
    typeof (x as { id?: unknown }).id === 'string' &&
    typeof (x as { sym?: unknown }).sym === 'string' &&
    typeof (x as { num?: unknown }).num === 'string'
  );
}

/**
 * One sequence per step a derivation shows (named by derivation, list and step id): that step
 * in each scene that has it, in the order of `scenes`. Every list of steps (steps, origin,
 * halfB, ellipsoid …) and every single step (minTrap) counts.
 */
export function stepSequences(scenes: readonly Scene[] = SCENES): Map<string, Step[]> {
  const byStep = new Map<string, Step[]>();
  for (const [name, derive] of Object.entries(DERIVATIONS))
    for (const scene of scenes)
      for (const [field, value] of Object.entries(derive(scene)))
        for (const step of Array.isArray(value) ? (value as unknown[]) : [value]) {
          if (!isStep(step)) continue;
          const key = `${name}:${field}:${step.id}`;
          byStep.set(key, [...(byStep.get(key) ?? []), step]);
        }
  return byStep;
}

/** Every symbolic and numeric TeX line of every step, once each. */
export function texLines(scenes: readonly Scene[] = SCENES): string[] {
  const lines = new Set<string>();
  for (const seq of stepSequences(scenes).values())
    for (const step of seq) {
      lines.add(step.sym);
      lines.add(step.num);
    }
  return [...lines];
}
