import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { renderStrict } from '../test-support/katexStrict';
import { PRESETS } from '../state/presets';
import { DEFAULT_SCENE } from '../state/scene';
import { HIGHLIGHT_BACKGROUND, PAGE_BACKGROUND, TERM_COLOR, contrast } from './colors';
import { planeSteps, sphereSteps } from 'rayhit';
import { fmt, fmtp, fmtVec, plain, pow2Plain } from './fmt';
import { geometricDerivation } from './geometric';
import { planeDerivation } from './plane';
import { rayDerivation } from './ray';
import { sphereDerivation } from './sphere';
import { transformDerivation } from './transform';
import type { Step } from './types';

const seed = Number(process.env.FC_SEED ?? Date.now() % 2 ** 31);
const SAFE = /^-?(\d+(\.\d+)?( \\times 10\^\{-?\d+\})?|\\infty|\\mathrm\{NaN\})$/;

describe('fmt', () => {
  it('formats the awkward values as TeX', () => {
    expect(fmt(-0)).toBe('-0');
    expect(fmt(0)).toBe('0');
    expect(fmt(Infinity)).toBe('\\infty');
    expect(fmt(-Infinity)).toBe('-\\infty');
    expect(fmt(NaN)).toBe('\\mathrm{NaN}');
    expect(fmt(1e-150)).toBe('1 \\times 10^{-150}');
    expect(fmt(1e150)).toBe('1 \\times 10^{150}');
    expect(fmt(-1.5e-7)).toBe('-1.5 \\times 10^{-7}');
    expect(fmt(2.5)).toBe('2.5');
    expect(fmt(1 / 3)).toBe('0.333333');
    expect(fmt(999999.9)).toBe('1 \\times 10^{6}');
    expect(fmt(0.1 + 0.2, 'exact')).toBe('0.30000000000000004');
    expect(fmt(4096.000000000001, 'exact')).toBe('4096.000000000001');
    expect(plain(-2e-9)).toBe('−2×10⁻⁹');
    expect(plain(1.5e150)).toBe('1.5×10¹⁵⁰');
    expect(plain(-Infinity)).toBe('−∞');
  });

  it('only ever emits digits, a sign, a point and fixed macros, and KaTeX accepts it (property)', () => {
    console.log(`fmt property: seed ${seed} (rerun with FC_SEED=${seed})`);
    fc.assert(
      fc.property(
        fc.double(),
        fc.oneof(fc.integer({ min: 1, max: 17 }), fc.constant('exact' as const)),
        (x, d) => {
          const s = fmt(x, d);
          expect(s).toMatch(SAFE);
          renderStrict(s);
        },
      ),
      { seed, numRuns: 2000 },
    );
  });
});

describe('term colours', () => {
  for (const [term, colour] of Object.entries(TERM_COLOR)) {
    it(`${term} (${colour}) passes WCAG AA on the page and on the highlight`, () => {
      expect(contrast(colour, PAGE_BACKGROUND)).toBeGreaterThanOrEqual(4.5);
      expect(contrast(colour, HIGHLIGHT_BACKGROUND)).toBeGreaterThanOrEqual(4.5);
    });
  }
  it('are all different', () => {
    expect(new Set(Object.values(TERM_COLOR)).size).toBe(Object.keys(TERM_COLOR).length);
  });
});

function allSteps(scene = DEFAULT_SCENE): Step[] {
  const p = planeDerivation(scene);
  const s = sphereDerivation(scene);
  const t = transformDerivation(scene);
  return [
    ...rayDerivation(scene).steps,
    ...p.origin,
    ...p.steps,
    ...s.origin,
    ...s.steps,
    ...s.halfB,
    s.minTrap,
    ...geometricDerivation(scene).steps,
    ...t.steps,
    ...t.ellipsoid,
  ];
}

