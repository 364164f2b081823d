import { at, length } from 'rayhit';
import type { SceneParts } from '../state/scene';
import { SYM } from './colors';
import { fmt, fmtp, fmtVec, plain } from './fmt';
import type { Step } from './types';

export interface RayDerivation {
  readonly steps: readonly Step[];
  readonly probe: { x: number; y: number; z: number };
  readonly dirLength: number;
  readonly summary: string;
}

export type RayInput = SceneParts<'ray' | 'tProbe'>;

export function rayDerivation(scene: RayInput): RayDerivation {
  const { origin: o, direction: d } = scene.ray;
  const t = scene.tProbe;
  const p = at(o, d, t);
  const len = length(d);
  const { O, D, t: T } = SYM;
  const unit = len === 1;
  const steps: Step[] = [
    {
      id: 'ray',
      title: 'A ray is a point and a direction',
      sym: `\\mathbf{R}(${T}) = ${O} + ${T}\\,${D}`,
      num: `\\mathbf{R}(${T}) = ${fmtVec(o)} + ${T}\\,${fmtVec(d)}`,
      why: 'Start at O and move t steps of D: every point of the line is O + tD for one real t.',
      terms: ['O', 'D', 't'],
    },
    {
      id: 'probe',
      title: 'One value of t is one point',
      sym: `\\mathbf{R}(${T}) = ${O} + ${T}\\,${D}`,
      num: `\\mathbf{R}(${fmt(t)}) = ${fmtVec(o)} + ${fmtp(t)}\\,${fmtVec(d)} = ${fmtVec(p)}`,
      why:
        t < 0
          ? 'A negative t lies behind the origin: it is on the line but not on the ray, which is why a hit needs t ≥ tMin ≥ 0.'
          : 'A t ≥ 0 lies ahead of the origin, on the ray itself.',
      terms: ['O', 'D', 't'],
      decides: true,
    },
    {
      id: 'units',
      title: 't is a distance only when |D| = 1',
      sym: `|\\mathbf{R}(${T}) - ${O}| = |${T}|\\,|${D}|`,
      num: `|\\mathbf{R}(${fmt(t)}) - ${O}| = ${fmt(Math.abs(t))} \\cdot ${fmt(len)} = ${fmt(Math.abs(t) * len)}`,
      why: unit
        ? 'Here |D| = 1, so t is exactly the distance travelled from O.'
        : 'Here |D| ≠ 1, so t counts steps of length |D|, not distance; normalise D if you need distances.',
      terms: ['O', 'D', 't'],
    },
  ];
  return {
    steps,
    probe: p,
    dirLength: len,
    summary: `At t = ${plain(t)} the point is (${plain(p.x)}, ${plain(p.y)}, ${plain(p.z)}); |D| = ${plain(len)}${unit ? ', so t is a distance' : ', so t is not a distance'}.`,
  };
}
