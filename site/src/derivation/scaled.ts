// The steps that frame a scaled problem: at extreme scales the library multiplies some inputs by
// exact powers of two before squaring them, and the derivation is then written out for the
// scaled problem the library solved (tilded symbols), between a line that says what was scaled
// and a line that carries the answer back to the reader's numbers.
import type { PlaneScaled, PlaneSteps, SphereScaled, SphereSteps } from 'rayhit';
import { SYM, TERM_TEX, col, type Term } from './colors';
import { fmt, fmtp, fmtVec, plain, pow2Plain } from './fmt';
import type { Step } from './types';

/** The scaled problem's symbol for a term: the term's own symbol with a tilde, in its colour. */
export function tilde(term: Term): string {
  return col(term, `\\tilde{${TERM_TEX[term]}}`);
}

/** 2^{k} as TeX, the exponent written by the formatter. */
export function pow2(k: number): string {
  return `2^{${fmt(k)}}`;
}

/** x·2^k for display, in two factors so that neither overflows on its own (|k| ≤ 2046). */
export function times2(x: number, k: number): number {
  const h = Math.trunc(k / 2);
  return x * 2 ** h * 2 ** (k - h);
}

/**
 * What the reader's own values would have come out as, for those the scaling saved: 0, a
 * subnormal with digits lost, or ∞ where the library's scaled value is a finite nonzero number.
 */
function lostAtYourScale(items: readonly [string, number, number][]): string {
  const said = items
    .filter(
      ([, yours, scaled]) =>
        Number.isFinite(scaled) &&
        scaled !== 0 &&
        (!Number.isFinite(yours) || Math.abs(yours) < 2 ** -1022),
    )
    .map(
      ([what, yours], i) =>
        `${what} ${i === 0 ? 'would come out as' : 'as'} ${plain(yours)}${yours !== 0 && Number.isFinite(yours) ? ' (digits lost)' : ''}`,
    );
  const list = said.length > 1 ? `${said.slice(0, -1).join(', ')} and ${said.at(-1)}` : said[0];
  return list ? `: written out at your scale, ${list}` : '';
}

/** "D by 2⁵³², and L and r by 2⁻¹", leaving out what the library did not scale. */
export function multiplies(parts: readonly [string, number][]): string {
  return parts
    .filter(([, k]) => k !== 0)
    .map(([what, k]) => `${what} by ${pow2Plain(k)}`)
    .join(', and ');
}

const EXACT =
  'A power of two only moves the exponent, so nothing is rounded and every sign, zero and root is kept; the lines below are this scaled problem, with the library’s own numbers.';

/** The first step of a scaled sphere derivation: what was multiplied by which power of two. */
export function sphereScaleStep(s: SphereSteps, z: SphereScaled): Step {
  const { D, L, r: R, t: T } = SYM;
  const lost = lostAtYourScale([
    ['a = D·D', s.a, z.a],
    ['b′', s.halfB, z.halfB],
    ['c', s.c, z.c],
    ['Δ′', s.disc, z.disc],
  ]);
  return {
    id: 'scale',
    title: 'Scale first, by exact powers of two',
    sym: `${tilde('D')} = 2^{k_D}${D},\\ ${tilde('L')} = 2^{k_L}${L},\\ ${tilde('r')} = 2^{k_L}${R}:\\quad |${tilde('L')} + ${tilde('t')}${tilde('D')}|^2 = ${tilde('r')}^2,\\ ${T} = 2^{k_D - k_L}\\,${tilde('t')}`,
    num: `${tilde('D')} = ${pow2(s.scaleD)}\\,${D} = ${fmtVec(z.D)},\\quad ${tilde('L')} = ${pow2(s.scaleL)}\\,${L} = ${fmtVec(z.L)},\\quad ${tilde('r')} = ${fmt(z.r)}`,
    why: `The library computes with your numbers as given only while their squares stay far enough inside the range of a double that a product of two of them, like a·c, is still accurate; yours do not${lost}. So it first multiplies ${multiplies(
      [
        ['D', s.scaleD],
        ['L and r', s.scaleL],
      ],
    )}. ${EXACT}`,
    terms: ['D', 'L', 'r', 't'],
  };
}

