// One batch check shared by the property tests: the scenes' rays as one float64 batch, and
// every element of the batch's answer equal to the scalar function's answer for its ray.
import { expect } from 'vitest';
import {
  REASONS,
  type BatchOutput,
  type Intersection,
  type Ray,
  type RayBatch,
} from '../../src/index.js';
import type { V3 } from '../../../../vectors/oracle.js';

interface RayScene {
  readonly origin: V3;
  readonly direction: V3;
}

/** Runs the scenes' rays through `batch` and expects each element to equal `scalar(ray)`. */
export function expectBatchMatchesScalar(
  scenes: readonly RayScene[],
  batch: (rays: RayBatch, out: BatchOutput) => void,
  scalar: (ray: Ray) => Intersection,
): void {
  const n = scenes.length;
  const col = (f: (s: RayScene) => number) => Float64Array.from(scenes, f);
  const rays = {
    ox: col((s) => s.origin[0]),
    oy: col((s) => s.origin[1]),
    oz: col((s) => s.origin[2]),
    dx: col((s) => s.direction[0]),
    dy: col((s) => s.direction[1]),
    dz: col((s) => s.direction[2]),
  };
  const out = { t: new Float64Array(n), reason: new Uint8Array(n) };
  batch(rays, out);
  for (let i = 0; i < n; i++) {
    const [x, y, z] = scenes[i]!.origin;
    const [dx, dy, dz] = scenes[i]!.direction;
    const r = scalar({ origin: { x, y, z }, direction: { x: dx, y: dy, z: dz } });
    expect(REASONS[out.reason[i]!]).toBe(r.hit ? 'hit' : r.reason);
    expect(out.t[i]).toBe(r.hit ? r.t : NaN);
  }
}
