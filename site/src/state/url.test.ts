import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  AXES,
  DEFAULT_SCENE,
  NUM_PATHS,
  NUM_SPECS,
  VEC_PATHS,
  VEC_SPECS,
  checkScene,
  get,
  type Scene,
  type Spec,
  type Vec,
} from './scene';
import {
  MAX_HASH_LENGTH,
  decodeScene,
  encodeScene,
  numberToken,
  parseToken,
  sceneLink,
} from './url';

function numberIn(spec: Spec): fc.Arbitrary<number> {
  const finite = fc.double({ min: spec.min, max: spec.max, noNaN: true, noDefaultInfinity: true });
  return spec.allowInfinity ? fc.oneof(finite, fc.constant(Infinity)) : finite;
}

const vecIn = (spec: Spec) =>
  fc.record({ x: numberIn(spec), y: numberIn(spec), z: numberIn(spec) });

const sceneArb: fc.Arbitrary<Scene> = fc
  .record({
    o: vecIn(VEC_SPECS['ray.origin']),
    d: vecIn(VEC_SPECS['ray.direction']),
    p: vecIn(VEC_SPECS['plane.point']),
    n: vecIn(VEC_SPECS['plane.normal']),
    c: vecIn(VEC_SPECS['sphere.center']),
    mt: vecIn(VEC_SPECS['transform.translate']),
    mr: vecIn(VEC_SPECS['transform.rotate']),
    ms: vecIn(VEC_SPECS['transform.scale']),
    tn: numberIn(NUM_SPECS['range.tMin']),
    tx: numberIn(NUM_SPECS['range.tMax']),
    r: numberIn(NUM_SPECS['sphere.radius']),
    tp: numberIn(NUM_SPECS.tProbe),
    pd: numberIn(NUM_SPECS['precision.distance']),
    ph: numberIn(NUM_SPECS['precision.offset']),
  })
  .map((f) => ({
    ray: { origin: f.o, direction: f.d },
    range: { tMin: f.tn, tMax: f.tx },
    plane: { point: f.p, normal: f.n },
    sphere: { center: f.c, radius: f.r },
    transform: { translate: f.mt, rotate: f.mr, scale: f.ms },
    tProbe: f.tp,
    precision: { distance: f.pd, offset: f.ph },
  }));

function sameScene(a: Scene, b: Scene): boolean {
  for (const p of VEC_PATHS) {
    const x = get(a, p) as Vec;
    const y = get(b, p) as Vec;
    if (!AXES.every((k) => Object.is(x[k], y[k]))) return false;
  }
  return NUM_PATHS.every((p) => Object.is(get(a, p), get(b, p)));
}

const seed = Number(process.env.FC_SEED ?? Date.now() % 2 ** 31);

