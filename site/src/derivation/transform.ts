import {
  at,
  cross,
  dot,
  intersectRayTransformedPlane,
  intersectRayTransformedSphere,
  length,
  mat4Compose,
  mat4Invert,
  mat4TransformVector,
  normalize,
  planeSteps,
  rayToObject,
  sphereSteps,
  transformNormal,
  type Intersection,
  type Vec3,
} from 'rayhit';
import type { SceneParts } from '../state/scene';
import { angleBetweenDeg } from './angle';
import { SYM } from './colors';
import { fmt, fmtVec, plain } from './fmt';
import type { Step } from './types';

export interface NormalCompare {
  /** The correct world normal, (M⁻¹)ᵀ n normalised. */
  readonly right: Vec3;
  /** The wrong one, M n normalised. */
  readonly wrong: Vec3;
  /** A world-space tangent of the surface (M times an object-space tangent). */
  readonly tangent: Vec3;
  /** Angle between the two normals, degrees. */
  readonly angleDeg: number;
}

export interface TransformDerivation {
  readonly matrix: readonly number[];
  readonly inverse: readonly number[] | null;
  readonly steps: readonly Step[];
  readonly ellipsoid: readonly Step[];
  readonly plane: Intersection;
  readonly sphere: Intersection;
  readonly planeNormals: NormalCompare | null;
  readonly sphereNormals: NormalCompare | null;
  readonly summary: string;
}

const { O, D, n: N, t: T } = SYM;

/** The unit sphere at the object-space origin; M places (and scales) it. */
export const UNIT_SPHERE = { center: { x: 0, y: 0, z: 0 }, radius: 1 } as const;

function matTex(m: readonly number[]): string {
  const e = (i: number) => fmt(m[i] ?? NaN, 4);
  // Column-major storage: row i, column j is m[j·4 + i].
  const rows = [0, 1, 2].map((i) => [0, 1, 2, 3].map((j) => e(j * 4 + i)).join(' & '));
  return `\\begin{pmatrix} ${rows.join(' \\\\ ')} \\end{pmatrix}`;
}

/** Compares the normal carried by (M⁻¹)ᵀ with the one carried by M, at an object normal. */
function compareNormals(m: readonly number[], inv: readonly number[], n: Vec3): NormalCompare {
  const right = transformNormal(inv, n);
  const wrong = normalize(mat4TransformVector(m, n));
  // A tangent in object space: perpendicular to n (cross with the axis n is least aligned with).
  const a =
    Math.abs(n.x) <= Math.abs(n.y) && Math.abs(n.x) <= Math.abs(n.z)
      ? { x: 1, y: 0, z: 0 }
      : Math.abs(n.y) <= Math.abs(n.z)
        ? { x: 0, y: 1, z: 0 }
        : { x: 0, y: 0, z: 1 };
  const tangent = normalize(mat4TransformVector(m, cross(n, a)));
  return { right, wrong, tangent, angleDeg: angleBetweenDeg(right, wrong) };
}

export type TransformInput = SceneParts<'ray' | 'range' | 'plane' | 'transform'>;

