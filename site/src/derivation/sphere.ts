import { dot, sphereSteps, type ReasonName, type SphereSteps, type Vec3 } from 'rayhit';
import type { SceneParts } from '../state/scene';
import { col, SYM } from './colors';
import { multiplies, pow2, sphereScaleStep, sphereUnscaleStep, tilde } from './scaled';
import { fmt, fmtp, fmtVec, plain } from './fmt';
import type { Step } from './types';

export interface SphereDerivation {
  /** The same derivation with C at the origin (L is then just O). */
  readonly origin: readonly Step[];
  readonly steps: readonly Step[];
  /** The half-b form and the a = 1 simplification. */
  readonly halfB: readonly Step[];
  /** Why min() of the roots is wrong, with the current numbers. */
  readonly minTrap: Step;
  readonly solved: SphereSteps;
  readonly caseName: ReasonName;
  readonly summary: string;
}

const { O, D, C, t: T, r: R, a: A, b: B, c: Cc, Delta: DEL, L } = SYM;

export function sphereCaseWhy(s: SphereSteps): string {
  switch (s.why) {
    case 'nearer-root':
      return 'Both roots exist and t0 is in range: the nearer root is where the ray enters.';
    case 'tangent':
      return 'Δ = 0: one double root; the ray touches the sphere at a single point.';
    case 'far-root':
      return s.c < 0
        ? 'The origin is inside (c < 0): t0 < tMin ≤ t1, so the hit is the exit t1.'
        : 't0 is before tMin, t1 is in range: the hit is t1, the far side.';
    case 'both-behind':
      return 'Both roots are before tMin: the sphere is behind the ray.';
    case 'beyond':
      return 'The roots exist but none is in [tMin, tMax], and some is ≥ tMin: the sphere is past tMax.';
    case 'no-real-roots':
      return 'Δ < 0: no real t solves the equation; the line passes the sphere by.';
    case 'overflow':
      return s.case === 'invalid-input'
        ? 'The roots are finite, but the hit cannot be represented: its point O + tD (or its normal) is past what a double holds, so the library answers invalid-input rather than a hit at infinity.'
        : `The root the range picks is beyond the largest double (about 1.8 × 10³⁰⁸; |D| is tiny beside the distances): its t rounds to ${s.case === 'behind' ? '−∞, so the answer is behind' : '+∞, so the answer is beyond'} — never the other root, which is not the first in range.`;
    default:
      return 'The input is invalid (a zero direction, r ≤ 0, or tMin > tMax): the library refuses it.';
  }
}

function caseTex(s: SphereSteps, tMin: number, tMax: number): string {
  const rng = `[${fmt(tMin)},\\ ${fmt(tMax)}]`;
  switch (s.why) {
    case 'nearer-root':
    case 'tangent':
      return `t_0 = ${fmt(s.t0)} \\in ${rng} \\Rightarrow ${T} = t_0`;
    case 'far-root':
      return `t_0 = ${fmt(s.t0)} < ${fmt(tMin)} \\le t_1 = ${fmt(s.t1)} \\le ${fmt(tMax)} \\Rightarrow ${T} = t_1`;
    case 'both-behind':
      return `t_0 \\le t_1 = ${fmt(s.t1)} < t_{\\min} = ${fmt(tMin)} \\Rightarrow \\text{behind}`;
    case 'beyond':
      return `t_0 = ${fmt(s.t0)},\\ t_1 = ${fmt(s.t1)} \\notin ${rng} \\Rightarrow \\text{beyond}`;
    case 'no-real-roots':
      return `${DEL} = ${fmt(s.discRtg)} < 0 \\Rightarrow \\text{no real roots}`;
    case 'overflow':
      return s.case === 'invalid-input'
        ? `t_0 = ${fmt(s.t0)},\\ t_1 = ${fmt(s.t1)};\\ \\text{the hit is not finite} \\Rightarrow \\text{invalid input}`
        : `t_0 = ${fmt(s.t0)},\\ t_1 = ${fmt(s.t1)} \\Rightarrow \\text{${s.case}}`;
    default:
      return `\\text{invalid input}`;
  }
}

/** Why the sign of Δ (the kernel's) says how many real roots there are. */
function discWhy(s: SphereSteps): string {
  if (s.discSign < 0)
    return 'Δ < 0: a negative number has no real square root, so no real t solves the equation and the line misses the sphere (in code, √ of it is NaN).';
  if (s.discSign === 0)
    return 'Δ = 0: ±√Δ adds and subtracts nothing, so the two roots coincide and the ray is tangent.';
  if (s.discSign > 0 || s.why === 'overflow')
    return 'Δ > 0: √Δ is real and nonzero, so ± gives two different real roots, the entry and the exit.';
  return 'The input is invalid, so there is no quadratic and no Δ to read.';
}

