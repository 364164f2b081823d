import { add, dot, length, scale, sphereSteps, type SphereSteps } from 'rayhit';
import type { SphereInput } from './sphere';
import { SYM } from './colors';
import { fmt, fmtp, plain, pow2Plain } from './fmt';
import { pow2, sphereScaleStep, tilde, times2 } from './scaled';
import type { Step } from './types';

export interface GeometricDerivation {
  readonly steps: readonly Step[];
  readonly solved: SphereSteps;
  /** t of the point of the line closest to C, that point, |C − Q|², and the half-chord in t. */
  readonly tca: number;
  readonly closest: { x: number; y: number; z: number };
  readonly d2: number;
  readonly halfChord: number | null;
  readonly summary: string;
}

const { O, D, C, t: T, r: R, a: A, Delta: DEL, L } = SYM;

export function geometricDerivation(scene: SphereInput): GeometricDerivation {
  const { ray, sphere, range } = scene;
  const s = sphereSteps(ray, sphere, range);
  // Display quantities read off the library's a, b′ and Δ′ (no second intersection routine). At
  // extreme scales they are the scaled problem's (q), which the library solved, and are carried
  // back by its exact powers of two: t by 2^(k_D − k_L), lengths by 2^−k_L.
  const z = s.scaled;
  const q = z ?? s;
  const dq = z ? z.D : ray.direction;
  const kt = z ? z.tExp : 0;
  const kL = z ? s.scaleL : 0;
  const tcaQ = -q.halfB / q.a;
  const wq = add(q.L, scale(dq, tcaQ)); // L + t_ca·D = Q − C
  const d2q = dot(wq, wq);
  const rq = z ? z.r : sphere.radius;
  const r2q = rq * rq;
  const halfChordQ = s.discSign >= 0 ? q.sqrtDisc / q.a : null;
  const tca = times2(tcaQ, kt);
  const w = { x: times2(wq.x, -kL), y: times2(wq.y, -kL), z: times2(wq.z, -kL) };
  const d2 = times2(d2q, -2 * kL);
  const dist = times2(Math.sqrt(d2q), -kL);
  const closest = add(sphere.center, w);
  const halfChord = halfChordQ === null ? null : times2(halfChordQ, kt);
  const len = length(dq);
  const [tcaS, d2S, hS, tS, rS, delS] = z
    ? ['\\tilde{t}_{ca}', '\\tilde{d}^2', '\\tilde{h}', tilde('t'), tilde('r'), "\\tilde{\\Delta}'"]
    : ['t_{ca}', 'd^2', 'h', T, R, "\\Delta'"];
  const steps: Step[] = [
    ...(z ? [sphereScaleStep(s, z)] : []),
    {
      id: 'project',
      title: 'Project C onto the ray',
      sym: `t_{ca} = \\dfrac{(${C} - ${O})\\cdot${D}}{${D}\\cdot${D}} = -\\dfrac{b'}{${A}}`,
      num: `${tcaS} = -\\dfrac{${fmt(q.halfB)}}{${fmt(q.a)}} = ${fmt(tcaQ)}`,
      why: 'The point of the line nearest the centre is where C − R(t) is perpendicular to D: one dot product, no square root.',
      terms: ['C', 'O', 'D', 'a'],
    },
    {
      id: 'distance',
      title: 'How far the line passes from C',
      sym: `d^2 = |${L} + t_{ca}${D}|^2 = \\Bigl|${L} - \\tfrac{b'}{${A}}${D}\\Bigr|^2`,
      num: `${d2S} = ${fmt(d2q)},\\quad ${rS}^2 = ${fmt(r2q)}`,
      why: 'L + t_ca·D is the vector from C to that nearest point; it is short when the line passes close, and computing it directly loses nothing.',
      terms: ['L', 'D', 'a', 'r'],
      decides: s.case === 'no-real-roots',
    },
    {
      id: 'pythagoras',
      title: 'Pythagoras gives the half-chord',
      sym: `h^2 = ${R}^2 - d^2,\\quad ${T} = t_{ca} \\pm \\dfrac{h}{|${D}|}`,
      num:
        halfChordQ === null
          ? `${hS}^2 = ${fmt(r2q)} - ${fmt(d2q)} < 0 \\Rightarrow \\text{the line misses}`
          : `${hS} = ${fmt(halfChordQ * len)},\\quad ${tS} = ${fmt(tcaQ)} \\pm ${fmt(halfChordQ)}`,
      why: 'The centre, the nearest point and a hit point form a right triangle with hypotenuse r: the half-chord is √(r² − d²).',
      terms: ['r', 't', 'D'],
    },
    {
      id: 'same-disc',
      title: 'It is the same discriminant, without cancellation',
      sym: `\\Delta' = b'^2 - ${A}c = ${A}\\,\\bigl(${R}^2 - d^2\\bigr) = \\tfrac{${DEL}}{4}`,
      num: `${delS} = ${fmtp(q.a)}\\cdot(${fmt(r2q)} - ${fmt(d2q)}) = ${fmt(q.disc)}`,
      why: 'b′² and a·c are both about |L|², huge for a distant sphere, and their difference cancels; r² − d² subtracts two numbers about r², so it keeps its digits (Ray Tracing Gems ch. 7).',
      terms: ['a', 'r', 'Delta'],
      decides: true,
    },
  ];
  if (z) {
    const k = pow2(z.tExp);
    const lost = !Number.isFinite(tca) || (halfChord !== null && !Number.isFinite(halfChord));
    steps.push({
      id: 'unscale',
      title: 'Back to your numbers',
      sym: `t_{ca} = 2^{k_D - k_L}\\,\\tilde{t}_{ca},\\quad ${T} = 2^{k_D - k_L}\\,${tilde('t')},\\quad d = 2^{-k_L}\\,\\tilde{d}`,
      num:
        halfChord === null
          ? `d = ${pow2(-kL)}\\cdot${fmt(Math.sqrt(d2q))} = ${fmt(dist)} > ${R} = ${fmt(sphere.radius)}`
          : `t_{ca} = ${k}\\cdot${fmtp(tcaQ)} = ${fmt(tca)},\\quad ${T} = ${fmt(tca)} \\pm ${k}\\cdot${fmt(halfChordQ ?? NaN)} = ${fmt(tca)} \\pm ${fmt(halfChord)}`,
      why: lost
        ? `Multiplying by ${pow2Plain(z.tExp)} is exact while the result is a double; here it passes the largest one (about 1.8 × 10³⁰⁸), so at your scale t rounds to ∞ although the scaled problem's numbers are finite.`
        : `Multiplying by a power of two only moves the exponent, so these are the scaled problem's answers at your scale, exactly${halfChord === null ? ': the line passes C farther than r, and misses' : ' (to the last bit while they stay doubles)'}.`,
      terms: ['t', 'r'],
    });
  }
  return {
    steps,
    solved: s,
    tca,
    closest,
    d2,
    halfChord,
    summary:
      halfChord === null
        ? `Geometric view: the line passes ${plain(dist)} from C, farther than r = ${plain(sphere.radius)}: no hit.`
        : `Geometric view: nearest point at t = ${plain(tca)}, half-chord ${plain(halfChord)} in t.`,
  };
}
