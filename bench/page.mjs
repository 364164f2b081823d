// Page latency and load, measured in headless Chromium on the built page (a benchmark: it
// prints numbers and the goals from issue 3; it asserts nothing).
//
//   npm run build && npm run bench:page        (options: --runs=N --loads=N --json)
//
// Method
// - Main-thread work per input: in the page, N synthetic events (an `input` on the sphere's
//   radius field; an arrow-key `keydown` on the sphere view's selected handle). No value repeats
//   (radii 1.001, 1.002, …; the handle walks right and up in turn), as when a reader drags or
//   types: the page keeps recently typeset formulas, and a value seen before would measure that
//   cache, not the work of a new scene. For each:
//   a rAF callback A is registered, t0 = now, the event is dispatched (the handler runs and the
//   store changes), then ten chained microtasks let Svelte flush every effect (DOM and KaTeX),
//   tDom = now; then a rAF callback B is registered. All rAF callbacks of the next frame run in
//   registration order — A, the views' own render callbacks (three.js, plots), B — so B's
//   start minus A's start is the canvas work. Work = (tDom − t0) + (tB − tA): handler start to
//   DOM and canvas updated, without the idle wait for the frame. One event per frame. (The
//   field's new text is set just before t0, as the browser does before a typed input event.)
//   Before measuring, the page settles (no long task for 2 s after the scroll to the sphere)
//   and --warmup=N events of each kind run (100; their numbers are printed on their own rows).
//   What is off screen catches up in one task after the paint (site/src/components/afterPaint.ts);
//   it is not in that work, and is reported beside it: the 'rayhit:after-paint' User Timing
//   measures that start after each event, summed per event (0 when there was none).
// - Event Timing: trusted input from the DevTools protocol (keyboard presses on the radius
//   field, on the sphere view's handle, and typed digits), observed with PerformanceObserver
//   type 'event', durationThreshold 16 (the smallest allowed). Per interaction the longest
//   entry counts; an interaction with no entry took < 16 ms (reported as "<16").
// - First render (the first screen): a rAF loop from an init script marks the first frame where
//   the introduction and section 1 are up: its derivation typeset and its 3D view drawn (its
//   handle labels are placed by the renderer's first frame; at 1280×900 the view is on screen).
//   The later sections are fetched only after that (site/src/lazy/); the frame where every
//   section's derivation is typeset (and the precision table filled) is its own row, "all
//   sections typeset", as is the JavaScript fetched before it. Time from navigation start; LCP is
//   shown beside it. Cold loads, a fresh browser context each.
// - JavaScript before first render: every .js resource whose fetch started before that mark
//   (Resource Timing), its file read from site/dist and gzipped here with zlib (level 9; the
//   static server does not compress); each file's share is printed under the table. The same for
//   the "all sections typeset" mark.
import { spawn } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';
import { cpus, loadavg } from 'node:os';
import { launchChromium } from '../scripts/chromium.mjs';

const ROOT = fileURLToPath(new URL('..', import.meta.url));
const DIST = `${ROOT}site/${process.env.RAYHIT_DIST ?? 'dist'}/`;
const arg = (name, fallback) => {
  const a = process.argv.find((s) => s.startsWith(`--${name}=`));
  return a ? Number(a.slice(name.length + 3)) : fallback;
};
const RUNS = arg('runs', 300);
const WARMUP = arg('warmup', 100);
const LOADS = arg('loads', 5);
const JSON_OUT = process.argv.includes('--json');

const GOALS = { p95WorkMs: 4, p98EventMs: 50, firstRenderMs: 1000, jsKb: 250 };

if (!existsSync(`${DIST}index.html`)) {
  console.error(
    `bench:page needs the built page: ${DIST}index.html is missing. Run \`npm run build\` first.`,
  );
  process.exit(1);
}

