// Everything one preview image depends on, as plain data: the camera's pixel basis, the scene's
// primitives in the form the shader and the CPU fallback both take, and the shading constants.
// Built once per change; the GPU path turns it into uniforms, the CPU path posts it to workers.
import { mat4Compose, mat4Invert } from 'rayhit';
import type { PixelBasis, V } from './camera';

export interface PreviewSceneInput {
  readonly plane: { readonly point: V; readonly normal: V };
  readonly sphere: { readonly center: V; readonly radius: number };
  readonly transform: { readonly translate: V; readonly rotate: V; readonly scale: V };
}

export interface PreviewOptions {
  /** The scene's sphere, or the unit sphere placed by section 3's matrix M (an ellipsoid). */
  readonly shape: 'sphere' | 'ellipsoid';
  /** Shadow rays from tMin = 0 instead of the spawn offset: shows shadow acne. */
  readonly naiveShadow: boolean;
  /** Which sphere formula the shader runs (the precision pair compares the two). */
  readonly variant: 'rtg' | 'textbook';
  readonly showPlane: boolean;
  readonly shadows: boolean;
}

export const DEFAULT_OPTIONS: PreviewOptions = {
  shape: 'sphere',
  naiveShadow: false,
  variant: 'rtg',
  showPlane: true,
  shadows: true,
};

export interface Frame {
  readonly basis: PixelBasis;
  /** 0: sphere (center, radius); 1: unit sphere under worldToObject⁻¹ (column-major). */
  readonly shape: 0 | 1;
  readonly center: V;
  readonly radius: number;
  readonly worldToObject: readonly number[];
  readonly plane: { readonly point: V; readonly normal: V } | null;
  readonly light: V;
  /** Sizes for the spawn rule (shading.ts spawnTMin): |C| + r, and |P₀|. */
  readonly sphereScale: number;
  readonly planeScale: number;
  readonly naiveShadow: boolean;
  readonly variant: 0 | 1;
  readonly shadows: boolean;
}

/** Unit direction towards the (directional) light: above, to the front right. */
export const LIGHT: V = normalizeConst({ x: 0.45, y: 1, z: 0.6 });

function normalizeConst(v: V): V {
  const n = Math.hypot(v.x, v.y, v.z);
  return { x: v.x / n, y: v.y / n, z: v.z / n };
}

const IDENTITY = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];

/**
 * The frame for a scene; `error` says why the requested shape could not be used (a singular
 * matrix), in which case the sphere is drawn instead.
 */
export function frameFor(
  scene: PreviewSceneInput,
  basis: PixelBasis,
  options: PreviewOptions,
): { frame: Frame; error: string | null } {
  let shape: 0 | 1 = 0;
  let worldToObject: readonly number[] = IDENTITY;
  let error: string | null = null;
  const c = scene.sphere.center;
  let sphereScale = Math.hypot(c.x, c.y, c.z) + scene.sphere.radius;
  if (options.shape === 'ellipsoid') {
    const m = mat4Compose(scene.transform.translate, scene.transform.rotate, scene.transform.scale);
    const inv = mat4Invert(m);
    if (inv === null) error = 'the matrix M is singular (a scale is 0), so the sphere is shown';
    else {
      shape = 1;
      worldToObject = inv;
      // The ellipsoid's centre is M's translation; its largest semi-axis the longest column.
      const col = (j: number): number =>
        Math.hypot(m[j * 4] as number, m[j * 4 + 1] as number, m[j * 4 + 2] as number);
      sphereScale =
        Math.hypot(m[12] as number, m[13] as number, m[14] as number) +
        Math.max(col(0), col(1), col(2));
    }
  }
  return {
    frame: {
      basis,
      shape,
      center: scene.sphere.center,
      radius: scene.sphere.radius,
      worldToObject,
      plane: options.showPlane ? scene.plane : null,
      light: LIGHT,
      sphereScale,
      planeScale: Math.hypot(scene.plane.point.x, scene.plane.point.y, scene.plane.point.z),
      naiveShadow: options.naiveShadow,
      variant: options.variant === 'textbook' ? 1 : 0,
      shadows: options.shadows,
    },
    error,
  };
}
