/**
 * The library contract, said once.
 *
 * A ray is R(t) = origin + t·direction. `t` is measured in units of |direction| (it is a
 * distance only when |direction| = 1). A range is the closed interval [tMin, tMax], default
 * [0, +∞]. The hit is the smallest root t with tMin ≤ t ≤ tMax. `normal` is the unit geometric
 * normal (the plane's normal, normalised; the sphere's outward normal) and `frontFace` is
 * direction·normal < 0. A miss carries its reason; a hit never has a non-finite t, point or
 * normal: a finite t whose point O + t·D is not a finite number is 'invalid-input' (the scene
 * reaches past the float range; vectors/README.md, "The hit's point").
 */

/** A point or vector. A THREE.Vector3 fits. */
export interface Vec3 {
  readonly x: number;
  readonly y: number;
  readonly z: number;
}

/** R(t) = origin + t·direction; direction ≠ 0, need not be unit. */
export interface Ray {
  readonly origin: Vec3;
  readonly direction: Vec3;
}

/** The closed interval [tMin, tMax]; defaults tMin = 0, tMax = +∞. */
export interface Range {
  readonly tMin?: number;
  readonly tMax?: number;
}

/** The points X with (X − point)·normal = 0; normal ≠ 0, need not be unit. */
export interface Plane {
  readonly point: Vec3;
  readonly normal: Vec3;
}

/** The points X with |X − center| = radius; radius > 0. */
export interface Sphere {
  readonly center: Vec3;
  readonly radius: number;
}

export type MissReason =
  'parallel' | 'in-plane' | 'no-real-roots' | 'behind' | 'beyond' | 'invalid-input';

export interface Hit {
  readonly hit: true;
  readonly t: number;
  readonly point: Vec3;
  readonly normal: Vec3;
  readonly frontFace: boolean;
}

export interface Miss {
  readonly hit: false;
  readonly reason: MissReason;
}

export type Intersection = Hit | Miss;

/** The reason codes used by the batch kernels and every port, in this order. */
export const REASONS = [
  'hit',
  'parallel',
  'in-plane',
  'no-real-roots',
  'behind',
  'beyond',
  'invalid-input',
] as const;

export type ReasonName = (typeof REASONS)[number];

export const REASON_CODE = {
  hit: 0,
  parallel: 1,
  'in-plane': 2,
  'no-real-roots': 3,
  behind: 4,
  beyond: 5,
  'invalid-input': 6,
} as const satisfies Record<ReasonName, number>;

export type ReasonCode = (typeof REASON_CODE)[ReasonName];