async function serve() {
  const child = spawn(process.execPath, [`${ROOT}site/serve.mjs`], {
    env: { ...process.env, PORT: '0' },
    stdio: ['ignore', 'pipe', 'inherit'],
  });
  let out = '';
  const origin = await new Promise((resolve, reject) => {
    child.stdout.on('data', (b) => {
      out += b;
      const m = /http:\/\/127\.0\.0\.1:(\d+)\//.exec(out);
      if (m) resolve(`http://127.0.0.1:${m[1]}`);
    });
    child.once('exit', (code) => reject(new Error(`serve.mjs exited with ${code}`)));
  });
  return { origin, close: () => child.kill() };
}

const quantile = (xs, q) => {
  if (xs.length === 0) return NaN;
  const s = [...xs].sort((a, b) => a - b);
  const i = Math.min(s.length - 1, Math.max(0, Math.ceil(q * s.length) - 1));
  return s[i];
};
const median = (xs) => quantile(xs, 0.5);

// Marks the first render and the frame with every section typeset (see the header), and keeps
// LCP and Event Timing entries.
const INIT = `(() => {
  const w = window;
  w.__bench = { firstRender: null, allTypeset: null, lcp: null, events: [] };
  const firstScreen = () =>
    !!document.querySelector('#ray .steps .katex') &&
    !!document.querySelector('#ray .scene3d .overlay .label-handle');
  const allTypeset = () => {
    for (const id of ['ray', 'plane', 'transform', 'sphere', 'geometric'])
      if (!document.querySelector('#' + id + ' .steps .katex')) return false;
    return !!document.querySelector('#precision tbody tr') && firstScreen();
  };
  const tick = () => {
    if (w.__bench.firstRender === null && firstScreen()) {
      w.__bench.firstRender = performance.now();
      performance.mark('rayhit-first-render');
    }
    if (w.__bench.allTypeset === null && allTypeset()) {
      w.__bench.allTypeset = performance.now();
      performance.mark('rayhit-all-sections-typeset');
    }
    if (w.__bench.allTypeset === null) requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
  new PerformanceObserver((l) => {
    for (const e of l.getEntries()) w.__bench.lcp = e.startTime;
  }).observe({ type: 'largest-contentful-paint', buffered: true });
  new PerformanceObserver((l) => {
    for (const e of l.getEntries())
      w.__bench.events.push({ name: e.name, duration: e.duration, interactionId: e.interactionId || 0, startTime: e.startTime });
  }).observe({ type: 'event', durationThreshold: 16, buffered: true });
})();`;

async function openPage(browser, origin) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
  await context.addInitScript(INIT);
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  await page.goto(`${origin}/`);
  await page.waitForFunction(() => window.__bench?.allTypeset != null, undefined, {
    timeout: 60_000,
  });
  return { context, page, errors };
}

async function loadMetrics(browser, origin) {
  const { context, page } = await openPage(browser, origin);
  const m = await page.evaluate(() => ({
    firstRender: window.__bench.firstRender,
    allTypeset: window.__bench.allTypeset,
    lcp: window.__bench.lcp,
    js: performance
      .getEntriesByType('resource')
      .filter((e) => new URL(e.name).pathname.endsWith('.js'))
      .map((e) => ({ path: new URL(e.name).pathname, startTime: e.startTime })),
  }));
  await context.close();
  const sizes = (until) => {
    const files = [...new Set(m.js.filter((e) => e.startTime < until).map((e) => e.path))];
    let raw = 0;
    let gz = 0;
    const perFile = [];
    for (const f of files) {
      const body = readFileSync(`${DIST}${f.replace(/^\//, '')}`);
      const g = gzipSync(body, { level: 9 }).length;
      raw += body.length;
      gz += g;
      perFile.push(g);
    }
    return { files, raw, gz, perFile };
  };
  const { files, raw, gz, perFile } = sizes(m.firstRender);
  const all = sizes(m.allTypeset);
  const later = [...new Set(m.js.filter((e) => e.startTime >= m.firstRender).map((e) => e.path))];
  return {
    firstRender: m.firstRender,
    allTypeset: m.allTypeset,
    lcp: m.lcp,
    files,
    perFile,
    raw,
    gz,
    allGz: all.gz,
    allFiles: all.files.length,
    later,
  };
}

