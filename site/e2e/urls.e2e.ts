// The scene lives in the URL. A link the page wrote restores the scene exactly, in a fresh
// browser context; and 10,000 malformed or hostile links (fast-check, seed printed) never
// throw, never yield an invalid scene, never touch Object.prototype, and never put link text
// into the page.
//
// Three passes: all 10,000 hashes go through the page's own parser (decodeScene from
// site/src/state/url.ts, the module the page is built from) in this process; all 10,000 are
// also pasted into an open page in Chromium (location.hash, parsed by the page's hashchange
// handler: no uncaught error, the notice iff rejected, nothing injected, no prototype changed);
// and a sample (every hand-written hostile link plus E2E_URL_NAVIGATIONS, default 200, of the
// generated ones) is loaded as a fresh page, where the fields must show the parsed scene.
import { beforeAll, describe, expect, test } from 'vitest';
import fc from 'fast-check';
import {
  DEFAULT_SCENE,
  NUM_PATHS,
  NUM_SPECS,
  VEC_PATHS,
  VEC_SPECS,
  applySet,
  checkScene,
} from '../src/state/scene';
import { decodeScene, encodeScene } from '../src/state/url';
import { allProblems, useSession } from './harness';
import { pageMismatches } from './expected';
import { sceneArb } from './arbitraries';
import {
  field,
  openedWith,
  sameScene,
  sceneFromFields,
  sceneFromUrl,
  waitForHashChange,
  SECTION_IDS,
} from './page';

// A new seed each run, printed below; E2E_SEED=<n> replays one. (Seed 1850611136 found the
// plane view that drew no handles for a subnormal plane normal: fixed in the view's units.)
const SEED = Number(process.env.E2E_SEED ?? Math.floor(Math.random() * 2 ** 31));
const FUZZ_RUNS = 10_000;
const NAVIGATIONS = Number(process.env.E2E_URL_NAVIGATIONS ?? 200);
// Text that only a hostile link contains: it must never appear in a notice or the page.
const MARK = 'ZQX';

const session = useSession();

beforeAll(() => {
  console.log(`urls.e2e.ts: fast-check seed ${SEED} (rerun with E2E_SEED=${SEED})`);
});

const KEYS = [...VEC_PATHS.map((p) => VEC_SPECS[p].key), ...NUM_PATHS.map((p) => NUM_SPECS[p].key)];
const JUNK_KEYS = [
  '__proto__',
  'constructor',
  'prototype',
  'toString',
  'hasOwnProperty',
  'valueOf',
  '__defineGetter__',
  `${MARK}`,
  `o.${MARK}`,
  'O',
  '',
  ' o',
  'o ',
  '%6F',
];
const TOKENS = [
  '0',
  '-0',
  '1',
  '1.5',
  '-1',
  'inf',
  '-inf',
  'Infinity',
  'NaN',
  '1e400',
  '-1e400',
  '1e-400',
  '5e-324',
  '1e6',
  '1000001',
  '1e+6',
  '0x10',
  '1,5',
  '01',
  '1.50',
  '+1',
  '.5',
  '1.',
  '1e5',
  '1e-7',
  '',
  ' ',
  `${MARK}`,
  `<img src=x onerror=alert("${MARK}")>`,
  `\\(${MARK}\\)`,
  `$\\href{javascript:alert(1)}{${MARK}}$`,
  '%00',
  '%',
  '%E2%88%9E',
  '∞',
  '\u2212' + '1',
];

const tokenArb = fc.oneof(
  fc.constantFrom(...TOKENS),
  fc.double({ noNaN: false }).map(String),
  fc.double().map((x) => x.toExponential()),
  fc.string({ maxLength: 8 }),
);
const keyArb = fc.oneof(
  fc.constantFrom(...KEYS),
  fc.constantFrom(...JUNK_KEYS),
  fc.string({ maxLength: 6 }),
);
const partArb = fc
  .tuple(
    keyArb,
    fc.array(tokenArb, { minLength: 0, maxLength: 4 }),
    fc.constantFrom('=', '', '==', '=='),
  )
  .map(([k, vs, eq]) => `${k}${eq}${vs.join(',')}`);
