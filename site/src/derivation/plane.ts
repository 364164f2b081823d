import { at, planeSteps, type PlaneSteps, type ReasonName } from 'rayhit';
import type { SceneParts } from '../state/scene';
import { col, SYM } from './colors';
import { fmt, fmtp, fmtVec, plain } from './fmt';
import { planeScaleStep, planeUnscaleStep, tilde } from './scaled';
import type { Step } from './types';

export interface PlaneDerivation {
  readonly steps: readonly Step[];
  readonly origin: readonly Step[];
  readonly solved: PlaneSteps;
  readonly originSolved: PlaneSteps;
  readonly caseName: ReasonName;
  readonly summary: string;
}

const { O, D, n: N, P0, t: T } = SYM;
const W = '\\tilde{\\mathbf{W}}';

/** Why the current case is what it is, in one sentence. */
export function planeCaseWhy(s: PlaneSteps): string {
  switch (s.case) {
    case 'hit':
      return 't lies in [tMin, tMax]: the ray hits the plane.';
    case 'parallel':
      // The kernel's own n·D: divided back from a scaled problem it may have underflowed to 0.
      if ((s.scaled ?? s).denom !== 0) {
        return 'D·n is so small that the quotient is not a finite number: the ray is parallel to within rounding, and no finite t exists.';
      }
      return s.tRaw === Infinity
        ? 'D·n = 0 and the origin is off the plane: the ray never reaches it. Unchecked, the division gives +∞, which passes t ≥ tMin: a false hit at infinity.'
        : 'D·n = 0 and the origin is off the plane: the ray never reaches it. Unchecked, the division gives −∞ here (rejected as behind by luck); flip n or the sign of zero and it is +∞, a false hit.';
    case 'in-plane':
      return 'D·n = 0 and n·(P₀ − O) = 0: the whole ray lies in the plane, every t solves the equation (0/0 = NaN if unchecked), so there is no single hit.';
    case 'behind':
      return 't < tMin: the plane is behind the ray’s start.';
    case 'beyond':
      return 't > tMax: the plane is past the end of the range.';
    case 'invalid-input':
      return s.overflow
        ? 't is finite, but the hit’s point O + tD is past the largest double (about 1.8 × 10³⁰⁸): there is no point to report, so the library answers invalid-input rather than a hit at infinity.'
        : 'The input is invalid (a zero direction or normal, or tMin > tMax): the library refuses it.';
    default:
      return '';
  }
}

function rangeTex(tMin: number, tMax: number): string {
  return `[${fmt(tMin)},\\ ${fmt(tMax)}]`;
}

function decideTex(s: PlaneSteps, tMin: number, tMax: number): string {
  const z = s.scaled;
  switch (s.case) {
    case 'hit':
      return `${T} = ${fmt(s.t)} \\in ${rangeTex(tMin, tMax)} \\Rightarrow \\text{hit}`;
    case 'parallel':
      if (z && z.denom === 0) {
        return `${tilde('D')}\\cdot${tilde('n')} = 0,\\ ${W}\\cdot${tilde('n')} = ${fmt(z.numer)} \\ne 0 \\Rightarrow \\text{parallel}`;
      }
      return s.denom === 0
        ? `${D}\\cdot${N} = 0,\\ (${P0} - ${O})\\cdot${N} = ${fmt(s.numer)} \\ne 0 \\Rightarrow \\text{parallel}`
        : `${T} = ${fmt(s.tRaw)} \\text{ is not finite} \\Rightarrow \\text{parallel}`;
    case 'in-plane':
      return `${D}\\cdot${N} = 0,\\ (${P0} - ${O})\\cdot${N} = 0 \\Rightarrow \\text{in-plane}`;
    case 'behind':
      return `${T} = ${fmt(s.tRaw)} < t_{\\min} = ${fmt(tMin)} \\Rightarrow \\text{behind}`;
    case 'beyond':
      return `${T} = ${fmt(s.tRaw)} > t_{\\max} = ${fmt(tMax)} \\Rightarrow \\text{beyond}`;
    default:
      return s.overflow
        ? `${T} = ${fmt(s.tRaw)},\\ ${O} + ${T}${D} \\text{ is not finite} \\Rightarrow \\text{invalid input}`
        : `\\text{invalid input}`;
  }
}

function dotTex(
  a: { x: number; y: number; z: number },
  b: { x: number; y: number; z: number },
): string {
  return `${fmtp(a.x)}\\cdot${fmtp(b.x)} + ${fmtp(a.y)}\\cdot${fmtp(b.y)} + ${fmtp(a.z)}\\cdot${fmtp(b.z)}`;
}

export type PlaneInput = SceneParts<'ray' | 'range' | 'plane'>;