describe('derivations', () => {
  it('takes the sign of Δ from the kernel and says when it scaled, at a scale whose squares underflow', () => {
    // |D| ~ 1e-307: a = D·D underflows to 0 when written out, Δ too; the kernel's Δ' is positive.
    const scene = {
      ...DEFAULT_SCENE,
      ray: { origin: { x: -32, y: 0, z: 0 }, direction: { x: 8.900295434028806e-308, y: 0, z: 0 } },
      sphere: { center: { x: 0, y: 0, z: 0 }, radius: 8 },
    };
    const d = sphereDerivation(scene);
    const disc = d.steps.find((st) => st.id === 'discriminant')!;
    expect(d.solved.a).toBe(0);
    expect(d.solved.discSign).toBe(1);
    expect(disc.why.startsWith('Δ > 0')).toBe(true);
    expect(d.steps.find((st) => st.id === 'scale')!.why).toContain(
      `multiplies D by ${pow2Plain(d.solved.scaleD)}`,
    );
    expect(d.solved.scaleD).toBeGreaterThan(900);
    // At the default scene nothing is scaled and nothing is said.
    const plain0 = sphereDerivation(DEFAULT_SCENE);
    expect([plain0.solved.scaleD, plain0.solved.scaleL]).toEqual([0, 0]);
    expect(plain0.steps.map((st) => st.id)).not.toContain('scale');
    expect(plain0.steps.find((st) => st.id === 'discriminant')!.why).not.toContain('2^');
  });

  for (const preset of PRESETS) {
    it(`every step of preset ${preset.id} renders with KaTeX in strict mode`, () => {
      const steps = allSteps(preset.scene);
      expect(steps.length).toBeGreaterThan(20);
      for (const step of steps) {
        expect(() => renderStrict(step.sym), `${step.id} sym`).not.toThrow();
        expect(() => renderStrict(step.num), `${step.id} num`).not.toThrow();
        expect(step.why.length).toBeGreaterThan(10);
      }
    });
  }

  it('shows the library numbers of the default scene in the plane and sphere steps', () => {
    const p = planeDerivation(DEFAULT_SCENE);
    expect(p.solved.t).toBe(7);
    expect(p.steps.find((s) => s.id === 'divide')?.num).toContain('= 7');
    const s = sphereDerivation(DEFAULT_SCENE);
    expect([s.solved.t0, s.solved.t1]).toEqual([2, 3.6]);
    expect(s.steps.find((x) => x.id === 'choose')?.num).toContain('t_0 = 2 \\in');
    expect(s.summary).toBe('Sphere: hit at t = 2 (entry t0), point (−1, 1, 0.5), front face.');
  });

  it('says min() of the roots is wrong when the origin is inside, and NaN when there is no root', () => {
    const inside = PRESETS.find((p) => p.id === 'sphere-inside')!.scene;
    const trap = sphereDerivation(inside).minTrap;
    expect(trap.num).toContain('< t_{\\min}');
    const miss = PRESETS.find((p) => p.id === 'sphere-miss')!.scene;
    expect(sphereDerivation(miss).minTrap.num).toBe(
      '\\min(\\mathrm{NaN}, \\mathrm{NaN}) = \\mathrm{NaN}',
    );
  });

  it('shows a visibly wrong normal when M is used instead of (M⁻¹)ᵀ in the default transform', () => {
    const t = transformDerivation(DEFAULT_SCENE);
    expect(t.planeNormals!.angleDeg).toBeGreaterThan(20);
    expect(
      Math.abs(
        t.planeNormals!.right.x * t.planeNormals!.tangent.x +
          t.planeNormals!.right.y * t.planeNormals!.tangent.y +
          t.planeNormals!.right.z * t.planeNormals!.tangent.z,
      ),
    ).toBeLessThan(1e-12);
    expect(t.sphere.hit).toBe(true);
    expect(t.sphereNormals!.angleDeg).toBeGreaterThan(1);
  });

  it('the geometric view gives the same discriminant as the algebra', () => {
    const g = geometricDerivation(DEFAULT_SCENE);
    const s = sphereDerivation(DEFAULT_SCENE).solved;
    expect(g.tca).toBeCloseTo(2.8, 12);
    expect(g.halfChord).toBeCloseTo((s.t1 - s.t0) / 2, 12);
  });
});

/** The steps with these ids, in the order given, checked to appear in that order and once each. */
function inOrder(steps: readonly Step[], ids: readonly string[]): Step[] {
  const at = ids.map((id) => steps.findIndex((st) => st.id === id));
  expect(at, steps.map((st) => st.id).join(', ')).not.toContain(-1);
  expect([...at].sort((x, y) => x - y)).toEqual(at);
  for (const id of ids) expect(steps.filter((st) => st.id === id)).toHaveLength(1);
  return at.map((i) => steps[i]!);
}

