// Reading and driving the page the way a reader does: its labelled fields, its summaries, its
// case labels and the link in the address bar. Expected values are computed by the tests with
// the library; nothing here knows what the numbers should be.
import type { Locator, Page } from 'playwright-core';
import { decodeScene } from '../src/state/url';
import {
  AXES,
  NUM_PATHS,
  VEC_SPECS,
  type ComponentPath,
  type NumPath,
  type Scene,
  type Vec,
  type VecPath,
} from '../src/state/scene';

export type SectionId =
  | 'ray'
  | 'plane'
  | 'transform'
  | 'sphere'
  | 'geometric'
  | 'precision'
  | 'pixels'
  | 'code'
  | 'cheat';

/** Every section's id, top to bottom (the header's links). */
export const SECTION_IDS: readonly SectionId[] = [
  'ray',
  'plane',
  'transform',
  'sphere',
  'geometric',
  'precision',
  'pixels',
  'code',
  'cheat',
];

/**
 * What the page makes of the hash it was opened with: a section's id is a place on the page
 * (the default scene, no notice); anything else is read as a scene by the page's own parser.
 */
export function openedWith(hash: string): ReturnType<typeof decodeScene> {
  const id = hash.startsWith('#') ? hash.slice(1) : hash;
  return (SECTION_IDS as readonly string[]).includes(id)
    ? { scene: decodeScene('').scene, error: null }
    : decodeScene(hash);
}

/** Accessible names of the plain number fields (a vector's fields end in e.g. "O.x"). */
const NUM_FIELD_NAME: Readonly<Record<NumPath, string>> = {
  'range.tMin': 'tMin',
  'range.tMax': 'tMax',
  'sphere.radius': 'radius r',
  tProbe: 't probe',
  'precision.distance': 'distance in radii',
  'precision.offset': 'offset h over r',
};

/** The section whose fields are read for each value (several sections repeat O, D, tMin…). */
const HOME: Readonly<Record<VecPath | NumPath, SectionId>> = {
  'ray.origin': 'ray',
  'ray.direction': 'ray',
  'plane.point': 'plane',
  'plane.normal': 'plane',
  'sphere.center': 'sphere',
  'transform.translate': 'transform',
  'transform.rotate': 'transform',
  'transform.scale': 'transform',
  'range.tMin': 'plane',
  'range.tMax': 'plane',
  'sphere.radius': 'sphere',
  tProbe: 'ray',
  'precision.distance': 'precision',
  'precision.offset': 'precision',
};

/** Every section that has a field for this value. */
export const SECTIONS_WITH: Readonly<Partial<Record<VecPath | NumPath, readonly SectionId[]>>> = {
  'ray.origin': ['ray', 'plane', 'sphere'],
  'ray.direction': ['ray', 'plane', 'sphere'],
  'plane.normal': ['plane', 'transform'],
  'range.tMin': ['plane', 'sphere'],
  'range.tMax': ['plane', 'sphere'],
};

/** The field for a number path or a vector component path ("ray.origin.x"), in a section. */
export function field(page: Page, path: NumPath | ComponentPath, section?: SectionId): Locator {
  const num = (NUM_PATHS as readonly string[]).includes(path);
  const vp = (num ? path : path.slice(0, path.lastIndexOf('.'))) as VecPath | NumPath;
  const name = num
    ? NUM_FIELD_NAME[path as NumPath]
    : `${VEC_SPECS[vp as VecPath].name}.${path.slice(path.lastIndexOf('.') + 1)}`;
  const where = section ?? HOME[vp];
  const op = num ? '=' : '$=';
  return page.locator(`#${where} input[aria-label${op}"${name}"]`);
}

/** Parses what a field shows (∞ and -0 as the page writes them). */
export function parseShown(text: string): number {
  if (text === '∞') return Infinity;
  if (text === '-0') return -0;
  return /^-?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i.test(text) ? Number(text) : NaN;
}

async function num(page: Page, path: NumPath | ComponentPath): Promise<number> {
  return parseShown(await field(page, path).inputValue());
}