/** In-page: N synthetic events, each measured from handler start to DOM and canvas updated. */
async function workPerInput(page, kind, runs, start = 0) {
  return page.evaluate(
    async ({ kind, runs, start }) => {
      const frame = () => new Promise((r) => requestAnimationFrame(() => r()));
      const field = document.querySelector('#sphere input[aria-label="radius r"]');
      const view = document.querySelector('#sphere .scene3d .view');
      if (!field || !view) throw new Error('bench: the sphere section has no radius field or view');
      const samples = [];
      const domSamples = [];
      const starts = [];
      const later = [];
      const po = new PerformanceObserver((l) => {
        for (const e of l.getEntries())
          if (e.name === 'rayhit:after-paint') later.push({ start: e.startTime, ms: e.duration });
      });
      po.observe({ type: 'measure' });
      for (let i = 0; i < runs + 10; i++) {
        await frame();
        let tA = 0;
        let tB = 0;
        requestAnimationFrame(() => (tA = performance.now()));
        // The typed text is in the field before its input event, as when a reader types: the
        // clock starts at the dispatch, where the page's handler starts.
        if (kind === 'field') field.value = String(1 + (start + i + 1) / 1000);
        const t0 = performance.now();
        if (i >= 10) starts.push(t0);
        if (kind === 'field') {
          field.dispatchEvent(new Event('input', { bubbles: true }));
        } else {
          const key = i % 2 === 0 ? 'ArrowRight' : 'ArrowUp';
          view.dispatchEvent(
            new KeyboardEvent('keydown', { key, bubbles: true, cancelable: true }),
          );
        }
        let p = Promise.resolve();
        for (let k = 0; k < 10; k++) p = p.then(() => undefined);
        await p;
        const tDom = performance.now();
        await new Promise((r) =>
          requestAnimationFrame(() => {
            tB = performance.now();
            r();
          }),
        );
        if (i >= 10) {
          samples.push(tDom - t0 + (tB - tA));
          domSamples.push(tDom - t0);
        }
      }
      await frame();
      await new Promise((r) => setTimeout(r, 0));
      po.disconnect();
      // Each measure belongs to the last event that started before it.
      const afterPaint = starts.map(() => 0);
      for (const m of later) {
        let k = starts.length - 1;
        while (k >= 0 && starts[k] > m.start) k--;
        if (k >= 0) afterPaint[k] += m.ms;
      }
      return { samples, domSamples, afterPaint };
    },
    { kind, runs, start },
  );
}

/**
 * Waits until the page has had no long task (≥ 50 ms) for 2 s, at most 20 s: scrolling to the
 * sphere mounts the views near it (WebGL contexts, shader compiles) and typesets what came near.
 */
async function settle(page) {
  await page.evaluate(
    () =>
      new Promise((resolve) => {
        const t0 = performance.now();
        let last = t0;
        const po = new PerformanceObserver((l) => {
          for (const e of l.getEntries()) last = Math.max(last, e.startTime + e.duration);
        });
        po.observe({ type: 'longtask' });
        const check = () => {
          const now = performance.now();
          if (now - last >= 2000 || now - t0 >= 20_000) {
            po.disconnect();
            resolve();
          } else setTimeout(check, 100);
        };
        check();
      }),
  );
}