const partsArb = fc
  .array(partArb, { minLength: 1, maxLength: 6 })
  .chain((ps) => fc.constantFrom('&', ';', '&&', '#').map((sep) => ps.join(sep)));

const EDIT_CHARS = '=&,.-+e0123456789#%?;:/<>"\'` \\∞\u2028x';
/** A link the page wrote, then damaged by a few character edits. */
const mutatedArb = fc
  .tuple(
    sceneArb.map(encodeScene),
    fc.array(fc.tuple(fc.nat(), fc.nat({ max: 2 }), fc.constantFrom(...EDIT_CHARS)), {
      minLength: 1,
      maxLength: 4,
    }),
  )
  .map(([hash, edits]) => {
    let h = hash;
    for (const [at, op, ch] of edits) {
      const i = h.length ? at % (h.length + 1) : 0;
      h =
        op === 0
          ? h.slice(0, i) + ch + h.slice(i)
          : op === 1
            ? h.slice(0, i) + h.slice(i + 1)
            : h.slice(0, i) + ch + h.slice(i + 1);
    }
    return h;
  });

const HOSTILE = [
  `__proto__=1`,
  `__proto__[polluted]=${MARK}`,
  `constructor=1,2,3`,
  `constructor.prototype.polluted=1`,
  `o=1,2,3&__proto__=4,5,6`,
  `o=1,2,3&o=1,2,3`,
  `o=1,2`,
  `o=1,2,3,4`,
  `o=NaN,0,0`,
  `o=Infinity,0,0`,
  `tx=-inf`,
  `tn=inf`,
  `r=0x10`,
  `r=-1`,
  `r=1e400`,
  `o=0.1000000000000000055511151231257827,0,0`,
  `o=${'9'.repeat(400)},0,0`,
  `o=1,2,3&` + 'x'.repeat(2000),
  `%3Cscript%3Ealert(%22${MARK}%22)%3C%2Fscript%3E`,
  `<script>alert("${MARK}")</script>`,
  `o=<img src=x onerror=alert(1)>,0,0`,
  `javascript:alert("${MARK}")`,
  `r=1&${MARK}=\\href{javascript:alert(1)}{x}`,
  `=1`,
  `&`,
  `&&&`,
  `o`,
  `o=`,
  `%`,
  `%E0%A4%A`,
  `o=1%2C2%2C3`,
  `ph=2`,
  `pd=0`,
  `ms=0,0,0`,
];

const hashArb: fc.Arbitrary<string> = fc.oneof(
  { arbitrary: sceneArb.map(encodeScene), weight: 2 },
  { arbitrary: mutatedArb, weight: 4 },
  { arbitrary: partsArb, weight: 4 },
  { arbitrary: fc.constantFrom(...HOSTILE), weight: 1 },
  { arbitrary: fc.string({ unit: 'binary', maxLength: 64 }), weight: 2 },
  { arbitrary: fc.string({ minLength: 1000, maxLength: 1100 }), weight: 1 },
);

/** Own property names and values of the built-in prototypes, to prove nothing was added. */
function prototypeSnapshot(): string {
  const protos = [Object.prototype, Array.prototype, Function.prototype, String.prototype];
  return JSON.stringify(protos.map((p) => Object.getOwnPropertyNames(p).sort()));
}

/** The decoded scene is a plain object of exactly the default scene's shape. */
function plainShape(value: unknown, like: unknown): boolean {
  if (typeof like !== 'object' || like === null) return typeof value === typeof like;
  if (typeof value !== 'object' || value === null) return false;
  if (Object.getPrototypeOf(value) !== Object.prototype) return false;
  const keys = Object.keys(value).sort();
  const want = Object.keys(like).sort();
  return (
    keys.join() === want.join() &&
    want.every((k) =>
      plainShape((value as Record<string, unknown>)[k], (like as Record<string, unknown>)[k]),
    )
  );
}