export function transformDerivation(scene: TransformInput): TransformDerivation {
  const { ray, range, plane } = scene;
  const { translate, rotate, scale } = scene.transform;
  const m = mat4Compose(translate, rotate, scale);
  const inv = mat4Invert(m);
  const planeHit = intersectRayTransformedPlane(ray, plane, m, range);
  const sphereHit = intersectRayTransformedSphere(ray, UNIT_SPHERE, m, range);
  const singular = inv === null;
  const local = inv ? rayToObject(inv, ray) : null;
  const localPlane = local ? planeSteps(local, plane, range) : null;
  const localSphere = local ? sphereSteps(local, UNIT_SPHERE, range) : null;
  const planeNormals = inv ? compareNormals(m, inv, plane.normal) : null;
  let sphereNormals: NormalCompare | null = null;
  if (inv && local && sphereHit.hit) {
    // On the unit sphere the object-space normal is the object-space hit point.
    sphereNormals = compareNormals(
      m,
      inv,
      normalize(at(local.origin, local.direction, sphereHit.t)),
    );
  }

  const steps: Step[] = [
    {
      id: 'compose',
      title: 'The object-to-world matrix',
      sym: `M = T\\,R\\,S`,
      num: `M = ${matTex(m)}`,
      why: 'The plane (and the sphere) are given in object space; M says where the object sits in the world: it scales, then rotates about x, y and z, then translates.',
      terms: [],
    },
    {
      id: 'to-object',
      title: 'Take the ray into object space with M⁻¹',
      sym: `${O}' = M^{-1}${O}\\ (w = 1),\\qquad ${D}' = M^{-1}${D}\\ (w = 0)`,
      num: local
        ? `${O}' = ${fmtVec(local.origin, 4)},\\quad ${D}' = ${fmtVec(local.direction, 4)}`
        : `\\det M = 0:\\ M^{-1} \\text{ does not exist}`,
      why: singular
        ? 'A zero scale squashes space flat; M cannot be undone, and the library answers invalid-input.'
        : 'Moving the ray by M⁻¹ is the same as moving the object by M: solve where the object is simple.',
      terms: ['O', 'D'],
      decides: singular,
    },
    {
      id: 'same-t',
      title: 'Do not renormalise D′: t is the same in both spaces',
      sym: `${O}' + ${T}${D}' = M^{-1}(${O} + ${T}${D})`,
      num:
        local && localPlane
          ? `|${D}| = ${fmt(length(ray.direction))},\\ |${D}'| = ${fmt(length(local.direction))};\\quad ${T}_{\\text{object}} = ${fmt(localPlane.t)},\\ ${T}_{\\text{world}} = ${fmt(planeHit.hit ? planeHit.t : NaN)}`
          : `\\text{no object space}`,
      why: 'M⁻¹ is linear, so the point at parameter t maps to the point at the same t; normalising D′ would change the units of t.',
      terms: ['O', 'D', 't'],
      decides: !singular,
    },
    {
      id: 'normal',
      title: 'Normals go back by (M⁻¹)ᵀ, not by M',
      sym: `${N}_{\\text{world}} \\propto (M^{-1})^{\\mathsf T}${N},\\qquad \\text{not } M${N}`,
      num: planeNormals
        ? `(M^{-1})^{\\mathsf T}${N} \\to ${fmtVec(planeNormals.right, 4)},\\quad M${N} \\to ${fmtVec(planeNormals.wrong, 4)}\\quad(${fmt(planeNormals.angleDeg, 3)}{}^\\circ \\text{ apart})`
        : `\\text{no inverse}`,
      why: 'A normal must stay perpendicular to every tangent u: with u′ = Mu, n′ = (M⁻¹)ᵀn keeps n′·u′ = n·u = 0; Mn does not under non-uniform scale.',
      terms: ['n'],
    },
  ];
  if (planeNormals) {
    steps.push({
      id: 'tangent-test',
      title: 'Check: each against a tangent of the moved plane',
      sym: `${N}_{\\text{world}}\\cdot(M\\mathbf{u}) = 0 \\text{ for every tangent } \\mathbf{u}`,
      num: `(M^{-1})^{\\mathsf T}${N}\\cdot M\\mathbf{u} = ${fmt(dot(planeNormals.right, planeNormals.tangent), 3)},\\quad M${N}\\cdot M\\mathbf{u} = ${fmt(dot(planeNormals.wrong, planeNormals.tangent), 3)}`,
      why:
        planeNormals.angleDeg > 0.01
          ? 'Only (M⁻¹)ᵀn is perpendicular to the moved plane; Mn leans over, which shading shows as wrong light.'
          : 'Here both agree (uniform scale, or n along a scale axis); make the scale non-uniform with a tilted n to see them differ.',
      terms: ['n'],
    });
  }
  const ellipsoid: Step[] = [
    {
      id: 'ellipsoid',
      title: 'The unit sphere under M is an ellipsoid',
      sym: `|${O}' + ${T}${D}'|^2 = 1`,
      num: localSphere
        ? `${T} = ${fmt(localSphere.result.hit ? localSphere.result.t : NaN)}\\ (\\text{object}) = ${fmt(sphereHit.hit ? sphereHit.t : NaN)}\\ (\\text{world})`
        : `\\text{no inverse}`,
      why: 'Solve the plain unit-sphere quadratic on the object-space ray; non-uniform scale makes it an ellipsoid in the world, at no extra cost.',
      terms: ['O', 'D', 't'],
      decides: true,
    },
    {
      id: 'ellipsoid-normal',
      title: 'Its normal, right and wrong',
      sym: `${N}_{\\text{world}} \\propto (M^{-1})^{\\mathsf T}(${O}' + ${T}${D}')`,
      num: sphereNormals
        ? `(M^{-1})^{\\mathsf T}${N} \\to ${fmtVec(sphereNormals.right, 4)},\\quad M${N} \\to ${fmtVec(sphereNormals.wrong, 4)}\\quad(${fmt(sphereNormals.angleDeg, 3)}{}^\\circ)`
        : `\\text{no hit}`,
      why: 'On the unit sphere the object normal is the hit point itself; carried by M it points the wrong way on a squashed ellipsoid.',
      terms: ['n', 'O', 'D', 't'],
    },
  ];
  const summary = `Transformed plane: ${planeHit.hit ? `hit at t = ${plain(planeHit.t)}` : `miss (${planeHit.reason})`}; ellipsoid: ${sphereHit.hit ? `hit at t = ${plain(sphereHit.t)}` : `miss (${sphereHit.reason})`}.`;
  return {
    matrix: m,
    inverse: inv,
    steps,
    ellipsoid,
    plane: planeHit,
    sphere: sphereHit,
    planeNormals,
    sphereNormals,
    summary,
  };
}
