// The scene: plain data, the only mutable thing on the page (held by store.svelte.ts).
// Everything here is pure: validation, the field specs, and the validated update.

export interface Vec {
  readonly x: number;
  readonly y: number;
  readonly z: number;
}

export interface Scene {
  readonly ray: { readonly origin: Vec; readonly direction: Vec };
  /** Closed range; tMax may be +Infinity (the default). */
  readonly range: { readonly tMin: number; readonly tMax: number };
  readonly plane: { readonly point: Vec; readonly normal: Vec };
  readonly sphere: { readonly center: Vec; readonly radius: number };
  /** Object-to-world transform of section 3: M = T · R(x, then y, then z; degrees) · S. */
  readonly transform: { readonly translate: Vec; readonly rotate: Vec; readonly scale: Vec };
  /** The t of the point that section 1 moves along the ray. */
  readonly tProbe: number;
  /** Section 6: the sphere's distance from O in radii (1 … 1e8) and its sideways offset h/r. */
  readonly precision: { readonly distance: number; readonly offset: number };
}

/**
 * The parts of a scene one derivation or view reads. Updates share the parts they leave alone
 * (applySet copies only the path it changes), so a section that derives from its parts alone
 * skips an edit elsewhere (sectionScene.svelte.ts): a new radius leaves the plane section as it was.
 */
export type SceneParts<K extends keyof Scene> = Pick<Scene, K>;

export type VecPath =
  | 'ray.origin'
  | 'ray.direction'
  | 'plane.point'
  | 'plane.normal'
  | 'sphere.center'
  | 'transform.translate'
  | 'transform.rotate'
  | 'transform.scale';

export type NumPath =
  | 'range.tMin'
  | 'range.tMax'
  | 'sphere.radius'
  | 'tProbe'
  | 'precision.distance'
  | 'precision.offset';

export type Axis = 'x' | 'y' | 'z';
export type ComponentPath = `${VecPath}.${Axis}`;
export type Path = VecPath | NumPath | ComponentPath;

export interface Spec {
  /** Short name used in messages and labels, e.g. "O" or "tMax". */
  readonly name: string;
  readonly min: number;
  readonly max: number;
  /** Keyboard step (shift: a tenth of it). */
  readonly step: number;
  /** tMax only: +Infinity is allowed. */
  readonly allowInfinity?: boolean;
  /** Key in the URL. */
  readonly key: string;
}

const POS = 1e6;

export const VEC_SPECS: Readonly<Record<VecPath, Spec>> = {
  'ray.origin': { name: 'O', min: -POS, max: POS, step: 0.1, key: 'o' },
  'ray.direction': { name: 'D', min: -POS, max: POS, step: 0.1, key: 'd' },
  'plane.point': { name: 'P₀', min: -POS, max: POS, step: 0.1, key: 'p' },
  'plane.normal': { name: 'n', min: -POS, max: POS, step: 0.1, key: 'n' },
  'sphere.center': { name: 'C', min: -POS, max: POS, step: 0.1, key: 'c' },
  'transform.translate': { name: 'translate', min: -1e3, max: 1e3, step: 0.1, key: 'mt' },
  'transform.rotate': { name: 'rotate', min: -360, max: 360, step: 5, key: 'mr' },
  'transform.scale': { name: 'scale', min: -100, max: 100, step: 0.1, key: 'ms' },
};

export const NUM_SPECS: Readonly<Record<NumPath, Spec>> = {
  'range.tMin': { name: 'tMin', min: -POS, max: POS, step: 0.1, key: 'tn' },
  'range.tMax': { name: 'tMax', min: -POS, max: POS, step: 0.1, allowInfinity: true, key: 'tx' },
  'sphere.radius': { name: 'r', min: 0, max: POS, step: 0.1, key: 'r' },
  tProbe: { name: 't', min: -POS, max: POS, step: 0.1, key: 'tp' },
  'precision.distance': { name: 'distance', min: 1, max: 1e8, step: 1, key: 'pd' },
  'precision.offset': { name: 'h/r', min: 0, max: 1, step: 0.05, key: 'ph' },
};

export const VEC_PATHS = Object.keys(VEC_SPECS) as VecPath[];
export const NUM_PATHS = Object.keys(NUM_SPECS) as NumPath[];
export const AXES: readonly Axis[] = ['x', 'y', 'z'];