/** Problems with one hash, through the parser; empty when it was handled as it must be. */
function parserProblems(hash: string): string[] {
  const out: string[] = [];
  let d: ReturnType<typeof decodeScene>;
  try {
    d = decodeScene(hash);
  } catch (e) {
    return [`threw ${String(e)}`];
  }
  if (!plainShape(d.scene, DEFAULT_SCENE))
    out.push('the scene is not a plain object of the scene shape');
  if (d.error === null) {
    const invalid = checkScene(d.scene);
    if (invalid) out.push(`accepted an invalid scene: ${invalid}`);
    const again = decodeScene(encodeScene(d.scene));
    if (again.error !== null || !sameScene(again.scene, d.scene))
      out.push('accepted a scene that does not round-trip');
  } else {
    if (typeof d.error !== 'string' || d.error.length === 0) out.push('rejected without a message');
    if (!sameScene(d.scene, DEFAULT_SCENE)) out.push('rejected, but the scene is not the default');
    if (d.error.includes(MARK)) out.push(`the message repeats link text: ${d.error}`);
  }
  return out;
}

describe('a link the page wrote', () => {
  test('restores the scene exactly in a fresh context (fields, link and results)', async () => {
    const scenes = fc.sample(sceneArb, { seed: SEED, numRuns: 6 });
    // Values that are easy to lose on the way: −0, ∞, a subnormal, the shortest round-trip digits.
    const special = [
      ['ray.origin', { x: -0, y: 0.1 + 0.2, z: 5e-324 }],
      ['range.tMax', Infinity],
      ['range.tMin', -0],
      ['sphere.radius', 1 / 3],
      ['transform.rotate', { x: -360, y: 360, z: 1e-300 }],
    ] as const;
    let s = DEFAULT_SCENE;
    for (const [p, v] of special) {
      const r = applySet(s, p, v);
      if (!r.ok) throw new Error(r.error);
      s = r.scene;
    }
    for (const scene of [s, ...scenes]) {
      const hash = encodeScene(scene);
      console.log(`round trip of #${hash}`);
      const o = await session.open({ hash });
      try {
        expect(sameScene(await sceneFromFields(o.page), scene)).toBe(true);
        const url = await sceneFromUrl(o.page);
        expect(url.error).toBeNull();
        expect(url.hash).toBe(hash ? `#${hash}` : '');
        await expect(o.page.locator('.intro .notice').count()).resolves.toBe(0);
        expect(await pageMismatches(o.page, scene)).toEqual([]);
        expect(allProblems(o.problems)).toEqual([]);
      } finally {
        await o.close();
      }
    }
  });

  test('a scene edited in one page opens identically from its link in another', async () => {
    const a = await session.open();
    try {
      await field(a.page, 'sphere.center.x').fill('-0');
      await field(a.page, 'range.tMax').fill('12.5');
      await field(a.page, 'ray.direction.y', 'sphere').fill('-0.3333333333333333');
      await field(a.page, 'transform.scale.z').fill('2e-7');
      await field(a.page, 'precision.distance').fill('123456');
      await waitForHashChange(a.page, '');
      // The link is written after a debounce; wait until it holds the last edit.
      await a.page.waitForFunction(() => location.hash.includes('pd=123456'));
      const scene = await sceneFromFields(a.page);
      const href = await a.page.evaluate(() => location.href);
      const b = await session.browser.newContext();
      try {
        const page = await b.newPage();
        await page.goto(href);
        await page.waitForSelector('#precision input');
        expect(sameScene(await sceneFromFields(page), scene)).toBe(true);
        expect(Object.is(scene.sphere.center.x, -0)).toBe(true);
      } finally {
        await b.close();
      }
      expect(allProblems(a.problems)).toEqual([]);
    } finally {
      await a.close();
    }
  });
});

