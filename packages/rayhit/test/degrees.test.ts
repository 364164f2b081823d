// cosSinDeg: cos and sin of degrees from the four basic operations, so every engine composes the
// same matrix (src/degrees.ts says why). Checked against a reference computed exactly enough:
// θ = (deg mod 360)·π/180 in 1200-bit fixed point (π to 120 digits, BigInt Taylor series), and
// the error measured in ulps of the exact value. The seed is printed; replay with
// RAYHIT_SEED=<seed>.
import fc from 'fast-check';
import { afterAll, describe, expect, it } from 'vitest';
import { cosSinDeg } from '../src/degrees';
import { mat4Compose } from '../src/transform';

const SEED = Number(process.env.RAYHIT_SEED ?? Math.floor(Math.random() * 2 ** 31));
console.log(`degrees.test: fast-check seed ${SEED} (replay with RAYHIT_SEED=${SEED})`);

const BITS = 1200n; // enough for a subnormal angle's sine
const ONE = 1n << BITS;
const PI_DIGITS =
  '3141592653589793238462643383279502884197169399375105820974944592307816406286208998628034825342117067982148086513282306647';
// π·2^1200, rounded down (relative error < 10^-119: far below anything measured here).
const PI = (BigInt(PI_DIGITS) * ONE) / 10n ** BigInt(PI_DIGITS.length - 1);

/** A double (|v| < 2^53) times 2^BITS, as an exact BigInt. */
function fixed(v: number): bigint {
  let k = 0n;
  while (!Number.isInteger(v)) {
    v *= 2; // exact
    k++;
  }
  return BigInt(v) << (BITS - k);
}

/** sin and cos of θ (fixed point, |θ| ≤ 2π) by Taylor series in fixed point. */
function refSinCos(theta: bigint): [cos: bigint, sin: bigint] {
  const t2 = (theta * theta) >> BITS;
  let s = theta;
  let c = ONE;
  let term = theta; // θ^n/n! for the current odd n
  let cterm = ONE; // θ^n/n! for the current even n
  for (let n = 1n; n < 200n; n += 2n) {
    cterm = -((cterm * t2) >> BITS) / (n * (n + 1n));
    term = -((term * t2) >> BITS) / ((n + 1n) * (n + 2n));
    if (cterm === 0n && term === 0n) break;
    c += cterm;
    s += term;
  }
  return [c, s];
}

/** |v − exact| in ulps of the exact value (a double's ulp at that magnitude). */
function ulps(v: number, exact: bigint): number {
  const err = fixed(v) - exact;
  const abs = exact < 0n ? -exact : exact;
  // The exponent of the exact value; a double's ulp there is 2^(e − 52), at least 2^-1074.
  const e = BigInt(abs.toString(2).length - 1) - BITS;
  const ulpShift = (e - 52n < -1074n ? -1074n : e - 52n) + BITS;
  const errAbs = err < 0n ? -err : err;
  // errAbs / 2^ulpShift, to 60 bits.
  return Number(errAbs >> (ulpShift - 60n)) / 2 ** 60;
}

const worst = { ours: 0, mathLib: 0 };
afterAll(() => {
  console.log(
    `degrees.test: worst error ${worst.ours.toFixed(3)} ulp (Math.cos/Math.sin of deg·π/180 on this engine: ${worst.mathLib.toFixed(3)} ulp)`,
  );
});

/** The reference is exact for r·π/180 with r = deg mod 360 (r is exact). */
function check(deg: number): void {
  const r = deg % 360;
  if (r % 90 === 0) {
    // A quarter turn: exact 0 and ±1 (the reference, with π rounded, would be ~1e-119 off).
    const k = (((r / 90) % 4) + 4) % 4;
    const want = [
      [1, 0],
      [0, 1],
      [-1, 0],
      [0, -1],
    ][k]!;
    const got = cosSinDeg(deg);
    if (got[0] !== want[0] || got[1] !== want[1]) throw new Error(`cosSinDeg(${deg}) = [${got}]`);
    return;
  }
  const theta = (fixed(r) * PI) / (180n * ONE);
  const [ec, es] = refSinCos(theta);
  const [c, s] = cosSinDeg(deg);
  const e = Math.max(ulps(c, ec), ulps(s, es));
  worst.ours = Math.max(worst.ours, e);
  const rad = (r * Math.PI) / 180;
  worst.mathLib = Math.max(worst.mathLib, ulps(Math.cos(rad), ec), ulps(Math.sin(rad), es));
  if (!(e <= 1.5))
    throw new Error(`cosSinDeg(${deg}) = [${c}, ${s}]: ${e} ulp from the exact value`);
}

describe('cosSinDeg', () => {
  it('is exact at quarter turns, and their zeros are +0', () => {
    const cases: Array<[number, number, number]> = [
      [0, 1, 0],
      [90, 0, 1],
      [180, -1, 0],
      [270, 0, -1],
      [360, 1, 0],
      [-90, 0, -1],
      [-180, -1, 0],
      [-270, 0, 1],
      [450, 0, 1],
      [-720, 1, 0],
      [-0, 1, 0],
      [360 * 2 ** 60, 1, 0],
    ];
    for (const [deg, c, s] of cases) {
      const got = cosSinDeg(deg);
      expect([deg, Object.is(got[0], c), Object.is(got[1], s)]).toEqual([deg, true, true]);
    }
  });

  it('gives NaN, never a number, for a non-finite angle', () => {
    for (const deg of [NaN, Infinity, -Infinity]) {
      const [c, s] = cosSinDeg(deg);
      expect([Number.isNaN(c), Number.isNaN(s)]).toEqual([true, true]);
    }
  });

  it('is within 1.5 ulp of the exact value at hand-picked angles', () => {
    for (const deg of [
      30,
      45,
      60,
      -45,
      44.999999,
      45.000001,
      135,
      1,
      1e-6,
      1e-40,
      359.9999999,
      1e22,
      -1e15 - 0.5,
    ])
      check(deg);
  });

  it('is within 1.5 ulp of the exact value at random angles (seed printed)', () => {
    const angle = fc.oneof(
      fc.double({ min: -720, max: 720, noNaN: true }),
      fc.double({ min: -1e300, max: 1e300, noNaN: true }),
      fc
        .double({ min: -1e-30, max: 1e-30, noNaN: true })
        .filter((x) => x === 0 || Math.abs(x) > 1e-90),
      fc.integer({ min: -100000, max: 100000 }).map((k) => k * 15),
      fc.integer({ min: -1000, max: 1000 }).map((k) => k * 45 + 1e-9),
    );
    fc.assert(
      fc.property(angle, (deg) => {
        check(deg);
      }),
      { seed: SEED, numRuns: 5000 },
    );
  });

  it('makes mat4Compose give exact quarter-turn matrices', () => {
    // Rz(90°): x → y, y → −x.
    expect(mat4Compose({ x: 0, y: 0, z: 0 }, { x: 0, y: 0, z: 90 }, { x: 1, y: 1, z: 1 })).toEqual([
      0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1,
    ]);
  });
});
