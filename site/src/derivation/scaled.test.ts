// At extreme scales the derivations are written for the scaled problem the library solved: the
// numbers in those lines are the library's own, finite and nonzero where the reader's divided
// back would be 0 or ∞, framed by a line that says what was scaled and one that carries t back.
import { describe, expect, it } from 'vitest';
import { renderStrict } from '../test-support/katexStrict';
import { PRESETS } from '../state/presets';
import { DEFAULT_SCENE, type Scene } from '../state/scene';
import { SYM } from './colors';
import { fmt, fmtp, fmtVec, plain, pow2Plain } from './fmt';
import { geometricDerivation } from './geometric';
import { planeDerivation } from './plane';
import { pow2 } from './scaled';
import { sphereDerivation } from './sphere';
import type { Step } from './types';

const v = (x: number, y: number, z: number) => ({ x, y, z });
const times = (p: { x: number; y: number; z: number }, k: number) => v(p.x * k, p.y * k, p.z * k);

// The default scene's ray (O = (−3, 2, 0.5)) with D = (1, −0.5, 0.25)·k: no zero component.
const D = v(1, -0.5, 0.25);
function tinyDirection(k: number): Scene {
  return { ...DEFAULT_SCENE, ray: { origin: DEFAULT_SCENE.ray.origin, direction: times(D, k) } };
}
/** Every vector of the plane scene (and of the ray) times k. */
function tinyPlane(k: number, normal = v(0.25, 1, 0.5)): Scene {
  return {
    ...DEFAULT_SCENE,
    ray: { origin: times(DEFAULT_SCENE.ray.origin, k), direction: times(D, k) },
    plane: { point: times(DEFAULT_SCENE.plane.point, k), normal: times(normal, k) },
  };
}

/**
 * The numbers written in a TeX line: colours, subscripts, powers of two and the 0 an equation or
 * a sign test compares with left out.
 */
