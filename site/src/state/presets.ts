// One preset per case of the cheat sheet. Each is a whole scene (the default with a few fields
// changed, through the same validated setter the fields use) and the case it claims to be;
// presets.test.ts checks every claim against the library.

import { DEFAULT_SCENE, applySet, type Path, type Scene } from './scene';

export type SectionId = 'ray' | 'plane' | 'transform' | 'sphere' | 'geometric' | 'precision';

/** Which library call decides the preset's case. */
export type Primitive =
  'plane' | 'sphere' | 'transformed-plane' | 'transformed-sphere' | 'precision';

export type CaseName =
  'hit' | 'parallel' | 'in-plane' | 'no-real-roots' | 'behind' | 'beyond' | 'invalid-input';

export interface Preset {
  readonly id: string;
  readonly section: SectionId;
  readonly primitive: Primitive;
  /** Short name of the case (plain text). */
  readonly title: string;
  /** The condition that defines it, in words and symbols (plain text). */
  readonly condition: string;
  /** What the library returns, in words (plain text). */
  readonly result: string;
  /** The reason the library returns ('hit' for a hit). */
  readonly reason: CaseName;
  /** Extra claims checked by the tests. */
  readonly frontFace?: boolean;
  readonly chosen?: 't0' | 't1';
  readonly scene: Scene;
}

type Change = readonly [Path, unknown];

function scene(...changes: Change[]): Scene {
  let s = DEFAULT_SCENE;
  for (const [path, value] of changes) {
    const r = applySet(s, path, value);
    if (!r.ok) throw new RangeError(`preset: ${r.error}`);
    s = r.scene;
  }
  return s;
}

const v = (x: number, y: number, z: number) => ({ x, y, z });