function v(x: number, y: number, z: number): Vec {
  return { x, y, z };
}

export const DEFAULT_SCENE: Scene = {
  ray: { origin: v(-3, 2, 0.5), direction: v(1, -0.5, 0) },
  range: { tMin: 0, tMax: Infinity },
  plane: { point: v(0, -0.5, 0), normal: v(0.25, 1, 0) },
  sphere: { center: v(0, 1, 0.5), radius: 1 },
  transform: { translate: v(0, 0, 0), rotate: v(0, 0, 15), scale: v(3, 1, 1) },
  tProbe: 1.5,
  precision: { distance: 4096, offset: 0.5 },
};

export function isVecPath(p: string): p is VecPath {
  return Object.prototype.hasOwnProperty.call(VEC_SPECS, p);
}
export function isNumPath(p: string): p is NumPath {
  return Object.prototype.hasOwnProperty.call(NUM_SPECS, p);
}

function show(n: number): string {
  return Math.abs(n) >= 1e4 ? n.toExponential().replace('e+', 'e') : String(n);
}

/** Checks one number against a spec; returns a message naming the field, or null. */
export function checkNumber(spec: Spec, label: string, value: unknown): string | null {
  if (typeof value !== 'number' || Number.isNaN(value)) return `${label} must be a number`;
  if (value === Infinity && spec.allowInfinity) return null;
  if (!Number.isFinite(value)) {
    return spec.allowInfinity ? `${label} may be +∞ but not −∞` : `${label} must be finite`;
  }
  if (value < spec.min || value > spec.max) {
    return `${label} must be between ${show(spec.min)} and ${show(spec.max)}${spec.allowInfinity ? ' (or ∞)' : ''}`;
  }
  return null;
}

function isRecord(value: unknown): value is Record<string, unknown> {
  return typeof value === 'object' && value !== null;
}

/** Reads a proposed vector (own x, y, z numbers only) and checks it; returns it or a message. */
export function checkVec(spec: Spec, value: unknown): Vec | string {
  if (!isRecord(value)) return `${spec.name} must be a vector (x, y, z)`;
  const out: Record<Axis, number> = { x: 0, y: 0, z: 0 };
  for (const axis of AXES) {
    const c = Object.prototype.hasOwnProperty.call(value, axis) ? value[axis] : undefined;
    const err = checkNumber(spec, `${spec.name}.${axis}`, c);
    if (err) return err;
    out[axis] = c as number;
  }
  return v(out.x, out.y, out.z);
}

function getVec(scene: Scene, path: VecPath): Vec {
  switch (path) {
    case 'ray.origin':
      return scene.ray.origin;
    case 'ray.direction':
      return scene.ray.direction;
    case 'plane.point':
      return scene.plane.point;
    case 'plane.normal':
      return scene.plane.normal;
    case 'sphere.center':
      return scene.sphere.center;
    case 'transform.translate':
      return scene.transform.translate;
    case 'transform.rotate':
      return scene.transform.rotate;
    case 'transform.scale':
      return scene.transform.scale;
  }
}

export function getNum(scene: Scene, path: NumPath): number {
  switch (path) {
    case 'range.tMin':
      return scene.range.tMin;
    case 'range.tMax':
      return scene.range.tMax;
    case 'sphere.radius':
      return scene.sphere.radius;
    case 'tProbe':
      return scene.tProbe;
    case 'precision.distance':
      return scene.precision.distance;
    case 'precision.offset':
      return scene.precision.offset;
  }
}

export function get(scene: Scene, path: Path): Vec | number {
  if (isVecPath(path)) return getVec(scene, path);
  if (isNumPath(path)) return getNum(scene, path);
  const [vp, axis] = splitComponent(path);
  return getVec(scene, vp)[axis];
}

function splitComponent(path: ComponentPath): [VecPath, Axis] {
  const i = path.lastIndexOf('.');
  return [path.slice(0, i) as VecPath, path.slice(i + 1) as Axis];
}