/** Trusted key presses; returns, per interaction, its longest Event Timing duration or null. */
async function eventTiming(page, runs) {
  const radius = page.locator('#sphere input[aria-label="radius r"]');
  const view = page.locator('#sphere .scene3d .view');
  const out = { field: [], handle: [], typing: [] };
  const collect = async (bucket, act) => {
    const before = await page.evaluate(() => window.__bench.events.length);
    for (let i = 0; i < runs; i++) await act(i);
    await page.waitForTimeout(500);
    const entries = await page.evaluate((n) => window.__bench.events.slice(n), before);
    // Group entries by interaction (keydown and keyup of one press share an interactionId).
    const by = new Map();
    for (const e of entries) {
      if (!e.interactionId) continue;
      by.set(e.interactionId, Math.max(by.get(e.interactionId) ?? 0, e.duration));
    }
    const reported = [...by.values()];
    out[bucket] = [...reported, ...Array(Math.max(0, runs - reported.length)).fill(null)];
  };
  await radius.focus();
  // Every press a new scene (see the header): the radius only grows, the handle walks.
  await collect('field', () => page.keyboard.press('ArrowUp'));
  await view.focus();
  await page.keyboard.press('Tab'); // select the first handle
  await collect('handle', (i) => page.keyboard.press(i % 2 ? 'ArrowUp' : 'ArrowRight'));
  await radius.focus();
  await page.keyboard.press('End');
  // Digits appended to a radius whose first digits change every 6 presses (set without an
  // input event, so not an interaction): each typed value is new.
  await collect('typing', async (i) => {
    if (i % 6 === 0) await radius.evaluate((el, v) => (el.value = v), `1.${100 + i / 6}`);
    await page.keyboard.press(String((i * 7) % 10));
  });
  return out;
}

const fmtMs = (x) => (x === null ? '<16' : Number.isFinite(x) ? x.toFixed(2) : 'n/a');
/** A quantile of Event Timing durations; null (shown "<16") when it falls below the threshold. */
const eventQuantile = (xs, q) => {
  // Unreported interactions are below the 16 ms threshold: sort them first.
  const vals = xs.map((x) => (x === null ? -1 : x));
  const v = quantile(vals, q);
  return v < 0 ? null : v;
};
const p98Event = (xs) => eventQuantile(xs, 0.98);