export const PRESETS: readonly Preset[] = [
  {
    id: 'plane-hit',
    section: 'plane',
    primitive: 'plane',
    title: 'plane ahead',
    condition: 'D·n ≠ 0 and tMin ≤ t ≤ tMax',
    result: 'hit at t = n·(P₀ − O) / (n·D)',
    reason: 'hit',
    frontFace: true,
    scene: scene(),
  },
  {
    id: 'plane-back-face',
    section: 'plane',
    primitive: 'plane',
    title: 'plane hit from behind',
    condition: 'D·n > 0: the ray arrives on the side the normal points away from',
    result: 'hit, frontFace = false',
    reason: 'hit',
    frontFace: false,
    scene: scene(['ray.origin', v(-3, -2, 0.5)], ['ray.direction', v(1, 0.5, 0)]),
  },
  {
    id: 'plane-behind',
    section: 'plane',
    primitive: 'plane',
    title: 'plane behind the ray',
    condition: 't < tMin',
    result: 'miss: behind',
    reason: 'behind',
    scene: scene(['ray.direction', v(1, 0.5, 0)]),
  },
  {
    id: 'plane-beyond',
    section: 'plane',
    primitive: 'plane',
    title: 'plane past tMax',
    condition: 't > tMax',
    result: 'miss: beyond',
    reason: 'beyond',
    scene: scene(['range.tMax', 5]),
  },
  {
    id: 'plane-parallel',
    section: 'plane',
    primitive: 'plane',
    title: 'parallel, off the plane',
    condition: 'D·n = 0 and (P₀ − O)·n ≠ 0',
    result: 'miss: parallel (never t = ±∞)',
    reason: 'parallel',
    scene: scene(['ray.direction', v(1, -0.25, 0)]),
  },
  {
    id: 'plane-in-plane',
    section: 'plane',
    primitive: 'plane',
    title: 'ray lies in the plane',
    condition: 'D·n = 0 and (P₀ − O)·n = 0',
    result: 'miss: in-plane (every t solves it, no single hit)',
    reason: 'in-plane',
    scene: scene(['ray.origin', v(-2, 0, 0.5)], ['ray.direction', v(1, -0.25, 0)]),
  },
  {
    id: 'plane-near-parallel',
    section: 'plane',
    primitive: 'plane',
    title: 'nearly parallel',
    condition: 'D·n tiny: t grows without bound',
    result: 'hit, very far away',
    reason: 'hit',
    frontFace: true,
    scene: scene(['ray.direction', v(1, -0.250001, 0)]),
  },
  {
    id: 'plane-overflow',
    section: 'plane',
    primitive: 'plane',
    title: 't overflows',
    condition: 'D·n ≠ 0 but n·(P₀ − O) / (n·D) is not finite',
    result: 'miss: parallel',
    reason: 'parallel',
    scene: scene(['ray.direction', v(0, -1e-309, 1)]),
  },
  {
    id: 'sphere-two-roots',
    section: 'sphere',
    primitive: 'sphere',
    title: 'both roots ahead',
    condition: 'Δ > 0 and tMin ≤ t0 ≤ t1',
    result: 'hit at the nearer root t0 (the entry), frontFace = true',
    reason: 'hit',
    frontFace: true,
    chosen: 't0',
    scene: scene(),
  },
  {
    id: 'sphere-miss',
    section: 'sphere',
    primitive: 'sphere',
    title: 'ray misses the sphere',
    condition: 'Δ < 0',
    result: 'miss: no-real-roots',
    reason: 'no-real-roots',
    scene: scene(['sphere.center', v(0, 3, 0.5)]),
  },
  {
    id: 'sphere-tangent',
    section: 'sphere',
    primitive: 'sphere',
    title: 'tangent ray',
    condition: 'Δ = 0',
    result: 'hit at the double root t0 = t1',
    reason: 'hit',
    frontFace: false,
    scene: scene(['ray.direction', v(1, 0, 0)]),
  },
  {
    id: 'sphere-inside',
    section: 'sphere',
    primitive: 'sphere',
    title: 'origin inside',
    condition: 't0 < tMin ≤ t1',
    result: 'hit at t1 (the exit), frontFace = false',
    reason: 'hit',
    frontFace: false,
    chosen: 't1',
    scene: scene(['ray.origin', v(0, 1.2, 0.5)]),
  },
  {
    id: 'sphere-behind',
    section: 'sphere',
    primitive: 'sphere',
    title: 'sphere behind the ray',
    condition: 't0 ≤ t1 < tMin',
    result: 'miss: behind',
    reason: 'behind',
    scene: scene(['ray.origin', v(3, -1, 0.5)]),
  },
  {
    id: 'sphere-beyond',
    section: 'sphere',
    primitive: 'sphere',
    title: 'sphere past tMax',
    condition: 'tMax < t0 (roots exist, none in range)',
    result: 'miss: beyond',
    reason: 'beyond',
    scene: scene(['range.tMax', 1.5]),
  },
  {
    id: 'sphere-window',
    section: 'sphere',
    primitive: 'sphere',
    title: 'tMin cuts off the entry',
    condition: 't0 < tMin ≤ t1 ≤ tMax, origin outside',
    result: 'hit at t1, frontFace = false',
    reason: 'hit',
    frontFace: false,
    chosen: 't1',
    scene: scene(['range.tMin', 2.5]),
  },
  {
    id: 'sphere-surface',
    section: 'sphere',
    primitive: 'sphere',
    title: 'origin on the surface, tMin = 0',
    condition: 'c = 0 and tMin = 0',
    result: 'hit at t = 0',
    reason: 'hit',
    frontFace: true,
    chosen: 't0',
    scene: scene(['ray.origin', v(-1, 1, 0.5)]),
  },
  {
    id: 'sphere-surface-offset',
    section: 'sphere',
    primitive: 'sphere',
    title: 'origin on the surface, tMin > 0',
    condition: 'c = 0 and 0 < tMin ≤ t1',
    result: 'hit at the far root t1, frontFace = false',
    reason: 'hit',
    frontFace: false,
    chosen: 't1',
    scene: scene(['ray.origin', v(-1, 1, 0.5)], ['range.tMin', 1e-4]),
  },
  {
    id: 'invalid-input',
    section: 'sphere',
    primitive: 'sphere',
    title: 'invalid input',
    condition: 'D = 0, n = 0, r ≤ 0, tMin > tMax (or NaN/∞ from code)',
    result: 'miss: invalid-input (never a hit, never NaN)',
    reason: 'invalid-input',
    scene: scene(['ray.direction', v(0, 0, 0)]),
  },
  {
    id: 'transform-plane',
    section: 'transform',
    primitive: 'transformed-plane',
    title: 'plane moved by a matrix',
    condition: 'M non-uniform: normals need (M⁻¹)ᵀ, not M',
    result: 'hit; t is the same in object and world space',
    reason: 'hit',
    scene: scene(),
  },
  {
    id: 'transform-ellipsoid',
    section: 'transform',
    primitive: 'transformed-sphere',
    title: 'sphere scaled into an ellipsoid',
    condition: 'unit sphere placed by M = T·R·S',
    result: 'hit on the ellipsoid, normal by (M⁻¹)ᵀ',
    reason: 'hit',
    scene: scene(['transform.scale', v(2, 0.5, 1.5)], ['transform.rotate', v(0, 30, 40)]),
  },
  {
    id: 'float32-failure',
    section: 'precision',
    primitive: 'precision',
    title: 'float32 textbook failure',
    condition: 'small sphere 4096 radii away, b² − 4ac in float32',
    result: 'textbook: wrong t or a false miss; RTG: correct',
    reason: 'hit',
    scene: scene(['precision.distance', 4096]),
  },
  {
    id: 'float64-false-miss',
    section: 'precision',
    primitive: 'precision',
    title: 'float64 textbook false miss',
    condition: 'sphere 1e8 radii away, b² − 4ac in float64',
    result: 'textbook: no-real-roots for a real hit; RTG: correct',
    reason: 'hit',
    scene: scene(['precision.distance', 1e8], ['precision.offset', 0.4]),
  },
];

export function presetById(id: string): Preset | undefined {
  return PRESETS.find((p) => p.id === id);
}
