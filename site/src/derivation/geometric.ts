import { add, dot, length, scale, sphereSteps, type SphereSteps } from 'rayhit';
import type { Scene } from '../state/scene';
import { sym } from './colors';
import { fmt, fmtp, plain } from './fmt';
import { scaledNote } from './scaled';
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

const O = sym('O');
const D = sym('D');
const C = sym('C');
const T = sym('t');
const R = sym('r');
const A = sym('a');
const DEL = sym('Delta');
const L = sym('L');

export function geometricDerivation(scene: Scene): GeometricDerivation {
  const { ray, sphere, range } = scene;
  const s = sphereSteps(ray, sphere, range);
  const d = ray.direction;
  // Display quantities read off the library's a, b′ and Δ′ (no second intersection routine).
  const tca = -s.halfB / s.a;
  const w = add(s.L, scale(d, tca)); // L + t_ca·D = Q − C
  const d2 = dot(w, w);
  const closest = add(sphere.center, w);
  const r2 = sphere.radius * sphere.radius;
  const halfChord = s.discSign >= 0 ? s.sqrtDisc / s.a : null;
  const len = length(d);
  const steps: Step[] = [
    {
      id: 'project',
      title: 'Project C onto the ray',
      sym: `t_{ca} = \\dfrac{(${C} - ${O})\\cdot${D}}{${D}\\cdot${D}} = -\\dfrac{b'}{${A}}`,
      num: `t_{ca} = -\\dfrac{${fmt(s.halfB)}}{${fmt(s.a)}} = ${fmt(tca)}`,
      why: 'The point of the line nearest the centre is where C − R(t) is perpendicular to D: one dot product, no square root.',
      terms: ['C', 'O', 'D', 'a'],
    },
    {
      id: 'distance',
      title: 'How far the line passes from C',
      sym: `d^2 = |${L} + t_{ca}${D}|^2 = \\Bigl|${L} - \\tfrac{b'}{${A}}${D}\\Bigr|^2`,
      num: `d^2 = ${fmt(d2)},\\quad ${R}^2 = ${fmt(r2)}`,
      why: 'L + t_ca·D is the vector from C to that nearest point; it is short when the line passes close, and computing it directly loses nothing.',
      terms: ['L', 'D', 'a', 'r'],
      decides: s.case === 'no-real-roots',
    },
    {
      id: 'pythagoras',
      title: 'Pythagoras gives the half-chord',
      sym: `h^2 = ${R}^2 - d^2,\\quad ${T} = t_{ca} \\pm \\dfrac{h}{|${D}|}`,
      num:
        halfChord === null
          ? `h^2 = ${fmt(r2)} - ${fmt(d2)} < 0 \\Rightarrow \\text{the line misses}`
          : `h = ${fmt(halfChord * len)},\\quad ${T} = ${fmt(tca)} \\pm ${fmt(halfChord)}`,
      why: 'The centre, the nearest point and a hit point form a right triangle with hypotenuse r: the half-chord is √(r² − d²).',
      terms: ['r', 't', 'D'],
    },
    {
      id: 'same-disc',
      title: 'It is the same discriminant, without cancellation',
      sym: `\\Delta' = b'^2 - ${A}c = ${A}\\,\\bigl(${R}^2 - d^2\\bigr) = \\tfrac{${DEL}}{4}`,
      num: `\\Delta' = ${fmtp(s.a)}\\cdot(${fmt(r2)} - ${fmt(d2)}) = ${fmt(s.disc)}`,
      why:
        'b′² and a·c are both about |L|², huge for a distant sphere, and their difference cancels; r² − d² subtracts two numbers about r², so it keeps its digits (Ray Tracing Gems ch. 7).' +
        scaledNote(s),
      terms: ['a', 'r', 'Delta'],
      decides: true,
    },
  ];
  return {
    steps,
    solved: s,
    tca,
    closest,
    d2,
    halfChord,
    summary:
      halfChord === null
        ? `Geometric view: the line passes ${plain(Math.sqrt(d2))} from C, farther than r = ${plain(sphere.radius)}: no hit.`
        : `Geometric view: nearest point at t = ${plain(tca)}, half-chord ${plain(halfChord)} in t.`,
  };
}
