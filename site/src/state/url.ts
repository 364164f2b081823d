// The scene in the URL hash: compact (only fields that differ from the default), exact (the
// shortest decimal that round-trips each double), and parsed strictly: only what `encodeScene`
// could have written is accepted; anything else yields the default scene and a notice.

import {
  AXES,
  DEFAULT_SCENE,
  NUM_PATHS,
  NUM_SPECS,
  VEC_PATHS,
  VEC_SPECS,
  applySet,
  get,
  type Scene,
  type Spec,
  type Vec,
} from './scene';

/** Longest hash the parser reads; everything the page writes is far shorter. */
export const MAX_HASH_LENGTH = 1024;

/** The shortest decimal that round-trips (ECMAScript Number::toString), keeping −0. */
export function numberToken(x: number): string {
  if (Object.is(x, -0)) return '-0';
  if (x === Infinity) return 'inf';
  return String(x);
}

const TOKEN = /^-?(0|[1-9]\d*)(\.\d+)?(e[+-]\d+)?$/;

/** Parses one token: only the canonical form `numberToken` writes. */
export function parseToken(token: string, spec: Spec): number | null {
  if (token === 'inf') return spec.allowInfinity ? Infinity : null;
  if (token.length > 32 || !TOKEN.test(token)) return null;
  const x = Number(token);
  if (!Number.isFinite(x) || numberToken(x) !== token) return null;
  return x;
}

function sameNumber(a: number, b: number): boolean {
  return Object.is(a, b);
}

/** Writes the scene as `k=v&k=x,y,z…` with only the non-default fields ('' for the default). */
export function encodeScene(scene: Scene): string {
  const parts: string[] = [];
  for (const p of VEC_PATHS) {
    const value = get(scene, p) as Vec;
    const def = get(DEFAULT_SCENE, p) as Vec;
    if (AXES.every((a) => sameNumber(value[a], def[a]))) continue;
    parts.push(`${VEC_SPECS[p].key}=${AXES.map((a) => numberToken(value[a])).join(',')}`);
  }
  for (const p of NUM_PATHS) {
    const value = get(scene, p) as number;
    if (sameNumber(value, get(DEFAULT_SCENE, p) as number)) continue;
    parts.push(`${NUM_SPECS[p].key}=${numberToken(value)}`);
  }
  return parts.join('&');
}

/**
 * The page's own link for `scene`: the page's path and query, then the scene's hash (none for the
 * default scene). The address bar (store.svelte.ts) and the cheat sheet's links are written so.
 */
export function sceneLink(scene: Scene, page: { pathname: string; search: string }): string {
  const hash = encodeScene(scene);
  return `${page.pathname}${page.search}${hash ? '#' + hash : ''}`;
}

export type Decoded = { scene: Scene; error: null } | { scene: Scene; error: string };

type Field =
  | { kind: 'vec'; path: (typeof VEC_PATHS)[number]; spec: Spec }
  | {
      kind: 'num';
      path: (typeof NUM_PATHS)[number];
      spec: Spec;
    };

// Built once; a Map, so URL text can never reach an object's prototype chain.
const BY_KEY = new Map<string, Field>([
  ...VEC_PATHS.map(
    (p) => [VEC_SPECS[p].key, { kind: 'vec', path: p, spec: VEC_SPECS[p] }] as const,
  ),
  ...NUM_PATHS.map(
    (p) => [NUM_SPECS[p].key, { kind: 'num', path: p, spec: NUM_SPECS[p] }] as const,
  ),
]);

function reject(message: string): Decoded {
  return { scene: DEFAULT_SCENE, error: message };
}

/** Parses a hash (with or without '#'); never throws. An empty hash is the default scene. */
export function decodeScene(hash: unknown): Decoded {
  try {
    if (typeof hash !== 'string') return reject('the link is not text');
    const body = hash.startsWith('#') ? hash.slice(1) : hash;
    if (body === '') return { scene: DEFAULT_SCENE, error: null };
    if (body.length > MAX_HASH_LENGTH)
      return reject(`the link is longer than ${MAX_HASH_LENGTH} characters`);
    let scene = DEFAULT_SCENE;
    const seen = new Set<string>();
    for (const part of body.split('&')) {
      const eq = part.indexOf('=');
      if (eq <= 0) return reject('the link has a part without a value');
      const key = part.slice(0, eq);
      const field = BY_KEY.get(key);
      if (!field) return reject('the link has an unknown field');
      if (seen.has(key)) return reject('the link repeats a field');
      seen.add(key);
      const tokens = part.slice(eq + 1).split(',');
      let value: number | Vec;
      if (field.kind === 'vec') {
        if (tokens.length !== 3)
          return reject(`${field.spec.name} in the link is not three numbers`);
        const [x, y, z] = tokens.map((t) => parseToken(t, field.spec));
        if (x == null || y == null || z == null) {
          return reject(`${field.spec.name} in the link is not a number in range`);
        }
        value = { x, y, z };
      } else {
        const x = tokens.length === 1 ? parseToken(tokens[0] ?? '', field.spec) : null;
        if (x == null) return reject(`${field.spec.name} in the link is not a number in range`);
        value = x;
      }
      const r = applySet(scene, field.path, value);
      if (!r.ok) return reject(`the link is out of range: ${r.error}`);
      scene = r.scene;
    }
    return { scene, error: null };
  } catch {
    return reject('the link could not be read');
  }
}
