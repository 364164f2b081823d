import { describe, expect, it } from 'vitest';
import {
  intersectRayPlane,
  intersectRaySphere,
  intersectRayTransformedPlane,
  intersectRayTransformedSphere,
  mat4Compose,
  sphereSteps,
  sphereVariant,
  type Intersection,
} from 'rayhit';
import { PRESETS, type Preset } from './presets';
import { checkScene } from './scene';
import { decodeScene, encodeScene } from './url';
import { precisionScene } from './precision';
import { UNIT_SPHERE } from '../derivation/transform';

function decide(p: Preset): Intersection {
  const s = p.scene;
  const m = mat4Compose(s.transform.translate, s.transform.rotate, s.transform.scale);
  switch (p.primitive) {
    case 'plane':
      return intersectRayPlane(s.ray, s.plane, s.range);
    case 'sphere':
      return intersectRaySphere(s.ray, s.sphere, s.range);
    case 'transformed-plane':
      return intersectRayTransformedPlane(s.ray, s.plane, m, s.range);
    case 'transformed-sphere':
      return intersectRayTransformedSphere(s.ray, UNIT_SPHERE, m, s.range);
    case 'precision': {
      const ps = precisionScene(s)!;
      return intersectRaySphere(ps.ray, ps.sphere, ps.range);
    }
  }
}

describe('presets', () => {
  it('have unique ids and cover every reason', () => {
    expect(new Set(PRESETS.map((p) => p.id)).size).toBe(PRESETS.length);
    const reasons = new Set(PRESETS.map((p) => p.reason));
    for (const r of [
      'hit',
      'parallel',
      'in-plane',
      'no-real-roots',
      'behind',
      'beyond',
      'invalid-input',
    ]) {
      expect(reasons.has(r as Preset['reason']), r).toBe(true);
    }
  });

  for (const p of PRESETS) {
    it(`${p.id}: the library's result is the case the preset claims (${p.reason})`, () => {
      expect(checkScene(p.scene)).toBeNull();
      const r = decide(p);
      expect(r.hit ? 'hit' : r.reason).toBe(p.reason);
      if (p.frontFace !== undefined) expect(r.hit && r.frontFace).toBe(p.frontFace);
      if (p.chosen)
        expect(sphereSteps(p.scene.ray, p.scene.sphere, p.scene.range).chosen).toBe(p.chosen);
      const back = decodeScene('#' + encodeScene(p.scene));
      expect(back.error).toBeNull();
      expect(back.scene).toEqual(p.scene);
    });
  }

  it('sphere-tangent has a zero discriminant, plane-near-parallel a far finite hit', () => {
    const tangent = PRESETS.find((p) => p.id === 'sphere-tangent')!.scene;
    const st = sphereSteps(tangent.ray, tangent.sphere, tangent.range);
    expect(st.disc).toBe(0);
    expect(st.t0).toBe(st.t1);
    const near = PRESETS.find((p) => p.id === 'plane-near-parallel')!.scene;
    const r = intersectRayPlane(near.ray, near.plane, near.range);
    expect(r.hit && r.t).toBeGreaterThan(1e5);
  });

  it('float32-failure and float64-false-miss: the textbook formula fails where RTG is right', () => {
    const ps = precisionScene(PRESETS.find((p) => p.id === 'float32-failure')!.scene)!;
    const exact = intersectRaySphere(ps.ray, ps.sphere, ps.range);
    expect(exact.hit).toBe(true);
    if (!exact.hit) return;
    const tb = sphereVariant('textbook', 'f32', ps.ray, ps.sphere, ps.range);
    const rtg = sphereVariant('rtg', 'f32', ps.ray, ps.sphere, ps.range);
    expect(rtg.hit).toBe(true);
    // float32 ulp at t ≈ 4096 is 2^-11; RTG stays within a few, the textbook is far off or misses.
    expect(Math.abs(rtg.t - exact.t)).toBeLessThan(64 * 2 ** -11);
    expect(!tb.hit || Math.abs(tb.t - exact.t) > 64 * 2 ** -11).toBe(true);
    console.log(
      `float32 at 4096 radii: exact t ${exact.t}, rtg ${rtg.t}, textbook ${tb.hit ? tb.t : tb.reason}`,
    );
  });
});
