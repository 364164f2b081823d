// npm run bench:preview — the ray-traced preview's speed in headless Chromium (WebGL2 on
// SwiftShader, a CPU rasteriser: a real GPU is orders of magnitude faster), on the built page:
//  - frames per second at 512×512 and 1280×720: each frame is drawn and waited for (a 1-pixel
//    readback), so the number is work done, not frames queued;
//  - time to first image: from navigation start to the preview's first drawn frame;
//  - the CPU fallback's full-frame time at 640×360 with 1 and 2 Web Workers (coarse pass
//    included), the median of several runs.
// Needs `npm run build -w site` first. Prints a table.
import { spawn } from 'node:child_process';
import { existsSync } from 'node:fs';
import { cpus, loadavg } from 'node:os';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const root = fileURLToPath(new URL('..', import.meta.url));
const dist = `${root}site/${process.env.RAYHIT_DIST ?? 'dist'}/index.html`;
const serveScript = `${root}site/serve.mjs`;
const CHROMIUM = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';
const ARGS = [
  '--headless=new',
  '--no-sandbox',
  '--disable-gpu',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1',
  '--component-updater=url-source=http://127.0.0.1:9',
];
const FRAMES = Number(process.env.PREVIEW_BENCH_FRAMES ?? 30);
const CPU_RUNS = Number(process.env.PREVIEW_BENCH_CPU_RUNS ?? 5);
const PREVIEW = '#pixels [data-probe="preview"]';

if (!existsSync(dist)) {
  console.error(
    `bench:preview needs the built page (${dist}); run \`npm run build -w site\` first.`,
  );
  process.exit(1);
}
if (!existsSync(CHROMIUM)) {
  console.error(`bench:preview needs Chromium at ${CHROMIUM} (or set CHROMIUM_PATH).`);
  process.exit(1);
}

/** Starts site/serve.mjs on a free port; resolves with its URL and a stop function. */
function serve() {
  const child = spawn(process.execPath, [serveScript], {
    env: { ...process.env, PORT: '0' },
    stdio: ['ignore', 'pipe', 'inherit'],
  });
  return new Promise((resolve, reject) => {
    let out = '';
    const timer = setTimeout(() => reject(new Error('serve.mjs printed no URL in 20 s')), 20_000);
    child.stdout.on('data', (b) => {
      out += b.toString();
      const m = /http:\/\/127\.0\.0\.1:(\d+)\//.exec(out);
      if (m) {
        clearTimeout(timer);
        resolve({ url: m[0], stop: () => child.kill() });
      }
    });
    child.once('exit', (code) => reject(new Error(`serve.mjs exited with ${code}`)));
  });
}

const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
};

/** Sizes the preview's frame to exactly w×h CSS pixels (CSSOM, allowed by the page's CSP). */
async function sizePreview(page, w, h) {
  await page.evaluate(
    ({ sel, w, h }) => {
      const el = document.querySelector(sel);
      el.style.width = `${w}px`;
      el.style.height = `${h}px`;
      el.style.aspectRatio = 'auto';
    },
    { sel: PREVIEW, w, h },
  );
  await page.waitForFunction(
    ({ sel, w, h }) => {
      const p = document.querySelector(sel).rayhitProbe;
      const s = p.size();
      return s.width === w && s.height === h && p.path() === 'gpu';
    },
    { sel: PREVIEW, w, h },
    { timeout: 30_000, polling: 50 },
  );
}

