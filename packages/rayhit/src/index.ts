// rayhit: correct, numerically careful ray–plane and ray–sphere intersection.
// The whole public API is exported from here.

export type {
  Hit,
  Intersection,
  Miss,
  MissReason,
  Plane,
  Range,
  Ray,
  ReasonCode,
  ReasonName,
  Sphere,
  Vec3,
} from './types.js';
export { REASONS, REASON_CODE } from './types.js';

export { intersectRayPlane, intersectRayPlaneF32 } from './plane.js';
export { intersectRaySphere, intersectRaySphereF32 } from './sphere.js';
export {
  planeSteps,
  sphereSteps,
  type PlaneScaled,
  type PlaneSteps,
  type RootChoice,
  type SphereScaled,
  type SphereSteps,
} from './steps.js';
export {
  sphereVariant,
  SPHERE_VARIANTS,
  type SphereVariantName,
  type VariantResult,
} from './variants.js';
export type { Precision } from './numeric.js';

export { plane, range, ray, sphere, vec3 } from './validate.js';
export { add, at, cross, dot, length, normalize, scale, sub, v3 } from './vec3.js';

export {
  intersectRayTransformedPlane,
  intersectRayTransformedSphere,
  mat4Compose,
  mat4Identity,
  mat4Invert,
  mat4Multiply,
  mat4TransformPoint,
  mat4TransformVector,
  mat4Transpose,
  rayToObject,
  transformNormal,
  type Mat4,
} from './transform.js';

export {
  intersectPlaneBatch,
  intersectSphereBatch,
  type BatchOutput,
  type RayBatch,
} from './batch.js';

// The kernels themselves: sphereKernel / planeKernel return a fresh answer object that V8
// replaces by registers once a caller's loop inlines them (the fastest form in a pixel loop);
// solveSphere / solvePlane write the same answer into a solution object the caller owns.
export { planeKernel, planeNormal } from './kernel/plane.js';
export { sphereKernel } from './kernel/sphere.js';
export { solvePlane } from './kernel/plane.js';
export { solvePlaneF32 } from './kernel/plane.f32.js';
export { solveSphere } from './kernel/sphere.js';
export { solveSphereF32 } from './kernel/sphere.f32.js';
export {
  newPlaneSolution,
  newSphereSolution,
  type PlaneAnswer,
  type PlaneSolution,
  type SphereAnswer,
  type SphereSolution,
} from './kernel/solution.js';