const server = await serve();
const browser = await launchChromium();
try {
  const loads = [];
  for (let i = 0; i < LOADS; i++) loads.push(await loadMetrics(browser, server.origin));
  const { context, page, errors } = await openPage(browser, server.origin);
  await page.locator('#sphere .view3d').scrollIntoViewIfNeeded();
  await page.waitForSelector('#sphere .scene3d .overlay .label-handle', { timeout: 60_000 });
  // Select a handle for the synthetic key events (the first Tab in the view picks O).
  await page.locator('#sphere .scene3d .view').focus();
  await page.keyboard.press('Tab');
  await settle(page);
  // Warm-up, reported on its own rows: the first inputs after the scroll also pay for compiling
  // the input path (each kind measured first came out 1–2 ms worse at p95 than measured second).
  const warmField = await workPerInput(page, 'field', WARMUP);
  const warmHandle = await workPerInput(page, 'handle', WARMUP);
  const field = await workPerInput(page, 'field', RUNS, WARMUP + 10);
  const handle = await workPerInput(page, 'handle', RUNS);
  const et = await eventTiming(page, Math.min(RUNS, 150));
  await context.close();

  const allEt = [...et.field, ...et.handle, ...et.typing];
  const first = loads.map((l) => l.firstRender);
  const allTypeset = loads.map((l) => l.allTypeset);
  const lcp = loads.map((l) => l.lcp).filter((x) => x !== null);
  const kb = loads[0].gz / 1024;
  const row = (name, med, p95, p98, goal, ok) => ({ name, med, p95, p98, goal, ok });
  const work = (name, x) =>
    row(
      name,
      median(x.samples),
      quantile(x.samples, 0.95),
      undefined,
      `p95 ≤ ${GOALS.p95WorkMs} ms`,
      quantile(x.samples, 0.95) <= GOALS.p95WorkMs,
    );
  const dom = (x) =>
    row(
      '  of which DOM + KaTeX (before the frame)',
      median(x.domSamples),
      quantile(x.domSamples, 0.95),
      undefined,
      '',
      null,
    );
  const info = (name, x) =>
    row(name, median(x.samples), quantile(x.samples, 0.95), undefined, '', null);
  const afterRow = (x) =>
    row(
      '  then, after the paint: off-screen catch-up (not in the work above)',
      median(x.afterPaint),
      quantile(x.afterPaint, 0.95),
      undefined,
      '',
      null,
    );
  const etRow = (name, xs, goal) =>
    row(
      name,
      eventQuantile(xs, 0.5),
      eventQuantile(xs, 0.95),
      p98Event(xs),
      goal ? `p98 ≤ ${GOALS.p98EventMs} ms` : '',
      goal ? (p98Event(xs) ?? 0) <= GOALS.p98EventMs : null,
    );
  const rows = [
    work('main-thread work per input: radius field (input event)', field),
    dom(field),
    afterRow(field),
    work('main-thread work per input: 3D handle (arrow key)', handle),
    dom(handle),
    afterRow(handle),
    info(`  warm-up: the first ${WARMUP} radius-field inputs after the page settled`, warmField),
    info(`  warm-up: the first ${WARMUP} handle keys after them`, warmHandle),
    etRow('Event Timing duration, all trusted key input', allEt, true),
    etRow('  radius field arrow keys', et.field, false),
    etRow('  3D handle arrow keys', et.handle, false),
    etRow('  typing digits', et.typing, false),
    row(
      `time to first render: intro + section 1 typeset, its 3D view drawn (${LOADS} cold loads)`,
      median(first),
      quantile(first, 0.95),
      undefined,
      `≤ ${GOALS.firstRenderMs} ms`,
      median(first) <= GOALS.firstRenderMs,
    ),
    row(
      '  then all sections typeset (every derivation, the precision table)',
      median(allTypeset),
      quantile(allTypeset, 0.95),
      undefined,
      '',
      null,
    ),
    row('largest contentful paint', median(lcp), quantile(lcp, 0.95), undefined, '', null),
  ];
  if (JSON_OUT) {
    console.log(JSON.stringify({ rows, loads, et, field, handle }, null, 2));
  } else {
    const cell = (x) => (x === undefined ? '' : fmtMs(x));
    console.log(
      `rayhit page benchmark — headless Chromium (SwiftShader), ${RUNS} events per input kind, ` +
        `${cpus().length} cores, load average ${loadavg()
          .map((x) => x.toFixed(1))
          .join(' ')} at the end`,
    );
    console.log('');
    console.log('| metric | median ms | p95 ms | p98 ms | goal | meets |');
    console.log('|---|---:|---:|---:|---|---|');
    for (const r of rows)
      console.log(
        `| ${r.name} | ${cell(r.med)} | ${cell(r.p95)} | ${cell(r.p98)} | ${r.goal} | ${r.ok === null ? '' : r.ok ? 'yes' : 'NO'} |`,
      );
    console.log(
      `| JavaScript before first render (gzip, zlib -9) | ${kb.toFixed(1)} KB | | | ≤ ${GOALS.jsKb} KB | ${kb <= GOALS.jsKb ? 'yes' : 'NO'} |`,
    );
    console.log(
      `|   JavaScript before all sections typeset (gzip, zlib -9) | ${(loads[0].allGz / 1024).toFixed(1)} KB | | | | |`,
    );
    console.log('');
    console.log(
      `JS before first render (gzip each): ${loads[0].files.map((f, i) => `${f} ${(loads[0].perFile[i] / 1024).toFixed(1)} KB`).join(', ')} (${(loads[0].raw / 1024).toFixed(1)} KB raw)`,
    );
    console.log(`JS loaded after it: ${loads[0].later.join(', ') || 'none'}`);
    console.log(
      `Event Timing: ${allEt.filter((x) => x !== null).length} of ${allEt.length} interactions reached the 16 ms threshold`,
    );
    if (errors.length) console.log(`page errors during the run: ${errors.join(' | ')}`);
  }
} finally {
  await browser.close();
  server.close();
}