export function planeDerivation(scene: PlaneInput): PlaneDerivation {
  const { ray, range, plane } = scene;
  const { origin: o, direction: d } = ray;
  const { point: p, normal: n } = plane;
  const s = planeSteps(ray, plane, range);
  const originPlane = { point: { x: 0, y: 0, z: 0 }, normal: { x: 0, y: 1, z: 0 } };
  const s0 = planeSteps(ray, originPlane, range);
  const { tMin, tMax } = range;

  const origin: Step[] = [
    {
      id: 'origin-eq',
      title: 'A plane through the origin',
      sym: `\\mathbf{P}\\cdot${N} = 0,\\quad ${N} = (0,\\, 1,\\, 0) \\;\\Leftrightarrow\\; P_y = 0`,
      num: `\\mathbf{P}\\cdot(0,\\, 1,\\, 0) = P_y = 0`,
      why: 'P·n = 0 says "P is perpendicular to n", which describes the plane only when it passes through the origin (P₀ = 0).',
      terms: ['n'],
    },
    {
      id: 'origin-sub',
      title: 'Substitute the ray',
      sym: `(${O} + ${T}${D})\\cdot${N} = O_y + ${T}\\,D_y = 0`,
      num: `${fmt(o.y)} + ${T}\\cdot${fmtp(d.y)} = 0`,
      why: 'The hit is a point of the ray that also satisfies the plane equation.',
      terms: ['O', 'D', 't', 'n'],
    },
    {
      id: 'origin-solve',
      title: 'Solve the linear equation',
      sym: `${T} = \\dfrac{-O_y}{D_y}`,
      num: `${T} = \\dfrac{${fmt(s0.numer)}}{${fmt(s0.denom)}} = ${fmt(s0.tRaw)}`,
      why:
        s0.denom === 0
          ? 'D_y = 0: the ray runs parallel to this plane; the division gives ±∞ or NaN at run time, not an error.'
          : 'One equation, one unknown, degree one: a single division.',
      terms: ['O', 'D', 't'],
      decides: true,
    },
  ];

  // At extreme scales the numeric lines from 'scale' to 'unscale' are the scaled problem's, which
  // the library solved: its dot products are the reader's times one power of two, t is the same.
  const z = s.scaled;
  const q = z ?? s;
  const denomZero = s.valid && q.denom === 0;
  const steps: Step[] = [
    {
      id: 'eq',
      title: 'Any plane',
      sym: `(\\mathbf{P} - ${P0})\\cdot${N} = 0`,
      num: `(\\mathbf{P} - ${fmtVec(p)})\\cdot${fmtVec(n)} = 0`,
      why: 'P is on the plane when the vector from P₀ to P is perpendicular to n; P·n alone is zero only for a plane through the origin.',
      terms: ['P0', 'n'],
    },
    {
      id: 'substitute',
      title: 'Substitute the ray',
      sym: `(${O} + ${T}\\,${D} - ${P0})\\cdot${N} = 0`,
      num: `(${fmtVec(o)} + ${T}\\,${fmtVec(d)} - ${fmtVec(p)})\\cdot${fmtVec(n)} = 0`,
      why: 'Every point of the ray is O + tD; we want the t whose point lies on the plane.',
      terms: ['O', 'D', 't', 'P0', 'n'],
    },
    ...(z ? [planeScaleStep(s, z)] : []),
    {
      id: 'distribute',
      title: 'Expand the dot product',
      sym: `(${O} - ${P0})\\cdot${N} + (${T}\\,${D})\\cdot${N} = 0`,
      // Braces keep each tuple on one line: a narrow screen breaks the line between terms only.
      num: z
        ? `-{${fmtVec(z.W)}}\\cdot{${fmtVec(z.n)}} + (${T}\\,{${fmtVec(z.D)}})\\cdot{${fmtVec(z.n)}} = 0`
        : `({${fmtVec(o)}} - {${fmtVec(p)}})\\cdot{${fmtVec(n)}} + (${T}\\,{${fmtVec(d)}})\\cdot{${fmtVec(n)}} = 0`,
      why: 'Group the vector as (O − P₀) + tD; the dot product distributes over a sum, (u + v)·n = u·n + v·n, so one product becomes two: a part without t and a part with it.',
      terms: ['O', 'P0', 'n', 't', 'D'],
    },
    {
      id: 'factor',
      title: 'Take t out',
      sym: `(${O} - ${P0})\\cdot${N} + ${T}\\,(${D}\\cdot${N}) = 0`,
      num: `${fmtp(-q.numer)} + ${T}\\cdot${fmtp(q.denom)} = 0`,
      why: 'A scalar factor comes out of a dot product, (tD)·n = t(D·n): both dot products are now plain numbers, and what is left is linear in t.',
      terms: ['O', 'P0', 'n', 't', 'D'],
    },
    {
      id: 'dots',
      title: 'Two numbers decide everything',
      sym: `${D}\\cdot${N} = D_x n_x + D_y n_y + D_z n_z,\\qquad (${P0} - ${O})\\cdot${N}`,
      num: z
        ? `${tilde('D')}\\cdot${tilde('n')} = ${dotTex(z.D, z.n)} = ${col('D', fmt(z.denom))},\\qquad ${W}\\cdot${tilde('n')} = ${fmt(z.numer)}`
        : `${D}\\cdot${N} = ${dotTex(d, n)} = ${col('D', fmt(s.denom))},\\qquad (${P0} - ${O})\\cdot${N} = ${fmt(s.numer)}`,
      why: 'D·n is how fast the ray approaches the plane; n·(P₀ − O) is how far the origin is from it (in units of |n|).',
      terms: ['D', 'n', 'P0', 'O'],
    },
    {
      id: 'isolate',
      title: 'Isolate the t term',
      sym: `${T}\\,(${D}\\cdot${N}) = (${P0} - ${O})\\cdot${N}`,
      num: `${T}\\cdot${fmtp(q.denom)} = ${fmt(q.numer)}`,
      why: 'Subtracting the same number from both sides keeps an equation true: (O − P₀)·n moves across as −(O − P₀)·n = (P₀ − O)·n, and the t term stands alone on the left.',
      terms: ['t', 'D', 'n', 'P0', 'O'],
    },
    {
      id: 'divide',
      title: 'Divide by D·n: one division, no quadratic',
      sym: `${T} = \\dfrac{(${P0} - ${O})\\cdot${N}}{${D}\\cdot${N}}`,
      num: `${T} = \\dfrac{${fmt(q.numer)}}{${fmt(q.denom)}} = ${fmt(q.tRaw)}`,
      why: !denomZero
        ? 'Dividing both sides by the same nonzero number keeps an equation true: with D·n ≠ 0 this linear equation has exactly one solution, and no quadratic formula is needed.'
        : Number.isNaN(s.tRaw)
          ? 'Division by zero is not a compile error: 0/0 is NaN at run time, and NaN fails every comparison, so an unchecked program silently calls it a miss — test D·n = 0 first.'
          : 'Division by zero is not a compile error: IEEE 754 gives ±∞ at run time (the sign follows the signs of the numerator and of the zero), and +∞ ≥ tMin would count as a hit if unchecked — test D·n = 0 first.',
      terms: ['t', 'P0', 'O', 'n', 'D'],
    },
    ...(z ? [planeUnscaleStep(s, z)] : []),
    {
      id: 'decide',
      title: 'Decide the case',
      sym: `${D}\\cdot${N} = 0 \\Rightarrow \\text{parallel or in-plane};\\ \\text{else hit} \\iff t_{\\min} \\le ${T} \\le t_{\\max}`,
      num: decideTex(s, tMin, tMax),
      why: planeCaseWhy(s),
      terms: ['D', 'n', 't'],
      decides: true,
    },
  ];
  if (s.result.hit) {
    const r = s.result;
    steps.push({
      id: 'side',
      title: 'Which side was hit',
      sym: `\\text{frontFace} \\iff ${D}\\cdot\\hat{${N}} < 0`,
      num: `${D}\\cdot\\hat{${N}} = ${dotTex(d, r.normal)} ${r.frontFace ? '<' : '\\ge'} 0 \\Rightarrow \\text{${r.frontFace ? 'front' : 'back'} face}`,
      why: r.frontFace
        ? 'The ray travels against the normal: it arrives on the side n points to.'
        : 'The ray travels along the normal: it arrives from the back; flip n for shading.',
      terms: ['D', 'n'],
    });
  }
  return { steps, origin, solved: s, originSolved: s0, caseName: s.case, summary: planeSummary(s) };
}

export function planeSummary(s: PlaneSteps): string {
  if (s.result.hit) {
    const p = s.result.point;
    return `Plane: hit at t = ${plain(s.t)}, point (${plain(p.x)}, ${plain(p.y)}, ${plain(p.z)}), ${s.result.frontFace ? 'front' : 'back'} face.`;
  }
  return `Plane: miss, reason ${s.case}.`;
}

/** The point at the raw t (for drawing a behind/beyond marker); null when not finite. */
export function rawPoint(
  scene: SceneParts<'ray'>,
  t: number,
): { x: number; y: number; z: number } | null {
  return Number.isFinite(t) ? at(scene.ray.origin, scene.ray.direction, t) : null;
}
