// Everything one preview image depends on, as plain data: the camera's pixel basis, the scene's
// primitives in the form the shader and the CPU fallback both take, and the shading constants.
// Built once per change; the GPU path turns it into uniforms, the CPU path posts it to workers.
import { mat4Compose, mat4Invert } from 'rayhit';
import type { PixelBasis, V } from './camera';
import { sphereRegion, type PixelRect } from './region';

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
  /**
   * Whether shadow rays must be tested against the plane. False when no ray can find the plane
   * in range (see planeCanShadow), so the shader leaves that kernel out: on SwiftShader, which
   * runs every branch, a test that is not written is the only one that costs nothing.
   */
  readonly shadowPlane: boolean;
  /**
   * The pixels where the sphere can be seen or cast its shadow (region.ts); the shader leaves
   * the sphere out of every other pixel. The whole image for the textbook formula, whose far
   * hits are not bounded by the sphere, and where the region is most of the image anyway.
   */
  readonly sphereRegion: PixelRect;
  /** |E| and ‖Δx‖ (a pixel's size at depth 1), constant over the image. */
  readonly eyeLength: number;
  readonly pixelSize: number;
}

/** Unit direction towards the (directional) light: above, to the front right. */
export const LIGHT: V = normalizeConst({ x: 0.45, y: 1, z: 0.6 });

function normalizeConst(v: V): V {
  const n = Math.hypot(v.x, v.y, v.z);
  return { x: v.x / n, y: v.y / n, z: v.z / n };
}

const IDENTITY = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];

/**
 * Whether a shadow ray towards `light` from a point of the scene can hit the plane. A point on
 * the plane cannot be shadowed by the plane (the spawn tMin leaves its own surface, and a
 * plane is flat); a point of the sphere (or of the ellipsoid, inside its bounding sphere:
 * centre, largest semi-axis) can only when it is not on the light's side of the plane, since
 * from the light's side the ray moves away and its plane t is negative. So the plane can be
 * left out when the whole bounding sphere is on the light's side by a margin far above float32
 * rounding of the scene's size. A ray parallel to the plane never hits it. With tMin = 0 (the
 * naive shadow) the plane's own acne is the point, so it is always tested; so it is for the
 * textbook formula, whose far-sphere hit points can be anywhere.
 */
export function planeCanShadow(
  plane: { readonly point: V; readonly normal: V },
  bound: { readonly center: V; readonly radius: number },
  light: V,
  naiveShadow: boolean,
  textbook = false,
): boolean {
  if (naiveShadow || textbook) return true;
  const n = plane.normal;
  const nLen = Math.hypot(n.x, n.y, n.z);
  const nDotL = (n.x * light.x + n.y * light.y + n.z * light.z) / nLen;
  if (nDotL === 0) return false;
  const c = bound.center;
  const q = plane.point;
  const side = ((c.x - q.x) * n.x + (c.y - q.y) * n.y + (c.z - q.z) * n.z) / nLen;
  const size = Math.hypot(c.x, c.y, c.z) + Math.hypot(q.x, q.y, q.z) + bound.radius;
  const margin = bound.radius + 1e-4 * size;
  const lightSide = nDotL > 0 ? side > margin : side < -margin;
  return !(lightSide && Number.isFinite(side));
}

/**
 * The region, or the whole image when it covers more than half of it anyway: a second program
 * (compiled, and built into a pipeline, the first time it is used) then saves too little.
 */
function regionWorthSplitting(r: PixelRect | null, width: number, height: number): PixelRect {
  const whole = { x0: 0, y0: 0, x1: width, y1: height };
  if (r === null) return whole;
  const area = Math.max(0, r.x1 - r.x0) * Math.max(0, r.y1 - r.y0);
  return area > 0.5 * width * height ? whole : r;
}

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
  let bound: { center: V; radius: number } = scene.sphere;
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
      const translate = { x: m[12] as number, y: m[13] as number, z: m[14] as number };
      bound = { center: translate, radius: Math.max(col(0), col(1), col(2)) };
      sphereScale = Math.hypot(translate.x, translate.y, translate.z) + bound.radius;
    }
  }
  const plane = options.showPlane ? scene.plane : null;
  const b = basis;
  return {
    frame: {
      basis,
      shape,
      center: scene.sphere.center,
      radius: scene.sphere.radius,
      worldToObject,
      plane,
      light: LIGHT,
      sphereScale,
      planeScale: Math.hypot(scene.plane.point.x, scene.plane.point.y, scene.plane.point.z),
      naiveShadow: options.naiveShadow,
      variant: options.variant === 'textbook' ? 1 : 0,
      shadows: options.shadows,
      shadowPlane:
        plane !== null &&
        options.shadows &&
        planeCanShadow(plane, bound, LIGHT, options.naiveShadow, options.variant === 'textbook'),
      sphereRegion: regionWorthSplitting(
        options.variant === 'textbook'
          ? null
          : sphereRegion({ basis, bound, plane, light: LIGHT, shadows: options.shadows }),
        b.width,
        b.height,
      ),
      eyeLength: Math.hypot(b.eye.x, b.eye.y, b.eye.z),
      pixelSize: Math.hypot(b.dx.x, b.dx.y, b.dx.z),
    },
    error,
  };
}