describe('URL codec', () => {
  it('writes nothing for the default scene and reads it back', () => {
    expect(encodeScene(DEFAULT_SCENE)).toBe('');
    expect(decodeScene('')).toEqual({ scene: DEFAULT_SCENE, error: null });
    expect(decodeScene('#')).toEqual({ scene: DEFAULT_SCENE, error: null });
  });

  it('round-trips every double of every field exactly (property)', () => {
    console.log(`url round-trip property: seed ${seed} (rerun with FC_SEED=${seed})`);
    let longest = 0;
    fc.assert(
      fc.property(sceneArb, (scene) => {
        const hash = encodeScene(scene);
        longest = Math.max(longest, hash.length);
        const back = decodeScene('#' + hash);
        return (
          back.error === null && sameScene(back.scene, scene) && hash.length <= MAX_HASH_LENGTH
        );
      }),
      { seed, numRuns: 2000 },
    );
    console.log(`longest hash written: ${longest} characters (limit ${MAX_HASH_LENGTH})`);
  });

  it('keeps −0, subnormals, +∞ for tMax and the extremes of each range', () => {
    const r = decodeScene('#o=-0,5e-324,-1000000&tx=inf&pd=100000000&r=0');
    expect(r.error).toBeNull();
    expect(Object.is(r.scene.ray.origin.x, -0)).toBe(true);
    expect(r.scene.ray.origin.y).toBe(5e-324);
    expect(r.scene.ray.origin.z).toBe(-1e6);
    expect(r.scene.range.tMax).toBe(Infinity);
    expect(r.scene.precision.distance).toBe(1e8);
    expect(encodeScene(r.scene)).toBe('o=-0,5e-324,-1000000&r=0&pd=100000000');
  });

  it('writes the shortest round-trip decimal', () => {
    expect(numberToken(0.1)).toBe('0.1');
    expect(numberToken(1 / 3)).toBe('0.3333333333333333');
    expect(numberToken(1e-7)).toBe('1e-7');
    expect(numberToken(-0)).toBe('-0');
    expect(parseToken('0.10', NUM_SPECS['range.tMin'])).toBeNull();
    expect(parseToken('+1', NUM_SPECS['range.tMin'])).toBeNull();
    expect(parseToken('inf', NUM_SPECS['range.tMin'])).toBeNull();
    expect(parseToken('inf', NUM_SPECS['range.tMax'])).toBe(Infinity);
  });

  const hostile: [string, string][] = [
    ['__proto__', '#__proto__=1'],
    ['__proto__ polluted', '#__proto__[x]=1&o=1,2,3'],
    ['constructor', '#constructor=1'],
    ['prototype key', '#toString=1'],
    ['huge string', '#o=' + '1'.repeat(5000)],
    ['huge number', '#r=1e999'],
    ['hex', '#r=0x10'],
    ['comma decimal', '#r=1,5'],
    ['empty value', '#r='],
    ['empty key', '#=1'],
    ['no value', '#r'],
    ['NaN', '#r=NaN'],
    ['Infinity spelled', '#tx=Infinity'],
    ['-inf', '#tx=-inf'],
    ['inf where not allowed', '#r=inf'],
    ['out of range', '#pd=0.5'],
    ['negative radius', '#r=-1'],
    ['two components', '#o=1,2'],
    ['four components', '#o=1,2,3,4'],
    ['repeated key', '#r=1&r=2'],
    ['unknown key', '#zz=1'],
    ['whitespace', '#r= 1'],
    ['leading zero', '#r=01'],
    ['non-canonical exponent', '#r=1e5'],
    ['percent escapes', '#r=%31'],
    ['trailing ampersand', '#r=2&'],
    ['script', '#o=<script>alert(1)</script>'],
    ['tex injection', '#r=1}\\href{x}'],
  ];

  for (const [name, hash] of hostile) {
    it(`rejects a hostile link (${name}) with a notice and the default scene`, () => {
      const before = Object.getOwnPropertyNames(Object.prototype).join();
      const r = decodeScene(hash);
      expect(r.error).toEqual(expect.any(String));
      expect(r.scene).toBe(DEFAULT_SCENE);
      expect(Object.getOwnPropertyNames(Object.prototype).join()).toBe(before);
    });
  }

  it('never throws and never accepts an invalid scene for random text (property)', () => {
    console.log(`url hostile-text property: seed ${seed} (rerun with FC_SEED=${seed})`);
    const alphabet = fc.constantFrom(...'onrcdptxmsh=&,.-+e0123456789_ifNa%#[]'.split(''));
    fc.assert(
      fc.property(fc.oneof(fc.string(), fc.string({ unit: alphabet, maxLength: 80 })), (text) => {
        const r = decodeScene(text);
        return checkScene(r.scene) === null && (r.error === null || r.scene === DEFAULT_SCENE);
      }),
      { seed, numRuns: 5000 },
    );
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
  });

  it('rejects a value that is not a string', () => {
    expect(decodeScene(42).error).toEqual(expect.any(String));
    expect(decodeScene(null).scene).toBe(DEFAULT_SCENE);
  });
});

describe('sceneLink', () => {
  const page = { pathname: '/rayhit/', search: '?x=1' };
  it('is the page, then the scene’s hash; the default scene has none', () => {
    expect(sceneLink(DEFAULT_SCENE, page)).toBe('/rayhit/?x=1');
    const moved = { ...DEFAULT_SCENE, sphere: { ...DEFAULT_SCENE.sphere, radius: 2.5 } };
    const link = sceneLink(moved, page);
    expect(link).toBe(`/rayhit/?x=1#${encodeScene(moved)}`);
    expect(decodeScene(link.slice(link.indexOf('#'))).scene).toEqual(moved);
  });
});
