// The precision pair's maths that is not the shader's: the scene (a unit sphere `distance`
// radii down −z, seen from the origin), the float64 reference the two float32 images are
// judged against, and the count of wrong pixels. The intersection itself is the library's.
import { intersectSphereBatch, sphereVariant, type RayBatch } from 'rayhit';
import { pixelBasis, sphereFramingCamera, type PixelBasis } from './camera';
import { DEFAULT_OPTIONS, frameFor, type Frame } from './frame';
import { PRIM_SPHERE } from './shading';

/** Image size of each of the pair's pictures (square, in pixels). */
export const PAIR_SIZE = 200;
export const MIN_DISTANCE = 1;
export const MAX_DISTANCE = 1e8;

/**
 * A pixel is wrong when its hit/miss disagrees with the float64 result, or when both hit but
 * the float32 t is off by more than this fraction of the radius (|D| ≈ 1 here, so t is close
 * to a distance): the hit point would be visibly elsewhere on the sphere.
 */
export const T_TOLERANCE_RADII = 0.01;

export interface PairScene {
  readonly basis: PixelBasis;
  readonly frames: { readonly textbook: Frame; readonly rtg: Frame };
  readonly sphere: { readonly center: { x: number; y: number; z: number }; readonly radius: 1 };
}

export function clampDistance(d: number): number {
  if (!Number.isFinite(d)) return d > 0 ? MAX_DISTANCE : MIN_DISTANCE;
  return Math.min(MAX_DISTANCE, Math.max(MIN_DISTANCE, d));
}

export function pairScene(distance: number): PairScene {
  const d = clampDistance(distance);
  const basis = pixelBasis(sphereFramingCamera(d), PAIR_SIZE, PAIR_SIZE);
  const sphere = { center: { x: 0, y: 0, z: -d }, radius: 1 as const };
  const input = {
    sphere,
    plane: { point: { x: 0, y: -1, z: 0 }, normal: { x: 0, y: 1, z: 0 } },
    transform: {
      translate: { x: 0, y: 0, z: 0 },
      rotate: { x: 0, y: 0, z: 0 },
      scale: { x: 1, y: 1, z: 1 },
    },
  };
  const opts = { ...DEFAULT_OPTIONS, showPlane: false, shadows: false };
  return {
    basis,
    sphere,
    frames: {
      textbook: frameFor(input, basis, { ...opts, variant: 'textbook' }).frame,
      rtg: frameFor(input, basis, { ...opts, variant: 'rtg' }).frame,
    },
  };
}

const fr = Math.fround;

/**
 * The primary rays exactly as the shader forms them in float32: the camera's basis rounded to
 * float32 (uniforms) and dir = (base + x·dx) + y·dy rounded after every operation. The
 * reference then differs from the float32 images only in the formula, not in the rays.
 */
export function shaderRays(basis: PixelBasis): RayBatch {
  const n = basis.width * basis.height;
  const rays = {
    ox: new Float64Array(n).fill(fr(basis.eye.x)),
    oy: new Float64Array(n).fill(fr(basis.eye.y)),
    oz: new Float64Array(n).fill(fr(basis.eye.z)),
    dx: new Float64Array(n),
    dy: new Float64Array(n),
    dz: new Float64Array(n),
  };
  const b = [fr(basis.base.x), fr(basis.base.y), fr(basis.base.z)] as const;
  const ex = [fr(basis.dx.x), fr(basis.dx.y), fr(basis.dx.z)] as const;
  const ey = [fr(basis.dy.x), fr(basis.dy.y), fr(basis.dy.z)] as const;
  for (let row = 0; row < basis.height; row++) {
    const y = row + 0.5;
    for (let col = 0; col < basis.width; col++) {
      const x = col + 0.5;
      const k = row * basis.width + col;
      rays.dx[k] = fr(fr(b[0] + fr(x * ex[0])) + fr(y * ey[0]));
      rays.dy[k] = fr(fr(b[1] + fr(x * ex[1])) + fr(y * ey[1]));
      rays.dz[k] = fr(fr(b[2] + fr(x * ex[2])) + fr(y * ey[2]));
    }
  }
  return rays;
}

/** Per pixel: did it hit the sphere, and at which t (NaN on a miss). GL row order. */
export interface HitImage {
  readonly hit: Uint8Array;
  readonly t: Float64Array | Float32Array;
}

/** The float64 library result for the shader's rays. */
export function referenceImage(scene: PairScene, rays: RayBatch): HitImage {
  const n = rays.ox.length;
  const out = { t: new Float64Array(n), reason: new Uint8Array(n) };
  intersectSphereBatch(rays, scene.sphere, { tMin: 0, tMax: Infinity }, out);
  const hit = new Uint8Array(n);
  for (let i = 0; i < n; i++) hit[i] = out.reason[i] === 0 ? 1 : 0;
  return { hit, t: out.t };
}

/** A float32 image from the GPU's data pass (primitive id and t per pixel). */
export function fromGpu(prim: Uint8Array, t: Float32Array): HitImage {
  const hit = new Uint8Array(prim.length);
  for (let i = 0; i < prim.length; i++) hit[i] = prim[i] === PRIM_SPHERE ? 1 : 0;
  return { hit, t };
}

/**
 * Without WebGL2: the same float32 images from the library's float32 emulation of each
 * formula (Math.fround after every operation, as a GPU computes).
 */
export function emulatedImage(
  scene: PairScene,
  rays: RayBatch,
  variant: 'textbook' | 'rtg',
): HitImage {
  const n = rays.ox.length;
  const hit = new Uint8Array(n);
  const t = new Float32Array(n);
  for (let i = 0; i < n; i++) {
    const r = sphereVariant(
      variant,
      'f32',
      {
        origin: { x: rays.ox[i] as number, y: rays.oy[i] as number, z: rays.oz[i] as number },
        direction: { x: rays.dx[i] as number, y: rays.dy[i] as number, z: rays.dz[i] as number },
      },
      scene.sphere,
    );
    hit[i] = r.hit ? 1 : 0;
    t[i] = r.hit ? r.t : 0;
  }
  return { hit, t };
}

export interface WrongCount {
  readonly wrong: number;
  readonly total: number;
  /** Pixels where the reference hits: the sphere's own pixels. */
  readonly sphere: number;
  /** Per pixel: 1 where wrong (GL row order), for marking them. */
  readonly mask: Uint8Array;
}

/** Counts the pixels of `image` that disagree with `ref` (see T_TOLERANCE_RADII). */
export function countWrong(image: HitImage, ref: HitImage, radius = 1): WrongCount {
  const n = ref.hit.length;
  const mask = new Uint8Array(n);
  let wrong = 0;
  let sphere = 0;
  const tol = T_TOLERANCE_RADII * radius;
  for (let i = 0; i < n; i++) {
    const h = ref.hit[i] === 1;
    if (h) sphere++;
    const bad =
      (image.hit[i] === 1) !== h ||
      (h && !(Math.abs((image.t[i] as number) - (ref.t[i] as number)) <= tol));
    if (bad) {
      mask[i] = 1;
      wrong++;
    }
  }
  return { wrong, total: n, sphere, mask };
}