async function vec(page: Page, path: VecPath): Promise<Vec> {
  const [x, y, z] = await Promise.all(AXES.map((a) => num(page, `${path}.${a}`)));
  return { x: x!, y: y!, z: z! };
}

/** The whole scene as the number fields show it (each value read from its home section). */
export async function sceneFromFields(page: Page): Promise<Scene> {
  return {
    ray: { origin: await vec(page, 'ray.origin'), direction: await vec(page, 'ray.direction') },
    range: { tMin: await num(page, 'range.tMin'), tMax: await num(page, 'range.tMax') },
    plane: { point: await vec(page, 'plane.point'), normal: await vec(page, 'plane.normal') },
    sphere: { center: await vec(page, 'sphere.center'), radius: await num(page, 'sphere.radius') },
    transform: {
      translate: await vec(page, 'transform.translate'),
      rotate: await vec(page, 'transform.rotate'),
      scale: await vec(page, 'transform.scale'),
    },
    tProbe: await num(page, 'tProbe'),
    precision: {
      distance: await num(page, 'precision.distance'),
      offset: await num(page, 'precision.offset'),
    },
  };
}

/** Fields that show a copy of the same value in several sections and disagree. */
export async function duplicateFieldsAgree(page: Page): Promise<string[]> {
  const bad: string[] = [];
  for (const [p, sections] of Object.entries(SECTIONS_WITH)) {
    const paths: Array<NumPath | ComponentPath> = (NUM_PATHS as readonly string[]).includes(p)
      ? [p as NumPath]
      : AXES.map((a) => `${p as VecPath}.${a}` as const);
    for (const path of paths) {
      const values = await Promise.all(sections!.map((s) => field(page, path, s).inputValue()));
      if (new Set(values).size !== 1)
        bad.push(`${path}: ${sections!.map((s, i) => `${s}=${values[i]}`).join(' ')}`);
    }
  }
  return bad;
}

/** The scene in the address bar, as the page's own parser reads it. */
export async function sceneFromUrl(
  page: Page,
): Promise<{ hash: string; scene: Scene; error: string | null }> {
  const hash = await page.evaluate(() => location.hash);
  const d = decodeScene(hash);
  return { hash, scene: d.scene, error: d.error };
}

/** Waits until location.hash differs from `before` (the page writes it after a short debounce). */
export async function waitForHashChange(page: Page, before: string): Promise<string> {
  await page.waitForFunction((b) => location.hash !== b, before, { timeout: 10_000 });
  return page.evaluate(() => location.hash);
}

/** Deep equality where numbers compare with Object.is (so −0 ≠ 0, NaN = NaN). */
export function sameScene(a: unknown, b: unknown): boolean {
  if (typeof a === 'number' && typeof b === 'number') return Object.is(a, b);
  if (typeof a !== 'object' || typeof b !== 'object' || a === null || b === null) return a === b;
  const ka = Object.keys(a).sort();
  const kb = Object.keys(b).sort();
  if (ka.join() !== kb.join()) return false;
  return ka.every((k) =>
    sameScene((a as Record<string, unknown>)[k], (b as Record<string, unknown>)[k]),
  );
}

/** The text of a section's result summary (the aria-live paragraph). */
export async function summary(page: Page, section: SectionId): Promise<string> {
  return ((await page.locator(`#${section} p.summary`).first().textContent()) ?? '').trim();
}

/** The case caption under a section's 3D view, without the "Case: " prefix. */
export async function viewCase(page: Page, section: SectionId): Promise<string> {
  const t = ((await page.locator(`#${section} .case-name`).first().textContent()) ?? '').trim();
  return t.replace(/^Case:\s*/, '');
}

/** The "current case" labels in a section's derivations, in order. */
export async function derivationCases(page: Page, section: SectionId): Promise<string[]> {
  const all = await page.locator(`#${section} .steps li.decides .case`).allTextContents();
  return all.map((t) => t.trim().replace(/^current case:\s*/, ''));
}

