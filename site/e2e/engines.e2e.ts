// Chromium computes what Node computes. The page runs the library and the derivations in the
// browser's engine; every other test computes what the page must show in Node. Those agree only
// if no result depends on an engine's own approximation: ECMAScript leaves Math.sin, Math.cos,
// Math.exp, Math.pow, Math.log2, … "implementation-approximated", and Node 20 and Chromium 156
// differ in the last bit for a few percent of arguments (printed below). A random URL test
// found it: a rotation composed by Math.sin/Math.cos gave a near-tangent ellipsoid a hit in
// the page and a miss in Node; mat4Compose now uses cosSinDeg (+, −, ×, ÷ only).
//
// Here the same code, bundled by Vite as the page is (minified), runs in Chromium on random
// scenes (fast-check, seed printed, E2E_SEED replays), and every derivation — every number as
// its IEEE bits, every TeX line, every case label — must equal Node's.
import { afterAll, beforeAll, expect, test } from 'vitest';
import fc from 'fast-check';
import { fileURLToPath } from 'node:url';
import { build } from 'vite';
import type { Browser } from 'playwright-core';
import * as entry from './engines.entry';
import { launchBrowser } from './harness';
import { sceneArb } from './arbitraries';
import { encodeScene } from '../src/state/url';
import type { Scene } from '../src/state/scene';

const SEED = Number(process.env.E2E_SEED ?? Math.floor(Math.random() * 2 ** 31));
const SCENES = 3000;
const PRECISION_SCENES = 200;

let browser: Browser;
let bundle: string;

beforeAll(async () => {
  console.log(`engines.e2e.ts: fast-check seed ${SEED} (rerun with E2E_SEED=${SEED})`);
  const out = await build({
    configFile: false,
    logLevel: 'warn',
    resolve: {
      alias: {
        rayhit: fileURLToPath(new URL('../../packages/rayhit/src/index.ts', import.meta.url)),
      },
    },
    build: {
      write: false,
      minify: true,
      lib: {
        entry: fileURLToPath(new URL('./engines.entry.ts', import.meta.url)),
        formats: ['iife'],
        name: 'rayhitEngines',
      },
    },
  });
  const outputs = Array.isArray(out) ? out : [out];
  const chunk = outputs.flatMap((o) => ('output' in o ? o.output : []))[0];
  if (!chunk || chunk.type !== 'chunk') throw new Error('vite built no chunk');
  bundle = chunk.code;
  browser = await launchBrowser();
});

afterAll(async () => {
  await browser?.close();
});

type Entry = typeof entry;

/**
 * Every derivation of each scene as one string, numbers as their 64 bits. Runs in Node and, as
 * source text, in Chromium: it may use only its arguments.
 */
function digest(e: Entry, scenes: readonly Scene[], precisionScenes: number): string[] {
  const view = new DataView(new ArrayBuffer(8));
  const bits = (x: number): string => {
    if (Number.isNaN(x)) return 'NaN'; // JavaScript cannot tell NaNs apart; their sign bits vary
    view.setFloat64(0, x);
    return view.getBigUint64(0).toString(16);
  };
  const replacer = (_k: string, v: unknown): unknown => (typeof v === 'number' ? bits(v) : v);
  return scenes.map((s, i) => {
    const { translate, rotate, scale } = s.transform;
    return JSON.stringify(
      {
        matrix: e.lib.mat4Compose(translate, rotate, scale),
        ray: e.rayDerivation(s),
        plane: e.planeDerivation(s),
        sphere: e.sphereDerivation(s),
        transform: e.transformDerivation(s),
        geometric: e.geometricDerivation(s),
        // The exact oracle is slow (BigInt); the precision table for the first scenes only.
        precision: i < precisionScenes ? e.precisionTable(e.precisionScene(s), e.oracle) : null,
      },
      replacer,
    );
  });
}

/** Where two digests first part: the JSON path and both values. */
function firstDifference(node: string, browserJson: string): string {
  const walk = (a: unknown, b: unknown, path: string): string | null => {
    if (typeof a !== 'object' || a === null || typeof b !== 'object' || b === null)
      return JSON.stringify(a) === JSON.stringify(b)
        ? null
        : `${path}: Node ${JSON.stringify(a)}, Chromium ${JSON.stringify(b)}`;
    for (const k of new Set([...Object.keys(a), ...Object.keys(b)])) {
      const d = walk(
        (a as Record<string, unknown>)[k],
        (b as Record<string, unknown>)[k],
        `${path}.${k}`,
      );
      if (d) return d;
    }
    return null;
  };
  return walk(JSON.parse(node), JSON.parse(browserJson), '') ?? 'same';
}

test('every derivation of a random scene is bit-identical in Chromium and in Node', async () => {
  const scenes = fc.sample(sceneArb, { seed: SEED, numRuns: SCENES });
  const page = await browser.newPage();
  try {
    await page.setContent('<!doctype html><link rel="icon" href="data:,"><title>engines</title>');
    await page.addScriptTag({ content: bundle });
    const inBrowser = await page.evaluate(
      ([src, sc, n]) => {
        const g = globalThis as unknown as { rayhitEngines: unknown };
        // The shared function's own source (Function, not eval: it sees only its arguments).
        const f = new Function(`return (${src})`)() as (
          e: unknown,
          s: unknown,
          n: number,
        ) => string[];
        return f(g.rayhitEngines, sc, n);
      },
      [digest.toString(), scenes, PRECISION_SCENES] as const,
    );
    const inNode = digest(entry, scenes, PRECISION_SCENES);
    const differ = scenes
      .map((s, i) => ({ s, i }))
      .filter(({ i }) => inBrowser[i] !== inNode[i])
      .map(({ s, i }) => `#${encodeScene(s)}: ${firstDifference(inNode[i]!, inBrowser[i]!)}`);
    // Why it matters: how often the engines' own Math.sin disagree on the same angles.
    const angles = scenes.flatMap((s) => [
      s.transform.rotate.x,
      s.transform.rotate.y,
      s.transform.rotate.z,
    ]);
    const browserSin = await page.evaluate(
      (a) => a.map((d) => Math.sin((d * Math.PI) / 180)),
      angles,
    );
    const sinDiffer = angles.filter(
      (d, i) => !Object.is(browserSin[i], Math.sin((d * Math.PI) / 180)),
    ).length;
    console.log(
      `engines.e2e.ts: ${SCENES} scenes, ${differ.length} differ; Math.sin(deg·π/180) differs between the engines for ${sinDiffer} of their ${angles.length} angles`,
    );
    expect(differ.slice(0, 5)).toEqual([]);
  } finally {
    await page.close();
  }
});