function numbers(tex: string): string[] {
  const bare = tex
    .replace(/(=|<|>) 0(?![.\d])/g, '')
    .replace(/\\textcolor\{#[0-9a-fA-F]{6}\}/g, '')
    .replace(/_\{[^}]*\}|_\d/g, '')
    .replace(/2\^\{-?\d+\}/g, '');
  return bare.match(/-?\d+(\.\d+)?( \\times 10\^\{-?\d+\})?/g) ?? [];
}

function byId(steps: readonly Step[], id: string): Step {
  const s = steps.find((x) => x.id === id);
  if (!s) throw new Error(`no step ${id} in ${steps.map((x) => x.id).join(', ')}`);
  return s;
}

/** No ∞, no NaN and no 0 among the numbers of these lines. */
function expectFiniteNonzero(steps: readonly Step[], ids: readonly string[]): void {
  for (const id of ids) {
    const num = byId(steps, id).num;
    expect(num, id).not.toMatch(/infty|NaN/);
    expect(numbers(num).length, id).toBeGreaterThan(0);
    for (const n of numbers(num))
      expect(Number(n.replace(' \\times 10^{', 'e').replace('}', '')), `${id}: ${num}`).not.toBe(0);
  }
}

it('writes a power of two in plain text with superscript digits', () => {
  expect([pow2Plain(532), pow2Plain(-1062), pow2Plain(0)]).toEqual(['2⁵³²', '2⁻¹⁰⁶²', '2⁰']);
});

it('finds a 0 written as a value, and not the 0 an equation compares with', () => {
  expect(
    numbers('\\textcolor{#6b5b00}{0}\\,t_0^2 + 2^{532}\\cdot(-1.5 \\times 10^{-7}) = 0'),
  ).toEqual(['0', '2', '-1.5 \\times 10^{-7}']);
});

describe('the sphere derivation at |D| ~ 1e-160', () => {
  const scene = tinyDirection(1e-160);
  const d = sphereDerivation(scene);
  const s = d.solved;
  const z = s.scaled!;

  it('would show a = 0 and Δ′ = 0 divided back, so it writes the scaled problem instead', () => {
    expect([s.a, s.disc]).toEqual([0, 0]);
    expect(z).not.toBeNull();
    expect(d.steps.map((x) => x.id)).toEqual([
      'eq',
      'substitute',
      'scale',
      'distribute',
      'square',
      'scalar',
      'collect',
      'formula',
      'discriminant',
      'roots',
      'unscale',
      'choose',
    ]);
  });

  it('says first what was scaled by which power of two, and why', () => {
    const scale = byId(d.steps, 'scale');
    expect(scale.num).toContain(`${pow2(s.scaleD)}\\,`);
    expect(scale.num).toContain(fmtVec(z.D));
    expect(scale.num).toContain(fmtVec(z.L));
    expect(scale.why).toContain(
      `multiplies D by ${pow2Plain(s.scaleD)}, and L and r by ${pow2Plain(s.scaleL)}`,
    );
    // What the reader's a and Δ′ would have been: the values this derivation avoids.
    expect(scale.why).toContain(
      'yours do not: written out at your scale, a = D·D would come out as 0 and Δ′ as 0.',
    );
    expect(scale.why).toContain('every sign');
  });

  it('writes the library’s scaled a, b, c, Δ and roots, none of them 0 or ∞', () => {
    expectFiniteNonzero(d.steps, [
      'scalar',
      'collect',
      'formula',
      'discriminant',
      'roots',
      'unscale',
    ]);
    expectFiniteNonzero(d.halfB, ['half-b', 'unit']);
    // Before the scalar comes out no product is formed: the scaled vectors, as the scale step wrote them.
    for (const id of ['distribute', 'square']) {
      const num = byId(d.steps, id).num;
      expect(num, id).not.toMatch(/infty|NaN/);
      for (const x of [fmtVec(z.L), fmtVec(z.D), `${fmtp(z.r)}^2`, '\\tilde{'])
        expect(num, id).toContain(x);
    }
    expect(byId(d.steps, 'scalar').num).toContain(`${fmtp(z.a)} + 2`);
    expect(byId(d.steps, 'scalar').num).toContain(fmtp(z.halfB));
    const collect = byId(d.steps, 'collect').num;
    for (const x of [fmt(z.a), fmtp(z.b), fmtp(z.c)]) expect(collect).toContain(x);
    expect(byId(d.steps, 'formula').num).toContain(`-${fmtp(z.b)} \\pm`);
    expect(byId(d.steps, 'formula').num).toContain(`2\\cdot${fmtp(z.a)}`);
    expect(byId(d.steps, 'discriminant').num).toContain(fmt(z.discTextbook));
    expect(byId(d.steps, 'roots').num).toBe(
      `\\tilde{t}_0 = ${fmt(z.t0)},\\quad \\tilde{t}_1 = ${fmt(z.t1)}`,
    );
    expect(byId(d.halfB, 'half-b').num).toContain(fmt(z.disc));
    expect(byId(d.halfB, 'unit').num).toContain(`${pow2(-2 * s.scaleD)}\\cdot${fmtp(z.a)} \\ne 1`);
  });

  it('carries the roots back to your t with your numbers, then picks one in your range', () => {
    const back = byId(d.steps, 'unscale');
    expect(back.num).toBe(
      `t_0 = ${pow2(z.tExp)}\\cdot${fmtp(z.t0)} = ${fmt(s.t0)},\\quad t_1 = ${pow2(z.tExp)}\\cdot${fmtp(z.t1)} = ${fmt(s.t1)}`,
    );
    // The same roots as at |D| = 1, times 1e160 (to rounding: D·1e-160 is itself rounded).
    const unit = sphereDerivation(tinyDirection(1)).solved;
    expect(s.t0 / 1e160).toBeCloseTo(unit.t0, 12);
    expect(s.t1 / 1e160).toBeCloseTo(unit.t1, 12);
    expect(back.why).toContain('bit for bit');
    expect(byId(d.steps, 'choose').num).toContain(`t_0 = ${fmt(s.t0)} \\in`);
  });

  it('writes the origin-centred quadratic for its scaled problem too', () => {
    const sub = byId(d.origin, 'origin-sub');
    expectFiniteNonzero(d.origin, ['origin-sub']);
    expect(sub.num).toContain('\\tilde{t}');
  });

  it('says there is nothing to carry back when the scaled problem has no real root', () => {
    const miss = sphereDerivation({
      ...scene,
      ray: { ...scene.ray, direction: times(v(1, 0.6, 0), 1e-170) },
    });
    expect(miss.solved.case).toBe('no-real-roots');
    expect(byId(miss.steps, 'discriminant').num).toContain('< 0');
    expect(byId(miss.steps, 'discriminant').decides).toBe(true);
    expect(byId(miss.steps, 'unscale').num).toContain('\\text{no root to carry back}');
    expectFiniteNonzero(miss.steps, ['collect', 'formula', 'discriminant']);
  });

  it('says the roots round to ∞ at your scale when 2^(k_D − k_L)·t̃ passes the largest double', () => {
    // |D| = 8.9e-308 beside |L| = 32 (vector sphere/t-overflow-both-beyond).
    const far = sphereDerivation({
      ...DEFAULT_SCENE,
      ray: { origin: v(-32, 0, 0), direction: v(8.900295434028806e-308, 0, 0) },
      sphere: { center: v(0, 0, 0), radius: 8 },
    });
    expect(far.solved.case).toBe('beyond');
    expectFiniteNonzero(far.steps, ['collect', 'formula', 'discriminant', 'roots']);
    expect(byId(far.steps, 'unscale').num).toContain('= \\infty');
    expect(byId(far.steps, 'unscale').why).toContain('rounds to ∞');
  });
});

describe('the geometric derivation at |D| ~ 1e-160', () => {
  const g = geometricDerivation(tinyDirection(1e-160));
  const g1 = geometricDerivation(tinyDirection(1));

  it('writes t_ca, d², the half-chord and Δ′ of the scaled problem, none of them 0 or ∞', () => {
    expect(g.steps.map((x) => x.id)).toEqual([
      'scale',
      'project',
      'distance',
      'pythagoras',
      'same-disc',
      'unscale',
    ]);
    expectFiniteNonzero(g.steps, ['project', 'distance', 'pythagoras', 'same-disc', 'unscale']);
    expect(byId(g.steps, 'same-disc').num).toContain(`= ${fmt(g.solved.scaled!.disc)}`);
  });

  it('carries t_ca and the half-chord back: the same nearest point as at |D| = 1, t scaled by 1e160', () => {
    expect(g.tca / 1e160).toBeCloseTo(g1.tca, 12);
    expect(g.halfChord! / 1e160).toBeCloseTo(g1.halfChord!, 12);
    for (const a of ['x', 'y', 'z'] as const) expect(g.closest[a]).toBeCloseTo(g1.closest[a], 12);
    expect(byId(g.steps, 'unscale').num).toContain(`= ${fmt(g.tca)}`);
    expect(g.summary).toContain(`t = ${plain(g.tca)}`);
    expect(plain(g.tca)).toMatch(/×10¹⁶⁰$/);
  });
});

describe('the plane derivation with every vector ~ 1e-160', () => {
  const p = planeDerivation(tinyPlane(1e-160));
  const s = p.solved;
  const z = s.scaled!;

  it('would show n·D = 0 and n·(P₀ − O) = 0 divided back, so it writes the scaled problem instead', () => {
    expect([s.denom, s.numer]).toEqual([-0, -0]);
    expect(p.steps.map((x) => x.id)).toEqual([
      'eq',
      'substitute',
      'scale',
      'distribute',
      'factor',
      'dots',
      'isolate',
      'divide',
      'unscale',
      'decide',
      'side',
    ]);
    const scale = byId(p.steps, 'scale');
    expect(scale.num).toContain(fmtVec(z.n));
    expect(scale.why).toContain(
      `multiplies n by ${pow2Plain(z.scaleN)}, and D and P₀ − O by ${pow2Plain(z.scaleW)}`,
    );
  });

  it('writes the library’s scaled dot products, none of them 0, and your t from their quotient', () => {
    expectFiniteNonzero(p.steps, ['distribute', 'factor', 'dots', 'isolate', 'divide', 'unscale']);
    expect(byId(p.steps, 'distribute').num).toBe(
      `-{${fmtVec(z.W)}}\\cdot{${fmtVec(z.n)}} + (${SYM.t}\\,{${fmtVec(z.D)}})\\cdot{${fmtVec(z.n)}} = 0`,
    );
    expect(byId(p.steps, 'factor').num).toBe(
      `${fmtp(-z.numer)} + ${SYM.t}\\cdot${fmtp(z.denom)} = 0`,
    );
    expect(byId(p.steps, 'dots').num).toContain(fmt(z.denom));
    expect(byId(p.steps, 'isolate').num).toBe(`${SYM.t}\\cdot${fmtp(z.denom)} = ${fmt(z.numer)}`);
    expect(byId(p.steps, 'divide').num).toBe(
      `\\textcolor{#B35900}{t} = \\dfrac{${fmt(z.numer)}}{${fmt(z.denom)}} = ${fmt(s.t)}`,
    );
    const k = pow2(-(z.scaleN + z.scaleW));
    expect(byId(p.steps, 'unscale').num).toContain(`${k}\\cdot${fmtp(z.numer)}`);
    expect(byId(p.steps, 'unscale').num).toContain(`${k}\\cdot${fmtp(z.denom)}`);
    expect(byId(p.steps, 'decide').num).toContain(`= ${fmt(s.t)} \\in`);
  });

  it('decides parallel from the scaled n·D = 0 and shows the scaled, nonzero n·(P₀ − O)', () => {
    const par = planeDerivation(tinyPlane(1e-160, v(0.5, 1, 0)));
    expect(par.solved.case).toBe('parallel');
    const decide = byId(par.steps, 'decide');
    expect(decide.num).toContain(`= ${fmt(par.solved.scaled!.numer)} \\ne 0`);
    expect(par.solved.scaled!.numer).not.toBe(0);
    expect(decide.why.startsWith('D·n = 0 and the origin is off the plane')).toBe(true);
  });
});

describe('scaled derivations', () => {
  const extremes: [string, Scene][] = [
    ['|D| ~ 1e-160', tinyDirection(1e-160)],
    ['|D| ~ 1e-300', tinyDirection(1e-300)],
    ['the plane at 1e-160', tinyPlane(1e-160)],
    ['the plane at 1e-300 (two scalings past 2^1024)', tinyPlane(1e-300)],
    [
      '|L| and r ~ 1e-160',
      {
        ...DEFAULT_SCENE,
        ray: { origin: times(DEFAULT_SCENE.ray.origin, 1e-160), direction: D },
        sphere: { center: times(DEFAULT_SCENE.sphere.center, 1e-160), radius: 1e-160 },
      },
    ],
  ];
  for (const [what, scene] of extremes) {
    it(`render with KaTeX in strict mode: ${what}`, () => {
      const sd = sphereDerivation(scene);
      const all = [
        ...sd.origin,
        ...sd.steps,
        ...sd.halfB,
        sd.minTrap,
        ...geometricDerivation(scene).steps,
        ...planeDerivation(scene).origin,
        ...planeDerivation(scene).steps,
      ];
      for (const step of all) {
        expect(() => renderStrict(step.sym), `${step.id} sym`).not.toThrow();
        expect(() => renderStrict(step.num), `${step.id} num`).not.toThrow();
      }
    });
  }

  it('are not written for the default scene or any preset: no tilde, no scale step', () => {
    for (const scene of [DEFAULT_SCENE, ...PRESETS.map((p) => p.scene)]) {
      const sd = sphereDerivation(scene);
      const pd = planeDerivation(scene);
      const all = [
        ...sd.origin,
        ...sd.steps,
        ...sd.halfB,
        ...geometricDerivation(scene).steps,
        ...pd.origin,
        ...pd.steps,
      ];
      for (const step of all) {
        expect(step.num, step.id).not.toContain('\\tilde');
        expect(['scale', 'unscale']).not.toContain(step.id);
      }
    }
  });
});