function withVec(scene: Scene, path: VecPath, value: Vec): Scene {
  switch (path) {
    case 'ray.origin':
      return { ...scene, ray: { ...scene.ray, origin: value } };
    case 'ray.direction':
      return { ...scene, ray: { ...scene.ray, direction: value } };
    case 'plane.point':
      return { ...scene, plane: { ...scene.plane, point: value } };
    case 'plane.normal':
      return { ...scene, plane: { ...scene.plane, normal: value } };
    case 'sphere.center':
      return { ...scene, sphere: { ...scene.sphere, center: value } };
    case 'transform.translate':
      return { ...scene, transform: { ...scene.transform, translate: value } };
    case 'transform.rotate':
      return { ...scene, transform: { ...scene.transform, rotate: value } };
    case 'transform.scale':
      return { ...scene, transform: { ...scene.transform, scale: value } };
  }
}

function withNum(scene: Scene, path: NumPath, value: number): Scene {
  switch (path) {
    case 'range.tMin':
      return { ...scene, range: { ...scene.range, tMin: value } };
    case 'range.tMax':
      return { ...scene, range: { ...scene.range, tMax: value } };
    case 'sphere.radius':
      return { ...scene, sphere: { ...scene.sphere, radius: value } };
    case 'tProbe':
      return { ...scene, tProbe: value };
    case 'precision.distance':
      return { ...scene, precision: { ...scene.precision, distance: value } };
    case 'precision.offset':
      return { ...scene, precision: { ...scene.precision, offset: value } };
  }
}

export type SetResult = { ok: true; scene: Scene } | { ok: false; error: string };

/**
 * The one validated update: every number field, every drag (`propose`) and every preset goes
 * through it. Returns the new scene, or a message naming the field (the scene is unchanged).
 */
export function applySet(scene: Scene, path: string, value: unknown): SetResult {
  if (isVecPath(path)) {
    const checked = checkVec(VEC_SPECS[path], value);
    return typeof checked === 'string'
      ? { ok: false, error: checked }
      : { ok: true, scene: withVec(scene, path, checked) };
  }
  if (isNumPath(path)) {
    const spec = NUM_SPECS[path];
    const err = checkNumber(spec, spec.name, value);
    return err
      ? { ok: false, error: err }
      : { ok: true, scene: withNum(scene, path, value as number) };
  }
  const i = path.lastIndexOf('.');
  const vp = path.slice(0, i);
  const axis = path.slice(i + 1);
  if (i > 0 && isVecPath(vp) && (axis === 'x' || axis === 'y' || axis === 'z')) {
    const spec = VEC_SPECS[vp];
    const err = checkNumber(spec, `${spec.name}.${axis}`, value);
    if (err) return { ok: false, error: err };
    const prev = getVec(scene, vp);
    return { ok: true, scene: withVec(scene, vp, { ...prev, [axis]: value as number }) };
  }
  return { ok: false, error: `unknown field "${path.slice(0, 40)}"` };
}

/** Checks every field of a whole scene (e.g. a preset); returns the first message or null. */
export function checkScene(scene: Scene): string | null {
  for (const p of VEC_PATHS) {
    const r = checkVec(VEC_SPECS[p], getVec(scene, p));
    if (typeof r === 'string') return r;
  }
  for (const p of NUM_PATHS) {
    const spec = NUM_SPECS[p];
    const err = checkNumber(spec, spec.name, getNum(scene, p));
    if (err) return err;
  }
  return null;
}

export type ParsedText = { ok: true; value: number } | { ok: false; error: string };

const DECIMAL = /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i;

/** Parses what a reader typed into a number field (a decimal, or ∞ where allowed). */
export function parseFieldText(text: string, spec: Spec, label = spec.name): ParsedText {
  const s = text.trim().replace(/^\u2212/, '-');
  if (s === '') return { ok: false, error: `${label}: enter a number` };
  if (spec.allowInfinity && /^\+?(∞|inf|infinity)$/i.test(s)) return { ok: true, value: Infinity };
  if (/^[+-]?\d*,\d+/.test(s))
    return { ok: false, error: `${label}: use a point, not a comma (1.5)` };
  if (/^[+-]?0x/i.test(s)) return { ok: false, error: `${label}: write decimals, not hex` };
  if (!DECIMAL.test(s))
    return { ok: false, error: `${label}: "${s.slice(0, 20)}" is not a number` };
  const value = Number(s);
  if (!Number.isFinite(value))
    return { ok: false, error: `${label}: too large to be a number here` };
  const err = checkNumber(spec, label, value);
  return err ? { ok: false, error: err } : { ok: true, value };
}
