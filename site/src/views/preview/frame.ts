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
  if (options.shape === 'ellipsoid') {
    const m = mat4Compose(scene.transform.translate, scene.transform.rotate, scene.transform.scale);
    const inv = mat4Invert(m);
    if (inv === null) error = 'the matrix M is singular (a scale is 0), so the sphere is shown';
    else {
      shape = 1;
      worldToObject = inv;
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
      naiveShadow: options.naiveShadow,
      variant: options.variant === 'textbook' ? 1 : 0,
      shadows: options.shadows,
    },
    error,
  };
}