/** The last step of a scaled sphere derivation: the roots carried back to the reader's t. */
export function sphereUnscaleStep(s: SphereSteps, z: SphereScaled): Step {
  const k = pow2(z.tExp);
  const real = z.t0 === z.t0;
  const lost = real && (!Number.isFinite(s.t0) || !Number.isFinite(s.t1));
  return {
    id: 'unscale',
    title: 'Back to your t',
    sym: `${SYM.t} = 2^{k_D - k_L}\\,${tilde('t')}`,
    num: real
      ? `t_0 = ${k}\\cdot${fmtp(z.t0)} = ${fmt(s.t0)},\\quad t_1 = ${k}\\cdot${fmtp(z.t1)} = ${fmt(s.t1)}`
      : `${tilde('Delta')} < 0:\\ \\text{no root to carry back}`,
    why: !real
      ? `With no real root there is nothing to carry back: Δ is Δ̃ times ${pow2Plain(-2 * (s.scaleD + s.scaleL))}, a positive number, so it has the same sign.`
      : lost
        ? `Multiplying by ${pow2Plain(z.tExp)} is exact while the result is a double; here it is past the largest one (about 1.8 × 10³⁰⁸), so your t rounds to ∞ although the scaled roots are finite.`
        : `Multiplying by ${pow2Plain(z.tExp)} only moves the exponent: these are the library's own t0 and t1 for your numbers, bit for bit.`,
    terms: ['t'],
  };
}

/** The first step of a scaled plane derivation. */
export function planeScaleStep(s: PlaneSteps, z: PlaneScaled): Step {
  const { D, n: N, O, P0 } = SYM;
  const W = '\\tilde{\\mathbf{W}}';
  const lost = lostAtYourScale([
    ['n·D', s.denom, z.denom],
    ['n·(P₀ − O)', s.numer, z.numer],
  ]);
  return {
    id: 'scale',
    title: 'Scale first, by exact powers of two',
    sym: `${tilde('n')} = 2^{k_n}${N},\\ ${tilde('D')} = 2^{k_W}${D},\\ ${W} = 2^{k_W}(${P0} - ${O}):\\quad ${W}\\cdot${tilde('n')} = 2^{k_n + k_W}\\,(${P0} - ${O})\\cdot${N},\\ ${tilde('D')}\\cdot${tilde('n')} = 2^{k_n + k_W}\\,${D}\\cdot${N}`,
    num: `${tilde('n')} = ${pow2(z.scaleN)}\\,${N} = ${fmtVec(z.n)},\\quad ${tilde('D')} = ${pow2(z.scaleW)}\\,${D} = ${fmtVec(z.D)},\\quad ${W} = ${fmtVec(z.W)}`,
    why: `The library multiplies your vectors as given only while their squared lengths stay far enough inside the range of a double that every product of two components is still accurate; yours do not${lost}. So it first multiplies ${multiplies(
      [
        ['n', z.scaleN],
        ['D and P₀ − O', z.scaleW],
      ],
    )}. Both dot products are then your own times the same ${pow2Plain(z.scaleN + z.scaleW)}. ${EXACT}`,
    terms: ['n', 'D', 'P0', 'O'],
  };
}

/** The last plane step before the case is decided: the common power of two cancels from t. */
export function planeUnscaleStep(s: PlaneSteps, z: PlaneScaled): Step {
  const { D, n: N, O, P0, t: T } = SYM;
  const k = z.scaleN + z.scaleW;
  return {
    id: 'unscale',
    title: 'Back to your numbers: the powers of two cancel',
    sym: `${T} = \\dfrac{2^{k_n + k_W}\\,(${P0} - ${O})\\cdot${N}}{2^{k_n + k_W}\\,${D}\\cdot${N}} = \\dfrac{(${P0} - ${O})\\cdot${N}}{${D}\\cdot${N}}`,
    num: `(${P0} - ${O})\\cdot${N} = ${pow2(-k)}\\cdot${fmtp(z.numer)},\\quad ${D}\\cdot${N} = ${pow2(-k)}\\cdot${fmtp(z.denom)},\\quad ${T} = ${fmt(z.tRaw)}`,
    why: `Your two dot products are the scaled ones times ${pow2Plain(-k)}, so their quotient is the same t, exactly; divided back to your scale they come out as ${plain(s.numer)} and ${plain(s.denom)}.`,
    terms: ['P0', 'O', 'n', 'D', 't'],
  };
}