/**
 * Distribute, the perfect square, the scalar out, collect, the formula and the discriminant, for
 * any centre: with the reader's numbers, or at extreme scales the scaled problem's (tilded), which
 * the library solved.
 */
function expansionSteps(s: SphereSteps, direction: Vec3, radius: number): Step[] {
  const z = s.scaled;
  const q = z ?? s;
  const t = z ? tilde('t') : T;
  const delta = z ? tilde('Delta') : DEL;
  const r = z ? z.r : radius;
  // Braces keep each tuple on one line: a narrow screen breaks the line between terms only.
  const v = `{${fmtVec(q.L)}}`;
  const td = `${t}\\,{${fmtVec(z ? z.D : direction)}}`;
  const TD = `${T}${D}`;
  const dt = q.discTextbook;
  const discSign = dt > 0 ? '> 0' : dt === 0 ? '= 0' : dt < 0 ? '< 0' : '';
  return [
    {
      id: 'distribute',
      title: 'Distribute the dot product',
      sym: `(${L} + ${TD})\\cdot(${L} + ${TD}) = ${L}\\cdot${L} + ${L}\\cdot(${TD}) + (${TD})\\cdot${L} + (${TD})\\cdot(${TD}) = ${R}^2`,
      num: `${v}\\cdot${v} + ${v}\\cdot(${td}) + (${td})\\cdot${v} + (${td})\\cdot(${td}) = ${fmtp(r)}^2`,
      why: 'The dot product distributes over a sum in each factor, (u + v)·w = u·w + v·w, so the product of two two-term sums is four products, one for each pair of terms.',
      terms: ['L', 't', 'D', 'r'],
    },
    {
      id: 'square',
      title: 'Recognise the perfect square',
      sym: `${L}\\cdot${L} + 2\\,${L}\\cdot(${TD}) + (${TD})\\cdot(${TD}) = ${R}^2`,
      num: `${v}\\cdot${v} + 2\\,${v}\\cdot(${td}) + (${td})\\cdot(${td}) = ${fmtp(r)}^2`,
      why: 'The dot product is symmetric, u·v = v·u, so the two middle terms are the same term twice: (u + v)·(u + v) = u·u + 2u·v + v·v, the vector form of (x + y)² = x² + 2xy + y².',
      terms: ['L', 't', 'D', 'r'],
    },
    {
      id: 'scalar',
      title: 'Pull the scalar t out',
      sym: `${T}^2\\,(${D}\\cdot${D}) + 2${T}\\,(${D}\\cdot${L}) + ${L}\\cdot${L} = ${R}^2`,
      num: `${t}^2\\cdot${fmtp(q.a)} + 2${t}\\cdot${fmtp(q.halfB)} + ${fmt(dot(q.L, q.L))} = ${fmtp(r)}^2`,
      why: 'A scalar factor comes out of a dot product, (tu)·v = t(u·v), once from each side of (tD)·(tD), so t² and t stand beside the plain numbers D·D, D·L and L·L.',
      terms: ['t', 'D', 'L', 'r'],
    },
    {
      id: 'collect',
      title: 'Collect into a t² + b t + c = 0',
      sym: `${A}${T}^2 + ${B}${T} + ${Cc} = 0,\\quad ${A} = ${D}\\cdot${D},\\ ${B} = 2\\,${D}\\cdot${L},\\ ${Cc} = ${L}\\cdot${L} - ${R}^2`,
      num: `${col('a', fmt(q.a))}\\,${t}^2 + ${col('b', fmtp(q.b))}\\,${t} + ${col('c', fmtp(q.c))} = 0`,
      why: 'Subtract r² from both sides and name the coefficients: a second-degree equation in t, so up to two solutions — where the line enters and leaves.',
      terms: ['a', 'b', 'c', 't'],
    },
    {
      id: 'formula',
      title: 'The quadratic formula',
      sym: `${T} = \\dfrac{-${B} \\pm \\sqrt{${DEL}}}{2${A}},\\quad ${DEL} = ${B}^2 - 4${A}${Cc}`,
      num: `${t} = \\dfrac{-${fmtp(q.b)} \\pm \\sqrt{${delta}}}{2\\cdot${fmtp(q.a)}}`,
      why: 'For a ≠ 0, completing the square turns a t² + b t + c = 0 into (2a t + b)² = b² − 4ac, and a square root of each side gives t = (−b ± √Δ) / 2a.',
      terms: ['t', 'b', 'a', 'c', 'Delta'],
    },
    {
      id: 'discriminant',
      title: 'The discriminant: how many roots',
      sym: `${DEL} = ${B}^2 - 4${A}${Cc}:\\quad ${DEL} > 0 \\text{: two},\\ ${DEL} = 0 \\text{: one},\\ ${DEL} < 0 \\text{: none}`,
      num: `${delta} = ${fmtp(q.b)}^2 - 4\\cdot${fmtp(q.a)}\\cdot${fmtp(q.c)} = ${col('Delta', fmt(dt))} ${discSign}`,
      why: discWhy(s),
      terms: ['Delta', 'b', 'a', 'c'],
      ...(s.case === 'no-real-roots' ? { decides: true } : {}),
    },
  ];
}