describe('the derivations go one algebraic operation per step', () => {
  const scene = DEFAULT_SCENE;
  const { ray, plane, sphere, range } = scene;

  it('plane: substitute → expand → take t out → isolate → divide, each with its own rule', () => {
    const p = planeDerivation(scene);
    const s = planeSteps(ray, plane, range);
    const [sub, expand, factor, isolate, divide] = inOrder(p.steps, [
      'substitute',
      'distribute',
      'factor',
      'isolate',
      'divide',
    ]) as [Step, Step, Step, Step, Step];
    for (const st of [sub, expand, factor, isolate, divide]) {
      expect(st.title.length, st.id).toBeGreaterThan(5);
      expect(st.why.length, st.id).toBeGreaterThan(30);
      expect(st.sym, st.id).not.toBe(st.num);
    }
    // Each why names the rule it applies.
    expect(expand.why).toContain('(u + v)·n = u·n + v·n');
    expect(factor.why).toContain('(tD)·n = t(D·n)');
    expect(isolate.why).toContain('both sides');
    expect(divide.why).toContain('both sides');
    expect(divide.why).toContain('no quadratic formula');
    // The reader's numbers: their vectors before a product is formed, the library's after.
    for (const x of [fmtVec(ray.origin), fmtVec(plane.point), fmtVec(ray.direction)])
      expect(expand.num).toContain(x);
    expect(factor.num).toContain(`${fmtp(-s.numer)} + `);
    expect(factor.num).toContain(fmtp(s.denom));
    expect(isolate.num).toContain(`\\cdot${fmtp(s.denom)} = ${fmt(s.numer)}`);
    expect(divide.num).toContain(`\\dfrac{${fmt(s.numer)}}{${fmt(s.denom)}} = ${fmt(s.tRaw)}`);
    // Linear all the way: no square root, no ± in any step.
    for (const st of p.steps) expect(st.sym + st.num, st.id).not.toMatch(/\\sqrt|\\pm/);
  });

  it('plane: dividing by D·n = 0 is explained where the division is', () => {
    const par = planeDerivation({
      ...scene,
      ray: { ...ray, direction: { x: 1, y: 0, z: 0 } },
      plane: { point: plane.point, normal: { x: 0, y: 1, z: 0 } },
    });
    expect(par.solved.denom).toBe(0);
    const divide = par.steps.find((st) => st.id === 'divide')!;
    expect(divide.why).toContain('Division by zero');
    expect(divide.num).toContain(`= ${fmt(par.solved.tRaw)}`);
    expect(par.steps.find((st) => st.id === 'isolate')!.why).not.toContain('Division by zero');
  });

  const SPHERE = ['distribute', 'square', 'scalar', 'collect', 'formula', 'discriminant'];

  it('sphere, any centre: substitute → distribute → perfect square → scalar out → collect → formula → discriminant', () => {
    const d = sphereDerivation(scene);
    const s = sphereSteps(ray, sphere, range);
    const [, dist, square, scalar, collect, formula, disc] = inOrder(d.steps, [
      'substitute',
      ...SPHERE,
      'roots',
      'choose',
    ]) as [Step, Step, Step, Step, Step, Step, Step];
    for (const st of [dist, square, scalar, collect, formula, disc]) {
      expect(st.why.length, st.id).toBeGreaterThan(30);
      expect(st.sym, st.id).not.toBe(st.num);
    }
    expect(dist.why).toContain('(u + v)·w = u·w + v·w');
    expect(square.why).toContain('(u + v)·(u + v) = u·u + 2u·v + v·v');
    expect(scalar.why).toContain('(tu)·v = t(u·v)');
    expect(formula.why).toContain('completing the square');
    for (const st of [dist, square]) {
      expect(st.num, st.id).toContain(fmtVec(s.L));
      expect(st.num, st.id).toContain(fmtVec(ray.direction));
      expect(st.num, st.id).toContain(`= ${fmtp(sphere.radius)}^2`);
    }
    // Four products, then three: the two middle ones are one term twice.
    expect(dist.num.split(' + ')).toHaveLength(4);
    expect(square.num.split(' + ')).toHaveLength(3);
    expect(square.num).toContain(`2\\,{${fmtVec(s.L)}}`);
    expect(scalar.num).toContain(`^2\\cdot${fmtp(s.a)} + 2`);
    expect(scalar.num).toContain(`\\cdot${fmtp(s.halfB)} + `);
    for (const x of [fmt(s.a), fmtp(s.b), fmtp(s.c)]) expect(collect.num).toContain(x);
    expect(formula.num).toContain(`\\dfrac{-${fmtp(s.b)} \\pm \\sqrt{`);
    expect(formula.num).toContain(`{2\\cdot${fmtp(s.a)}}`);
    expect(disc.num).toContain(`= ${fmtp(s.b)}^2 - 4\\cdot${fmtp(s.a)}\\cdot${fmtp(s.c)} = `);
    expect(disc.num).toContain(`${fmt(s.discTextbook)}} > 0`);
    expect(disc.why.startsWith('Δ > 0')).toBe(true);
  });

  it('sphere, C at the origin: a short first pass, the quadratic and its roots for C = 0', () => {
    const d = sphereDerivation(scene);
    const s0 = sphereSteps(ray, { center: { x: 0, y: 0, z: 0 }, radius: sphere.radius }, range);
    inOrder(d.origin, ['origin-eq', 'origin-sub', 'origin-roots']);
    const byId = (id: string) => d.origin.find((st) => st.id === id)!;
    for (const x of [fmt(s0.a), fmtp(s0.b), fmtp(s0.c)])
      expect(byId('origin-sub').num).toContain(x);
    // It points to the any-centre list, where each operation is its own step.
    expect(byId('origin-sub').why).toContain('one at a time');
    expect(byId('origin-roots').num).toBe(`t_0 = ${fmt(s0.t0)},\\quad t_1 = ${fmt(s0.t1)}`);
  });

  for (const preset of [{ id: 'default', scene: DEFAULT_SCENE }, ...PRESETS]) {
    it(`highlights the step that decides the case: ${preset.id}`, () => {
      const p = planeDerivation(preset.scene);
      expect(p.steps.filter((st) => st.decides).map((st) => st.id)).toEqual(['decide']);
      const d = sphereDerivation(preset.scene);
      expect(d.steps.filter((st) => st.decides).map((st) => st.id)).toEqual([
        d.caseName === 'no-real-roots' ? 'discriminant' : 'choose',
      ]);
      expect(d.origin.filter((st) => st.decides)).toEqual([]);
    });
  }
});
