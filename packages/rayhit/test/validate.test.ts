import { describe, expect, it } from 'vitest';
import { plane, range, ray, sphere, vec3 } from '../src/index.js';

describe('validating factories', () => {
  it('return plain copies of valid input', () => {
    const o = { x: 1, y: 2, z: 3 };
    const r = ray(o, { x: 0, y: 0, z: 2 });
    expect(r).toEqual({ origin: { x: 1, y: 2, z: 3 }, direction: { x: 0, y: 0, z: 2 } });
    expect(r.origin).not.toBe(o);
    expect(sphere({ x: 0, y: 0, z: 0 }, 2).radius).toBe(2);
    expect(plane({ x: 0, y: 0, z: 0 }, { x: 0, y: 1, z: 0 }).normal.y).toBe(1);
    expect(range()).toEqual({ tMin: 0, tMax: Infinity });
  });

  it('throw a RangeError that names the field and the value', () => {
    expect(() => vec3(1, NaN, 0, 'center')).toThrow(RangeError);
    expect(() => vec3(1, NaN, 0, 'center')).toThrow(/center\.y.*NaN/);
    expect(() => ray({ x: 0, y: 0, z: 0 }, { x: 0, y: 0, z: 0 })).toThrow(/direction/);
    expect(() => ray({ x: Infinity, y: 0, z: 0 }, { x: 1, y: 0, z: 0 })).toThrow(
      /origin\.x.*Infinity/,
    );
    expect(() => plane({ x: 0, y: 0, z: 0 }, { x: 0, y: 0, z: 0 })).toThrow(/normal/);
    expect(() => sphere({ x: 0, y: 0, z: 0 }, 0)).toThrow(/radius.*0/);
    expect(() => sphere({ x: 0, y: 0, z: 0 }, -1)).toThrow(/radius/);
    expect(() => range(2, 1)).toThrow(/tMin/);
    expect(() => range(NaN)).toThrow(/tMin.*NaN/);
    expect(() => range(0, NaN)).toThrow(/tMax/);
    expect(() => ray(null as never, { x: 1, y: 0, z: 0 })).toThrow(/origin/);
  });
});
