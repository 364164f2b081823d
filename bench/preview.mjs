// npm run bench:preview — the ray-traced preview's speed in headless Chromium (WebGL2 on
// SwiftShader, a CPU rasteriser: a real GPU is orders of magnitude faster), on the built page:
//  - frames per second at 512×512 and 1280×720: each frame is drawn and waited for (a 1-pixel
//    readback after every draw), so the number is work done, not frames queued; the median of
//    several batches, and the browser's CPU time per frame (all its processes, from /proc),
//    which other work on a shared machine changes far less than the wall clock;
//  - time to first image: from navigation start to the preview's first finished frame (a GPU
//    fence), scrolling to it at the load event, and how much of it is the preview's own draw;
//  - that the preview renders on demand: no frame drawn while nothing changes;
//  - the CPU fallback's full-frame time at 640×360 with 1 and 2 Web Workers (coarse pass
//    included), the median of several runs.
// Needs `npm run build -w site` first. Prints a table.
import { execFileSync, spawn } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import { cpus, loadavg } from 'node:os';
import { fileURLToPath } from 'node:url';
import { CHROMIUM_PATH as CHROMIUM, launchChromium } from '../scripts/chromium.mjs';

const root = fileURLToPath(new URL('..', import.meta.url));
const dist = `${root}site/${process.env.RAYHIT_DIST ?? 'dist'}/index.html`;
const serveScript = `${root}site/serve.mjs`;
// A switch Chromium ignores, so that this run's browser processes can be found in /proc.
const MARKER = `--rayhit-bench-preview=${process.pid}`;
const ARGS = [MARKER];
const FRAMES = Number(process.env.PREVIEW_BENCH_FRAMES ?? 10);
const BATCHES = Number(process.env.PREVIEW_BENCH_BATCHES ?? 5);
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

/** CPU seconds (user + system) of this run's browser and all its descendants, or null. */
function browserCpuSeconds() {
  try {
    const roots = execFileSync('pgrep', ['-f', '--', MARKER]).toString().trim().split(/\s+/);
    const rows = execFileSync('ps', ['-eo', 'pid=,ppid='])
      .toString()
      .trim()
      .split('\n')
      .map((l) => l.trim().split(/\s+/));
    const pids = new Set(roots);
    for (let grew = true; grew;) {
      grew = false;
      for (const [pid, ppid] of rows) {
        if (pids.has(ppid) && !pids.has(pid)) {
          pids.add(pid);
          grew = true;
        }
      }
    }
    let ticks = 0;
    for (const pid of pids) {
      try {
        // Fields after "pid (comm) ": state is 0, utime 11, stime 12 (in clock ticks).
        const f = readFileSync(`/proc/${pid}/stat`, 'utf8').split(') ')[1].split(' ');
        ticks += Number(f[11]) + Number(f[12]);
      } catch {
        // The process ended between ps and the read: its time is gone with it.
      }
    }
    const hz = Number(execFileSync('getconf', ['CLK_TCK']).toString().trim()) || 100;
    return ticks / hz;
  } catch {
    return null;
  }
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
  const browser = await launchChromium(ARGS);
  const rows = [];
  try {
    // DPR 1, so CSS pixels are image pixels (the cap and budget do not interfere).
    const context = await browser.newContext({
      viewport: { width: 1400, height: 900 },
      deviceScaleFactor: 1,
    });
    const page = await context.newPage();
    await page.goto(server.url, { waitUntil: 'load' });
    // The page lays out (and may load) a section only near the viewport, and the preview draws
    // only when it has a size: scroll to it as soon as the page has loaded, as a reader
    // following a link to it would, and time its first finished image from navigation.
    const scrolledAt = await page.evaluate(() => {
      document.querySelector('#pixels').scrollIntoView({ block: 'start' });
      return performance.now();
    });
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
      // A build from before the fence timing has no firstSubmitMs (its firstImageMs is the submit).
      const submit = typeof p.firstSubmitMs === 'function' ? p.firstSubmitMs() : null;
      const compile = typeof p.compileMs === 'function' ? p.compileMs() : null;
      return { ms: p.firstImageMs(), submit, compile, size: p.size(), path: p.path() };
    }, PREVIEW);
    const own =
      first.submit === null
        ? 'draw not timed apart by this build'
        : `its draw submitted at ${first.submit.toFixed(0)} ms, finished ` +
          `${(first.ms - first.submit).toFixed(0)} ms later; ` +
          `${first.compile.toFixed(0)} ms waiting for its shaders to compile`;
    rows.push([
      'time to first image (navigation → first frame finished, GPU fence)',
      `${first.size.width}×${first.size.height}`,
      `${first.ms.toFixed(0)} ms (load event, then scrolled to it, at ${scrolledAt.toFixed(0)} ms; ${own})`,
      first.path,
    ]);

    // On demand: nothing changes, so nothing may be drawn.
    const idle = await page.evaluate(async (sel) => {
      const p = document.querySelector(sel).rayhitProbe;
      const before = p.renders();
      await new Promise((r) => setTimeout(r, 2000));
      return p.renders() - before;
    }, PREVIEW);
    rows.push([
      'frames drawn in 2 s with nothing changing',
      `${first.size.width}×${first.size.height}`,
      `${idle}${idle === 0 ? ' (renders on demand)' : ' (NOT on demand)'}`,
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
      const wall = [];
      const cpu = [];
      for (let i = 0; i < BATCHES; i++) {
        const c0 = browserCpuSeconds();
        const ms = await page.evaluate(
          ({ sel, n }) => document.querySelector(sel).rayhitProbe.renderGpuFrames(n),
          { sel: PREVIEW, n: FRAMES },
        );
        const c1 = browserCpuSeconds();
        wall.push(ms / FRAMES);
        if (c0 !== null && c1 !== null) cpu.push(((c1 - c0) * 1000) / FRAMES);
      }
      const perFrame = median(wall);
      const cpuNote = cpu.length ? `, ${median(cpu).toFixed(0)} CPU-ms/frame` : '';
      rows.push([
        `GPU preview (SwiftShader), median of ${BATCHES} × ${FRAMES} frames`,
        `${w}×${h}`,
        `${(1000 / perFrame).toFixed(1)} fps (${perFrame.toFixed(1)} ms/frame, best ` +
          `${Math.min(...wall).toFixed(1)}${cpuNote})`,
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
  const b = await launchChromium(ARGS);
  browserVersion = b.version();
  await b.close();
} catch {
  browserVersion = null;
}
await main();
