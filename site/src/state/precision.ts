// Section 6's scene: your ray, and a sphere of your radius pushed `distance` radii along it,
// `offset` radii to the side (so the ray hits it off-centre, where rounding shows).
import type { SceneParts, Vec } from './scene';

export interface PrecisionScene {
  readonly ray: { readonly origin: Vec; readonly direction: Vec };
  readonly sphere: { readonly center: Vec; readonly radius: number };
  readonly range: { readonly tMin: number; readonly tMax: number };
}

/** Builds the scene (not intersection math: only where to put the sphere); null if D = 0. */
export function precisionScene(
  scene: SceneParts<'ray' | 'sphere' | 'precision'>,
): PrecisionScene | null {
  const { origin: o, direction: d } = scene.ray;
  const len = Math.hypot(d.x, d.y, d.z);
  if (!(len > 0) || !Number.isFinite(len)) return null;
  const u = { x: d.x / len, y: d.y / len, z: d.z / len };
  // A unit vector perpendicular to u: cross u with the axis it is least aligned with.
  const ax = Math.abs(u.x);
  const ay = Math.abs(u.y);
  const az = Math.abs(u.z);
  const axis =
    ax <= ay && ax <= az
      ? { x: 1, y: 0, z: 0 }
      : ay <= az
        ? { x: 0, y: 1, z: 0 }
        : { x: 0, y: 0, z: 1 };
  const c = {
    x: u.y * axis.z - u.z * axis.y,
    y: u.z * axis.x - u.x * axis.z,
    z: u.x * axis.y - u.y * axis.x,
  };
  const cl = Math.hypot(c.x, c.y, c.z);
  const e = { x: c.x / cl, y: c.y / cl, z: c.z / cl };
  const r = scene.sphere.radius;
  const along = scene.precision.distance * r;
  const side = scene.precision.offset * r;
  return {
    ray: { origin: o, direction: d },
    sphere: {
      center: {
        x: o.x + u.x * along + e.x * side,
        y: o.y + u.y * along + e.y * side,
        z: o.z + u.z * along + e.z * side,
      },
      radius: r,
    },
    range: { tMin: 0, tMax: Infinity },
  };
}