export type SphereInput = SceneParts<'ray' | 'range' | 'sphere'>;

export function sphereDerivation(scene: SphereInput): SphereDerivation {
  const { ray, range, sphere } = scene;
  const o = ray.origin;
  const s = sphereSteps(ray, sphere, range);
  const { tMin, tMax } = range;
  const r = sphere.radius;
  // At extreme scales the numeric lines are the scaled problem's (tilded), which the library
  // solved; the steps 'scale' and 'unscale' frame them.
  const z = s.scaled;
  const q = z ?? s;
  const [t0q, t1q] = z ? ['\\tilde{t}_0', '\\tilde{t}_1'] : ['t_0', 't_1'];
  const steps: Step[] = [
    {
      id: 'eq',
      title: 'The sphere',
      sym: `|\\mathbf{P} - ${C}|^2 = ${R}^2`,
      num: `|\\mathbf{P} - ${fmtVec(sphere.center)}|^2 = ${fmtp(r)}^2`,
      why: 'A point is on the sphere when its distance from the centre is r; squaring avoids a square root.',
      terms: ['C', 'r'],
    },
    {
      id: 'substitute',
      title: 'Substitute the ray, with L = O − C',
      sym: `|${O} + ${T}${D} - ${C}|^2 = |${L} + ${T}${D}|^2 = ${R}^2,\\quad ${L} = ${O} - ${C}`,
      num: `${L} = ${fmtVec(o)} - ${fmtVec(sphere.center)} = ${fmtVec(s.L)}`,
      why: 'The hit is the t whose point of the ray is on the sphere; with C at the origin, L is just O.',
      terms: ['O', 'D', 't', 'C', 'L', 'r'],
    },
    ...(z ? [sphereScaleStep(s, z)] : []),
    ...expansionSteps(s, ray.direction, r),
    {
      id: 'roots',
      title: 'The two roots, ordered',
      sym: `t_0 \\le t_1:\\quad q = -\\bigl(b' + \\operatorname{sign}(b')\\sqrt{\\Delta'}\\bigr),\\ t_0, t_1 = \\tfrac{q}{${A}}, \\tfrac{${Cc}}{q}`,
      num:
        s.discSign >= 0
          ? `${t0q} = ${fmt(q.t0)},\\quad ${t1q} = ${fmt(q.t1)}`
          : `\\text{no real roots: } ${t0q}, ${t1q} = ${fmt(q.t0)}`,
      why: 'The same roots, computed so that no subtraction cancels: −b′ and √Δ′ are added with the same sign, and the other root comes from t0·t1 = c/a.',
      terms: ['a', 'c'],
    },
    ...(z ? [sphereUnscaleStep(s, z)] : []),
    {
      id: 'choose',
      title: 'Pick the smallest root in [tMin, tMax]',
      sym: `${T} = \\min\\{\\, t_i : t_{\\min} \\le t_i \\le t_{\\max} \\,\\}`,
      num: caseTex(s, tMin, tMax),
      why: sphereCaseWhy(s),
      terms: ['t'],
      decides: s.case !== 'no-real-roots',
    },
  ];
  const s0 = sphereSteps(ray, { center: { x: 0, y: 0, z: 0 }, radius: r }, range);
  const z0 = s0.scaled;
  const origin: Step[] = [
    {
      id: 'origin-eq',
      title: 'A sphere at the origin',
      sym: `|\\mathbf{P}|^2 = \\mathbf{P}\\cdot\\mathbf{P} = ${R}^2`,
      num: `\\mathbf{P}\\cdot\\mathbf{P} = ${fmtp(r)}^2`,
      why: 'With C = 0 the distance from the centre is just |P|, and |P|² is P·P.',
      terms: ['r'],
    },
    {
      id: 'origin-sub',
      title: 'Substitute the ray and expand',
      sym: `(${O} + ${T}${D})\\cdot(${O} + ${T}${D}) = (${D}\\cdot${D})\\,${T}^2 + 2(${O}\\cdot${D})\\,${T} + ${O}\\cdot${O} = ${R}^2`,
      num: z0
        ? `${fmt(z0.a)}\\,${tilde('t')}^2 + ${fmtp(z0.b)}\\,${tilde('t')} + ${fmtp(z0.c)} = 0,\\quad ${T} = ${pow2(z0.tExp)}\\,${tilde('t')}`
        : `${fmt(s0.a)}\\,${T}^2 + ${fmtp(s0.b)}\\,${T} + ${fmtp(s0.c)} = 0`,
      why:
        'The dot product distributes like multiplication; moving r² across gives a quadratic in t. Each of these steps is taken one at a time for any centre below.' +
        (z0
          ? ` Written out for the scaled problem: squaring your numbers as given would leave the range of a double, so the library first multiplies ${multiplies(
              [
                ['D', s0.scaleD],
                ['O and r', s0.scaleL],
              ],
            )} (exact; see the steps for any centre).`
          : ''),
      terms: ['O', 'D', 't', 'r'],
    },
    {
      id: 'origin-roots',
      title: 'Its roots',
      sym: `${T} = \\dfrac{-${B} \\pm \\sqrt{${B}^2 - 4${A}${Cc}}}{2${A}}`,
      num:
        s0.valid && s0.discSign >= 0
          ? `t_0 = ${fmt(s0.t0)},\\quad t_1 = ${fmt(s0.t1)}`
          : `${DEL} ${s0.valid ? '< 0' : '= \\mathrm{NaN}'}:\\ \\text{no real roots}`,
      why: 'Now move the sphere: replacing O by L = O − C is all it takes, as the general derivation shows.',
      terms: ['t', 'a', 'b', 'c', 'Delta'],
    },
  ];
  const halfB: Step[] = [
    {
      id: 'half-b',
      title: 'The half-b form',
      sym: `${B} = 2b',\\ b' = ${D}\\cdot${L}:\\quad ${T} = \\dfrac{-b' \\pm \\sqrt{\\Delta'}}{${A}},\\quad \\Delta' = b'^2 - ${A}${Cc} = \\tfrac{${DEL}}{4}`,
      num: z
        ? `\\tilde{b}' = ${fmt(z.halfB)},\\quad \\tilde{\\Delta}' = ${fmt(z.disc)}`
        : `b' = ${fmt(s.halfB)},\\quad \\Delta' = ${fmt(s.disc)}`,
      why: 'The 2s and the 4 cancel out of the formula: fewer operations, and the same roots.',
      terms: ['b', 'D', 'L', 'a', 'c', 'Delta'],
    },
    {
      id: 'unit',
      title: 'a = 1 for a unit direction',
      sym: `|${D}| = 1 \\Rightarrow ${A} = 1:\\quad ${T} = -b' \\pm \\sqrt{b'^2 - ${Cc}}`,
      // Scaled, a is ã·2^(−2k_D) exactly, written so (divided back it may show 0 or ∞).
      num:
        z && s.scaleD !== 0
          ? `${A} = ${D}\\cdot${D} = ${pow2(-2 * s.scaleD)}\\cdot${fmtp(z.a)} \\ne 1`
          : `${A} = ${D}\\cdot${D} = ${fmt(s.a)}${s.a === 1 ? '' : ' \\ne 1'}`,
      why:
        s.a === 1
          ? 'Your D is a unit vector, so the division by a disappears.'
          : 'Your D is not a unit vector, so a ≠ 1 and the division stays (normalise D to drop it).',
      terms: ['D', 'a', 'c'],
    },
  ];
  const minTrap: Step = {
    id: 'min-trap',
    title: 'Why min(t0, t1) is wrong',
    sym: `\\min(t_0, t_1) = t_0`,
    num:
      s.discSign < 0 || !s.valid
        ? `\\min(\\mathrm{NaN}, \\mathrm{NaN}) = \\mathrm{NaN}`
        : `\\min(${fmt(s.t0)}, ${fmt(s.t1)}) = ${fmt(s.t0)}${s.t0 < tMin ? ` < t_{\\min}` : ''}`,
    why:
      s.discSign < 0 || !s.valid
        ? 'With no root, √Δ is NaN and min() returns NaN: a NaN t compares false with everything, so the miss is only caught if you test for it.'
        : s.t0 < tMin
          ? 'Here t0 is before tMin: min() returns a point behind the ray (with the origin inside, the hit is t1).'
          : 'Here min() happens to be right, because t0 is in range; move O inside the sphere to see it fail.',
    terms: ['t'],
    decides: s.t0 < tMin || s.discSign < 0,
  };
  return { origin, steps, halfB, minTrap, solved: s, caseName: s.case, summary: sphereSummary(s) };
}

export function sphereSummary(s: SphereSteps): string {
  if (s.result.hit) {
    const p = s.result.point;
    const which = s.chosen === 't1' ? 'exit t1' : 'entry t0';
    return `Sphere: hit at t = ${plain(s.result.t)} (${which}), point (${plain(p.x)}, ${plain(p.y)}, ${plain(p.z)}), ${s.result.frontFace ? 'front' : 'back'} face.`;
  }
  return `Sphere: miss, reason ${s.case}.`;
}