async function main() {
  const server = await serve();
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: ARGS });
  const rows = [];
  try {
    // DPR 1, so CSS pixels are image pixels (the cap and budget do not interfere).
    const context = await browser.newContext({
      viewport: { width: 1400, height: 900 },
      deviceScaleFactor: 1,
    });
    const page = await context.newPage();
    await page.goto(server.url, { waitUntil: 'load' });
    await page.waitForFunction(
      (sel) => {
        const p = document.querySelector(sel)?.rayhitProbe;
        return p && p.firstImageMs() !== null;
      },
      PREVIEW,
      { timeout: 120_000, polling: 50 },
    );
    const first = await page.evaluate((sel) => {
      const p = document.querySelector(sel).rayhitProbe;
      return { ms: p.firstImageMs(), size: p.size(), path: p.path() };
    }, PREVIEW);
    rows.push([
      'time to first image (page load → first preview frame)',
      `${first.size.width}×${first.size.height}`,
      `${first.ms.toFixed(0)} ms`,
      first.path,
    ]);

    for (const [w, h] of [
      [512, 512],
      [1280, 720],
    ]) {
      await sizePreview(page, w, h);
      // One warm-up frame compiles nothing new but settles the driver's caches.
      await page.evaluate(
        (sel) => document.querySelector(sel).rayhitProbe.renderGpuFrames(2),
        PREVIEW,
      );
      const ms = await page.evaluate(
        ({ sel, n }) => document.querySelector(sel).rayhitProbe.renderGpuFrames(n),
        { sel: PREVIEW, n: FRAMES },
      );
      const perFrame = ms / FRAMES;
      rows.push([
        `GPU preview (SwiftShader), ${FRAMES} frames`,
        `${w}×${h}`,
        `${(1000 / perFrame).toFixed(1)} fps (${perFrame.toFixed(1)} ms/frame)`,
        'gpu',
      ]);
    }

    await sizePreview(page, 640, 360);
    for (const workers of [1, 2]) {
      const runs = [];
      const coarse = [];
      // Run 0 starts the workers (fetch, parse, cold JIT); the median is of the warm runs.
      for (let i = 0; i <= CPU_RUNS; i++) {
        const r = await page.evaluate(
          async ({ sel, workers }) => {
            const res = await document.querySelector(sel).rayhitProbe.renderCpu(workers);
            return { ms: res.ms, coarseMs: res.coarseMs };
          },
          { sel: PREVIEW, workers },
        );
        runs.push(r.ms);
        coarse.push(r.coarseMs);
      }
      rows.push([
        `CPU fallback, ${workers} worker${workers === 1 ? '' : 's'}, median of ${CPU_RUNS} warm runs`,
        '640×360',
        `${median(runs.slice(1)).toFixed(0)} ms full frame (coarse pass ${median(coarse.slice(1)).toFixed(0)} ms; ` +
          `first run with worker start ${runs[0].toFixed(0)} ms)`,
        'cpu',
      ]);
    }
    await context.close();
  } finally {
    await browser.close();
    server.stop();
  }

  const head = ['what', 'size', 'result', 'path'];
  const widths = head.map((h, i) => Math.max(h.length, ...rows.map((r) => r[i].length)));
  const line = (r) => `| ${r.map((c, i) => c.padEnd(widths[i])).join(' | ')} |`;
  const load = loadavg()
    .map((x) => x.toFixed(1))
    .join(' ');
  console.log(
    `\nPreview benchmark — Chromium ${browserVersion ?? ''} (SwiftShader), ${cpus().length} × ` +
      `${cpus()[0]?.model ?? 'CPU'}, Node ${process.version}, load average ${load}` +
      ` (load at start ${loadAtStart}: other work on the machine slows every row)\n`,
  );
  console.log(line(head));
  console.log(`| ${widths.map((w) => '-'.repeat(w)).join(' | ')} |`);
  for (const r of rows) console.log(line(r));
  console.log('\nGoals: ≥ 30 fps at 512×512 on SwiftShader; CPU fallback ≤ 100 ms at 640×360.');
}

const loadAtStart = loadavg()[0].toFixed(1);
let browserVersion = null;
try {
  const b = await chromium.launch({ executablePath: CHROMIUM, args: ARGS });
  browserVersion = b.version();
  await b.close();
} catch {
  browserVersion = null;
}
await main();