describe(`${FUZZ_RUNS} malformed or hostile links`, () => {
  test('the parser never throws, never accepts an invalid scene, never touches a prototype', () => {
    const before = prototypeSnapshot();
    const failures: string[] = [];
    let accepted = 0;
    fc.assert(
      fc.property(hashArb, (hash) => {
        const p = parserProblems(hash);
        if (decodeScene(hash).error === null) accepted++;
        if (p.length) failures.push(`${JSON.stringify(hash.slice(0, 120))}: ${p.join('; ')}`);
        return p.length === 0;
      }),
      { seed: SEED, numRuns: FUZZ_RUNS, endOnFailure: true },
    );
    expect(failures).toEqual([]);
    expect(prototypeSnapshot()).toBe(before);
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
    // Both branches were exercised: some links are valid, most are not.
    expect(accepted).toBeGreaterThan(FUZZ_RUNS / 20);
    expect(accepted).toBeLessThan(FUZZ_RUNS);
  });

  test(`in the browser, all ${FUZZ_RUNS} as links pasted into an open page: no uncaught error, the notice iff rejected`, async () => {
    // The page's own hashchange handler parses each link (location.hash set in the page, as a
    // link pasted into the address bar does); the parse the page should have made is decoded
    // here from the hash as the browser normalised it.
    const hashes = fc.sample(hashArb, { seed: SEED, numRuns: FUZZ_RUNS });
    const o = await session.open();
    const { page, problems } = o;
    try {
      const seen = await page.evaluate(
        async ({ hashes, mark }) => {
          const protos = (): string =>
            JSON.stringify(
              [Object.prototype, Array.prototype, Function.prototype, String.prototype].map((p) =>
                Object.getOwnPropertyNames(p).sort(),
              ),
            );
          const before = protos();
          const out: { hash: string; notice: string | null; bad: string[] }[] = [];
          for (const h of hashes) {
            const href = location.href;
            const changed = new Promise((resolve) =>
              window.addEventListener('hashchange', resolve, { once: true }),
            );
            location.hash = h;
            // No event when the URL did not change (the same link twice in a row).
            if (location.href !== href) await changed;
            // Svelte applies the new scene in microtasks after the handler.
            for (let k = 0; k < 5; k++) await Promise.resolve();
            const bad: string[] = [];
            if (({} as Record<string, unknown>).polluted !== undefined) bad.push('polluted');
            const injected = document.querySelectorAll(
              'main img, main script, main iframe, [onerror], [onload]',
            ).length;
            if (injected > 0) bad.push(`${injected} injected elements`);
            const notice = document.querySelector('.intro .notice')?.textContent ?? null;
            if (notice?.includes(mark)) bad.push('link text in the notice');
            out.push({ hash: location.hash, notice, bad });
          }
          if (protos() !== before)
            out.push({ hash: '', notice: null, bad: ['a prototype changed'] });
          if (document.body.innerText.includes(mark))
            out.push({ hash: '', notice: null, bad: ['link text in the page'] });
          return out;
        },
        { hashes, mark: MARK },
      );
      const failures: string[] = [];
      let rejected = 0;
      for (const [i, r] of seen.entries()) {
        const bad = [...r.bad];
        const id = r.hash.slice(1);
        // A section's id scrolls to it and keeps the scene (and any notice) as it was.
        if (r.hash !== '' && !(SECTION_IDS as readonly string[]).includes(id)) {
          const d = openedWith(r.hash);
          if (d.error !== null) rejected++;
          if ((r.notice !== null) !== (d.error !== null))
            bad.push(`notice ${r.notice === null ? 'missing' : 'shown'} for error ${d.error}`);
          else if (d.error !== null && !r.notice!.includes(d.error))
            bad.push(`notice "${r.notice}" does not give the reason "${d.error}"`);
        }
        if (bad.length)
          failures.push(`#${i} ${JSON.stringify(r.hash.slice(0, 120))}: ${bad.join('; ')}`);
      }
      expect(failures.slice(0, 20)).toEqual([]);
      expect(seen.length).toBe(FUZZ_RUNS);
      // Both branches ran in the page: most links were rejected, some loaded a scene.
      expect(rejected).toBeGreaterThan(FUZZ_RUNS / 2);
      expect(rejected).toBeLessThan(FUZZ_RUNS);
      expect(problems.pageErrors).toEqual([]);
      expect(problems.consoleErrors).toEqual([]);
      expect(problems.cspViolations).toEqual([]);
      expect(problems.foreignRequests).toEqual([]);
    } finally {
      await o.close();
    }
  }, 900_000);

  test('in the browser: no uncaught error, the notice iff rejected, fields = the parsed scene', async () => {
    const generated = fc.sample(hashArb, { seed: SEED, numRuns: FUZZ_RUNS });
    const stride = Math.max(1, Math.floor(generated.length / Math.max(1, NAVIGATIONS)));
    const sample = [
      ...HOSTILE,
      ...generated.filter((_, i) => i % stride === 0).slice(0, NAVIGATIONS),
    ];
    const o = await session.open();
    const { page, problems } = o;
    const baseline = await page.evaluate(() =>
      JSON.stringify(
        [Object.prototype, Array.prototype, Function.prototype].map((p) =>
          Object.getOwnPropertyNames(p).sort(),
        ),
      ),
    );
    const failures: string[] = [];
    try {
      for (const [i, hash] of sample.entries()) {
        await page.goto(`${session.server.url}?fuzz=${i}#${hash}`, {
          waitUntil: 'domcontentloaded',
        });
        await page.waitForSelector('#precision input');
        const seen = await page.evaluate(() => location.hash);
        const d = openedWith(seen);
        const state = await page.evaluate((mark) => {
          const notice = document.querySelector('.intro .notice');
          return {
            notice: notice?.textContent ?? null,
            protos: JSON.stringify(
              [Object.prototype, Array.prototype, Function.prototype].map((p) =>
                Object.getOwnPropertyNames(p).sort(),
              ),
            ),
            polluted: ({} as Record<string, unknown>).polluted !== undefined,
            injected: document.querySelectorAll(
              'main img, main script, main iframe, [onerror], [onload]',
            ).length,
            markInPage: document.body.innerText.includes(mark),
          };
        }, MARK);
        const bad: string[] = [];
        if ((state.notice !== null) !== (d.error !== null))
          bad.push(`notice ${state.notice === null ? 'missing' : 'shown'} for error ${d.error}`);
        if (d.error !== null && state.notice !== null && !state.notice.includes(d.error))
          bad.push(`notice "${state.notice}" does not give the reason "${d.error}"`);
        if (state.protos !== baseline || state.polluted) bad.push('a built-in prototype changed');
        if (state.injected > 0) bad.push(`${state.injected} injected elements`);
        if (state.markInPage) bad.push('link text appears in the page');
        if (!sameScene(await sceneFromFields(page), d.scene))
          bad.push('the fields do not show the parsed scene');
        if (bad.length)
          failures.push(`#${i} ${JSON.stringify(seen.slice(0, 120))}: ${bad.join('; ')}`);
      }
    } finally {
      await o.close();
    }
    expect(failures).toEqual([]);
    expect(problems.pageErrors).toEqual([]);
    expect(problems.dialogs).toEqual([]);
    expect(problems.cspViolations).toEqual([]);
    expect(problems.foreignRequests).toEqual([]);
    // 234 page loads: 411 s at load average 6 on 2 cores, past the suite's 600 s at load 10
    // (seed 2071612702 timed out there and passed on its rerun), so this test gets 25 min.
  }, 1_500_000);
});