/** The TeX source of every "your numbers" line of a section (from KaTeX's MathML annotation). */
export async function derivationTex(page: Page, section: SectionId): Promise<string[]> {
  return page.$$eval(`#${section} .steps .num annotation[encoding="application/x-tex"]`, (els) =>
    // KaTeX prefixes display-mode sources with \displaystyle in its annotation.
    els.map((e) => (e.textContent ?? '').replace(/^\\displaystyle /, '')),
  );
}

const SUPERSCRIPT_DIGITS: Readonly<Record<string, string>> = {
  '⁰': '0',
  '¹': '1',
  '²': '2',
  '³': '3',
  '⁴': '4',
  '⁵': '5',
  '⁶': '6',
  '⁷': '7',
  '⁸': '8',
  '⁹': '9',
  '⁻': '-',
};

/** A number the page wrote as plain text: "−1.5", "1.23457×10⁸" (or ×10^8), "∞", "NaN". */
export function parsePlain(text: string): number {
  const s = text
    .trim()
    .replace(/^−/, '-')
    .replace(
      /×10\^?([⁻⁰¹²³⁴⁵⁶⁷⁸⁹-]?[⁰¹²³⁴⁵⁶⁷⁸⁹\d]+)$/,
      (_, e: string) => 'e' + [...e].map((c) => SUPERSCRIPT_DIGITS[c] ?? c).join(''),
    );
  if (s === '∞') return Infinity;
  if (s === '-∞') return -Infinity;
  return /^-?(\d+\.?\d*|\.\d+)(e-?\d+)?$|^NaN$/.test(s) ? Number(s) : Number.NaN;
}

/** True when `shown` is `x` rounded to `digits` significant digits (the page shows 6). */
export function showsRounded(shown: number, x: number, digits = 6): boolean {
  if (Object.is(x, shown)) return true;
  if (!Number.isFinite(x) || !Number.isFinite(shown)) return false;
  return Math.abs(shown - x) <= Math.abs(x) * 0.5 * 10 ** (1 - digits) * (1 + 1e-9);
}

/**
 * Scrolls a section's 3D view into the viewport and waits until it is loaded and has drawn
 * the current scene (off-screen views keep their last model until they are visible again).
 */
export async function showView(
  page: Page,
  section: SectionId,
  opts: { webgl?: boolean } = {},
): Promise<void> {
  await page.locator(`#${section} .view3d`).first().scrollIntoViewIfNeeded();
  await page.waitForFunction(
    ({ section, webgl }) => {
      const v = document.querySelector(`#${section} .scene3d`);
      if (!v) return false;
      return webgl ? !!v.querySelector('.overlay .label-handle') : !!v.querySelector('.notice');
    },
    { section, webgl: opts.webgl !== false },
    { timeout: 60_000 },
  );
  await page.evaluate(
    () =>
      new Promise<void>((resolve) =>
        requestAnimationFrame(() => requestAnimationFrame(() => resolve())),
      ),
  );
}

/** Screen position (page coordinates) of a 3D view's handle, from its label in the overlay. */
export async function handlePoint(
  page: Page,
  section: SectionId,
  label: string,
): Promise<{ x: number; y: number }> {
  const p = await page.evaluate(
    ({ section, label }) => {
      const overlay = document.querySelector(`#${section} .scene3d .overlay`);
      if (!overlay) return null;
      const span = [...overlay.querySelectorAll<HTMLElement>('.label-handle')].find(
        (s) => s.textContent === label && !s.hidden,
      );
      const m = span && /translate\(([-\d.]+)px, ([-\d.]+)px\)/.exec(span.style.transform);
      if (!m) return null;
      const r = overlay.getBoundingClientRect();
      return { x: r.left + Number(m[1]), y: r.top + Number(m[2]) };
    },
    { section, label },
  );
  if (!p) throw new Error(`no handle labelled ${label} in the 3D view of #${section}`);
  return p;
}

/** Every number field's text, keyed by section and accessible name. */
export async function allFieldTexts(page: Page): Promise<Record<string, string>> {
  return page.$$eval('main section[id] input[type="text"]', (els) =>
    Object.fromEntries(
      els.map((e) => [
        `${e.closest('section')?.id}|${e.getAttribute('aria-label')}`,
        (e as HTMLInputElement).value,
      ]),
    ),
  );
}
