// The preview's camera, defined once: pixel → primary ray. The shader receives the same basis
// as uniforms (eye, base, dx, dy) and computes dir = base + x·dx + y·dy at gl_FragCoord; the
// CPU fallback, the pixel picker and the tests call pixelRay with the same numbers.

export interface V {
  readonly x: number;
  readonly y: number;
  readonly z: number;
}

/** A pinhole camera: where it is, what it looks at, which way is up, vertical field of view. */
export interface Camera {
  readonly eye: V;
  readonly target: V;
  readonly up: V;
  readonly fovYDeg: number;
}

/**
 * The primary ray through the pixel whose centre is (x, y) in GL window coordinates (origin at
 * the bottom-left corner, pixel centres at half-integers, as gl_FragCoord): direction =
 * base + x·dx + y·dy. The direction is not normalised; its forward component is 1, so t is
 * the depth along the view axis.
 */
export interface PixelBasis {
  readonly width: number;
  readonly height: number;
  readonly eye: V;
  readonly base: V;
  readonly dx: V;
  readonly dy: V;
}

export interface PixelRay {
  readonly origin: V;
  readonly direction: V;
}

const add = (a: V, b: V): V => ({ x: a.x + b.x, y: a.y + b.y, z: a.z + b.z });
const sub = (a: V, b: V): V => ({ x: a.x - b.x, y: a.y - b.y, z: a.z - b.z });
const scale = (a: V, s: number): V => ({ x: a.x * s, y: a.y * s, z: a.z * s });
const cross = (a: V, b: V): V => ({
  x: a.y * b.z - a.z * b.y,
  y: a.z * b.x - a.x * b.z,
  z: a.x * b.y - a.y * b.x,
});
const unit = (a: V, what: string): V => {
  const n = Math.hypot(a.x, a.y, a.z);
  if (!(n > 0) || !Number.isFinite(n)) throw new RangeError(`camera: ${what} has no direction`);
  return scale(a, 1 / n);
};

/**
 * The preview's camera for a scene: the 3D views' framing (SceneRenderer: field of view 40°,
 * looking along −(0.85, 0.55, 1.45) at the centre), centred on the sphere and far enough to
 * show it with room around it. It depends on the sphere only, never on the ray, so picking a
 * pixel (which changes the ray) does not move the camera.
 */
export const VIEW_DIRECTION: V = { x: 0.85, y: 0.55, z: 1.45 };
export const FOV_Y_DEG = 40;

export function cameraForScene(scene: {
  readonly sphere: { readonly center: V; readonly radius: number };
}): Camera {
  const c = scene.sphere.center;
  const size = Math.max(3 * scene.sphere.radius, 2.5);
  const dist = (size / Math.sin(((FOV_Y_DEG / 2) * Math.PI) / 180)) * 1.12;
  const dir = unit(VIEW_DIRECTION, 'view direction');
  return {
    eye: { x: c.x + dir.x * dist, y: c.y + dir.y * dist, z: c.z + dir.z * dist },
    target: c,
    up: { x: 0, y: 1, z: 0 },
    fovYDeg: FOV_Y_DEG,
  };
}

/** The pixel basis of `camera` for a width × height image. */
export function pixelBasis(camera: Camera, width: number, height: number): PixelBasis {
  if (!(Number.isInteger(width) && width > 0))
    throw new RangeError(`camera: width ${width} must be a positive integer`);
  if (!(Number.isInteger(height) && height > 0))
    throw new RangeError(`camera: height ${height} must be a positive integer`);
  if (!(camera.fovYDeg > 0 && camera.fovYDeg < 180)) {
    throw new RangeError(`camera: fovYDeg ${camera.fovYDeg} must be in (0, 180)`);
  }
  const forward = unit(sub(camera.target, camera.eye), 'target − eye');
  const right = unit(cross(forward, camera.up), 'forward × up');
  const up = cross(right, forward);
  const tanHalf = Math.tan((camera.fovYDeg * Math.PI) / 360);
  const aspect = width / height;
  const halfW = tanHalf * aspect;
  return {
    width,
    height,
    eye: camera.eye,
    base: sub(sub(forward, scale(right, halfW)), scale(up, tanHalf)),
    dx: scale(right, (2 * halfW) / width),
    dy: scale(up, (2 * tanHalf) / height),
  };
}

/** The primary ray through the centre of pixel (x, y), GL window coordinates (see PixelBasis). */
export function pixelRay(basis: PixelBasis, x: number, y: number): PixelRay {
  return {
    origin: basis.eye,
    direction: add(add(basis.base, scale(basis.dx, x)), scale(basis.dy, y)),
  };
}

/**
 * The pixel under a point given in CSS pixels from the canvas's top-left corner, as integer
 * column and row in GL order (row 0 at the bottom), clamped into the image. `cssWidth` and
 * `cssHeight` are the canvas's displayed size.
 */
export function pixelAt(
  basis: PixelBasis,
  cssX: number,
  cssY: number,
  cssWidth: number,
  cssHeight: number,
): { readonly col: number; readonly row: number } {
  const col = Math.floor((cssX / cssWidth) * basis.width);
  const rowFromTop = Math.floor((cssY / cssHeight) * basis.height);
  return {
    col: Math.min(basis.width - 1, Math.max(0, col)),
    row: Math.min(basis.height - 1, Math.max(0, basis.height - 1 - rowFromTop)),
  };
}

/** The primary ray through the centre of pixel (col, row), row 0 at the bottom. */
export function rayThroughPixel(basis: PixelBasis, col: number, row: number): PixelRay {
  return pixelRay(basis, col + 0.5, row + 0.5);
}

/**
 * A camera on the axis looking at a sphere of radius `radius` centred `distance` radii away
 * along −z, framing it with a margin: the precision pair's view.
 */
export function sphereFramingCamera(distanceRadii: number, radius = 1): Camera {
  if (!(distanceRadii >= 1))
    throw new RangeError(`camera: distance ${distanceRadii} must be ≥ 1 radius`);
  // Half-angle so the sphere fills about 70% of the image height.
  const fovYDeg = (2 * Math.atan(1.45 / Math.max(distanceRadii, 1.5)) * 180) / Math.PI;
  return {
    eye: { x: 0, y: 0, z: 0 },
    target: { x: 0, y: 0, z: -distanceRadii * radius },
    up: { x: 0, y: 1, z: 0 },
    fovYDeg,
  };
}
