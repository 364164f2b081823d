import { describe, expect, it } from 'vitest';
import { DEFAULT_SCENE, NUM_SPECS, VEC_SPECS, applySet, checkScene, parseFieldText } from './scene';

describe('validated setter', () => {
  it('sets a vector, a component and a number, returning a new scene', () => {
    const a = applySet(DEFAULT_SCENE, 'ray.origin', { x: 1, y: 2, z: 3 });
    expect(a).toEqual({ ok: true, scene: expect.anything() });
    if (!a.ok) return;
    expect(a.scene.ray.origin).toEqual({ x: 1, y: 2, z: 3 });
    expect(DEFAULT_SCENE.ray.origin).toEqual({ x: -3, y: 2, z: 0.5 });
    const b = applySet(a.scene, 'ray.origin.y', -7);
    expect(b.ok && b.scene.ray.origin).toEqual({ x: 1, y: -7, z: 3 });
    const c = applySet(DEFAULT_SCENE, 'sphere.radius', 2.5);
    expect(c.ok && c.scene.sphere.radius).toBe(2.5);
  });

  it('allows +∞ for tMax only', () => {
    expect(applySet(DEFAULT_SCENE, 'range.tMax', Infinity).ok).toBe(true);
    expect(applySet(DEFAULT_SCENE, 'range.tMax', -Infinity)).toEqual({
      ok: false,
      error: 'tMax may be +∞ but not −∞',
    });
    expect(applySet(DEFAULT_SCENE, 'range.tMin', Infinity)).toEqual({
      ok: false,
      error: 'tMin must be finite',
    });
  });

  it('refuses NaN, non-numbers, out-of-range values and unknown paths with a message naming the field', () => {
    expect(applySet(DEFAULT_SCENE, 'sphere.radius', NaN)).toEqual({
      ok: false,
      error: 'r must be a number',
    });
    expect(applySet(DEFAULT_SCENE, 'sphere.radius', '2')).toEqual({
      ok: false,
      error: 'r must be a number',
    });
    expect(applySet(DEFAULT_SCENE, 'sphere.radius', -1)).toEqual({
      ok: false,
      error: 'r must be between 0 and 1e6',
    });
    expect(applySet(DEFAULT_SCENE, 'precision.distance', 0.5)).toEqual({
      ok: false,
      error: 'distance must be between 1 and 1e8',
    });
    expect(applySet(DEFAULT_SCENE, 'ray.direction', { x: 1, y: NaN, z: 0 })).toEqual({
      ok: false,
      error: 'D.y must be a number',
    });
    expect(applySet(DEFAULT_SCENE, 'ray.direction.w', 1)).toEqual({
      ok: false,
      error: 'unknown field "ray.direction.w"',
    });
    expect(applySet(DEFAULT_SCENE, '__proto__', 1).ok).toBe(false);
    expect(applySet(DEFAULT_SCENE, 'ray.origin', null).ok).toBe(false);
  });

  it('reads only own x, y, z of a proposed vector, never inherited or extra keys', () => {
    const proto = { x: 1, y: 2, z: 3 };
    expect(applySet(DEFAULT_SCENE, 'ray.origin', Object.create(proto)).ok).toBe(false);
    const r = applySet(DEFAULT_SCENE, 'ray.origin', { x: 1, y: 2, z: 3, evil: 'x' });
    expect(r.ok && Object.keys(r.scene.ray.origin)).toEqual(['x', 'y', 'z']);
  });

  it('accepts a whole valid scene and finds the bad field of an invalid one', () => {
    expect(checkScene(DEFAULT_SCENE)).toBeNull();
    expect(checkScene({ ...DEFAULT_SCENE, tProbe: Infinity })).toBe('t must be finite');
  });
});

describe('number field text', () => {
  const r = NUM_SPECS['sphere.radius'];
  it('parses decimals, exponents and a leading minus sign', () => {
    expect(parseFieldText(' 1.5 ', r)).toEqual({ ok: true, value: 1.5 });
    expect(parseFieldText('.5', r)).toEqual({ ok: true, value: 0.5 });
    expect(parseFieldText('2e3', r)).toEqual({ ok: true, value: 2000 });
    expect(parseFieldText('\u22122', VEC_SPECS['ray.origin'], 'O.x')).toEqual({
      ok: true,
      value: -2,
    });
    expect(parseFieldText('∞', NUM_SPECS['range.tMax'])).toEqual({ ok: true, value: Infinity });
    expect(parseFieldText('inf', NUM_SPECS['range.tMax'])).toEqual({ ok: true, value: Infinity });
  });
  it('explains empty, comma, hex, NaN, overflow and out-of-range text', () => {
    expect(parseFieldText('', r)).toEqual({ ok: false, error: 'r: enter a number' });
    expect(parseFieldText('1,5', r)).toEqual({
      ok: false,
      error: 'r: use a point, not a comma (1.5)',
    });
    expect(parseFieldText('0x10', r)).toEqual({ ok: false, error: 'r: write decimals, not hex' });
    expect(parseFieldText('NaN', r)).toEqual({ ok: false, error: 'r: "NaN" is not a number' });
    expect(parseFieldText('1e999', NUM_SPECS['range.tMax'])).toEqual({
      ok: false,
      error: 'tMax: too large to be a number here',
    });
    expect(parseFieldText('∞', r)).toEqual({ ok: false, error: 'r: "∞" is not a number' });
    expect(parseFieldText('-2', r)).toEqual({ ok: false, error: 'r must be between 0 and 1e6' });
  });
});
