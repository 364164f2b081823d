import { describe, expect, it } from 'vitest';
import {
  REASON_CODE,
  intersectPlaneBatch,
  intersectRayPlane,
  intersectRaySphere,
  intersectSphereBatch,
} from '../src/index.js';

function rays(kind: typeof Float64Array | typeof Float32Array, n: number, seed: number) {
  let s = seed;
  const rnd = () => ((s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 2 ** 32) * 2 - 1;
  const out = {
    ox: new kind(n),
    oy: new kind(n),
    oz: new kind(n),
    dx: new kind(n),
    dy: new kind(n),
    dz: new kind(n),
  };
  for (let i = 0; i < n; i++) {
    out.ox[i] = rnd() * 3;
    out.oy[i] = rnd() * 3;
    out.oz[i] = -6 + rnd();
    out.dx[i] = rnd() * 0.5;
    out.dy[i] = rnd() * 0.5;
    out.dz[i] = 1;
  }
  return out;
}

describe('batch kernels', () => {
  for (const kind of [Float64Array, Float32Array]) {
    it(`agree ray by ray with the scalar functions (${kind.name})`, () => {
      const n = 2000;
      const r = rays(kind, n, 12345);
      r.dx[7] = NaN; // one bad ray: reason 6, the rest unaffected
      const sphere = { center: { x: 0.5, y: 0, z: 0 }, radius: 1.5 };
      const plane = { point: { x: 0, y: -1, z: 0 }, normal: { x: 0, y: 1, z: 0.2 } };
      const range = { tMin: 0, tMax: 50 };
      for (const [batch, scalar, prim] of [
        [intersectSphereBatch, intersectRaySphere, sphere],
        [intersectPlaneBatch, intersectRayPlane, plane],
      ] as const) {
        const out = {
          t: new kind(n),
          reason: new Uint8Array(n),
          nx: new kind(n),
          ny: new kind(n),
          nz: new kind(n),
        };
        const hits = (batch as typeof intersectSphereBatch)(r, prim as never, range, out);
        let counted = 0;
        for (let i = 0; i < n; i++) {
          const ray = {
            origin: { x: r.ox[i]!, y: r.oy[i]!, z: r.oz[i]! },
            direction: { x: r.dx[i]!, y: r.dy[i]!, z: r.dz[i]! },
          };
          const s = (scalar as typeof intersectRaySphere)(ray, prim as never, range);
          if (s.hit) {
            counted++;
            expect(out.reason[i]).toBe(0);
            expect(out.t[i]).toBe(kind === Float64Array ? s.t : Math.fround(s.t));
            expect(out.nx[i]).toBe(kind === Float64Array ? s.normal.x : Math.fround(s.normal.x));
          } else {
            expect(out.reason[i]).toBe(REASON_CODE[s.reason]);
            expect(out.t[i]).toBeNaN();
          }
        }
        expect(hits).toBe(counted);
        expect(hits).toBeGreaterThan(100);
        expect(out.reason[7]).toBe(REASON_CODE['invalid-input']);
      }
    });
  }

  it('works on a sub-range and leaves the rest untouched', () => {
    const r = rays(Float64Array, 10, 1);
    const out = { t: new Float64Array(10).fill(-1), reason: new Uint8Array(10).fill(99) };
    intersectSphereBatch(r, { center: { x: 0, y: 0, z: 0 }, radius: 2 }, undefined, out, 2, 5);
    expect(out.reason[0]).toBe(99);
    expect(out.reason[5]).toBe(99);
    expect(out.reason[3]).not.toBe(99);
  });

  it('throws a RangeError naming the field for mismatched lengths', () => {
    const r = { ...rays(Float64Array, 10, 1), dz: new Float64Array(9) };
    const out = { t: new Float64Array(10), reason: new Uint8Array(10) };
    expect(() =>
      intersectSphereBatch(r, { center: { x: 0, y: 0, z: 0 }, radius: 1 }, undefined, out),
    ).toThrow(/rays\.dz/);
    const short = { t: new Float64Array(3), reason: new Uint8Array(10) };
    expect(() =>
      intersectPlaneBatch(
        rays(Float64Array, 10, 1),
        { point: { x: 0, y: 0, z: 0 }, normal: { x: 0, y: 1, z: 0 } },
        undefined,
        short,
      ),
    ).toThrow(/out\.t/);
  });
});
