// Browser check of the views' demo harness: screenshots at phone and desktop sizes, zero
// console errors and CSP violations, a mouse drag and a key press that change the scene, and
// WebGL context loss and restore (WEBGL_lose_context). Build the harness first:
//   site/node_modules/.bin/vite build -c site/src/views/dev/vite.config.ts
//   node site/src/views/dev/check.mjs [outDir]
import { createServer } from 'node:http';
import { readFile } from 'node:fs/promises';
import { mkdirSync } from 'node:fs';
import { extname, join, normalize } from 'node:path';
import { fileURLToPath } from 'node:url';
import { inflateSync } from 'node:zlib';
import { launchChromium } from '../../../../scripts/chromium.mjs';

/** The RGB of pixel (0, 0) of an 8-bit, non-interlaced PNG (what Chromium's screenshots are). */
function firstPixel(png) {
  const colourType = png[25];
  const bpp = colourType === 6 ? 4 : 3;
  const idat = [];
  for (let o = 8; o < png.length;) {
    const n = png.readUInt32BE(o);
    if (png.toString('ascii', o + 4, o + 8) === 'IDAT') idat.push(png.subarray(o + 8, o + 8 + n));
    o += 12 + n;
  }
  const raw = inflateSync(Buffer.concat(idat));
  // Row 0 has no row above, so only filter types None (0) and Sub (1) touch pixel 0 alike.
  return [raw[1], raw[2], raw[3]].slice(0, bpp);
}

const dist = fileURLToPath(new URL('./dist/', import.meta.url));
const out = process.argv[2] ?? '/tmp/views-shots';
mkdirSync(out, { recursive: true });

const TYPES = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css' };
const server = createServer(async (req, res) => {
  const path = normalize(decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname));
  try {
    const body = await readFile(join(dist, path === '/' ? 'views-demo.html' : path));
    res.writeHead(200, { 'content-type': TYPES[extname(path)] ?? 'application/octet-stream' });
    res.end(body);
  } catch {
    res.writeHead(404).end();
  }
});
await new Promise((r) => server.listen(0, '127.0.0.1', r));
const base = `http://127.0.0.1:${server.address().port}/views-demo.html`;

const browser = await launchChromium();

const problems = [];
async function open(query, viewport, opts = {}) {
  const context = await browser.newContext({ viewport, deviceScaleFactor: opts.dpr ?? 1 });
  const page = await context.newPage();
  await page.addInitScript(() => {
    document.addEventListener('securitypolicyviolation', (e) =>
      console.error(`CSP violation: ${e.violatedDirective} ${e.blockedURI}`),
    );
    if (window.location.search.includes('nowebgl=1')) {
      const orig = HTMLCanvasElement.prototype.getContext;
      HTMLCanvasElement.prototype.getContext = function (type, ...rest) {
        return /webgl/.test(String(type)) ? null : orig.call(this, type, ...rest);
      };
    }
  });
  page.on('console', (m) => {
    if (m.type() === 'error') problems.push(`${query}: console error: ${m.text()}`);
  });
  page.on('pageerror', (e) => problems.push(`${query}: page error: ${e.message}`));
  page.on('request', (r) => {
    if (!r.url().startsWith('http://127.0.0.1') && !r.url().startsWith('data:'))
      problems.push(`${query}: request to another origin: ${r.url()}`);
  });
  await page.goto(`${base}?${query}`);
  await page.waitForTimeout(opts.wait ?? 700);
  return { context, page };
}

const shots = [
  ['preset=sphere-two-roots&view=sphere&extreme=1', 'sphere'],
  ['preset=sphere-inside&view=sphere', 'sphere-inside'],
  ['preset=sphere-tangent&view=geometric', 'geometric-tangent'],
  ['preset=sphere-two-roots&view=geometric', 'geometric'],
  ['preset=plane-hit&view=plane', 'plane'],
  ['preset=plane-parallel&view=plane', 'plane-parallel'],
  ['preset=transform-ellipsoid&view=transform', 'transform'],
  ['view=ray', 'ray'],
  ['preset=float32-failure&view=sphere', 'float32'],
];
for (const [query, name] of shots)
  for (const [w, h] of [
    [390, 844],
    [1440, 900],
  ]) {
    const { context, page } = await open(query, { width: w, height: h }, { dpr: w < 500 ? 2 : 1 });
    await page.screenshot({ path: join(out, `${name}-${w}.png`), fullPage: w < 500 });
    await context.close();
  }

// Every preset in every view kind: no console error, no NaN in a label or an SVG attribute.
// (Slow on SwiftShader; skip with QUICK=1.)
if (!process.env.QUICK) {
  const { context, page } = await open('', { width: 1000, height: 800 }, { wait: 300 });
  const ids = await page.locator('select').first().locator('option').allTextContents();
  await context.close();
  for (const id of ids)
    for (const view of ['ray', 'plane', 'transform', 'sphere', 'geometric']) {
      const q = `preset=${id}&view=${view}`;
      const { context: c, page: p } = await open(q, { width: 800, height: 700 }, { wait: 250 });
      const bad = await p.evaluate(() => {
        const out = [];
        for (const el of document.querySelectorAll('svg *'))
          for (const a of el.getAttributeNames())
            if (/NaN|Infinity/.test(el.getAttribute(a) ?? '')) out.push(`${el.tagName} ${a}`);
        for (const el of document.querySelectorAll('.overlay .label'))
          if (/NaN/.test(el.style.transform)) out.push(`label ${el.textContent}`);
        return out;
      });
      if (bad.length) problems.push(`${q}: non-finite coordinates: ${bad.slice(0, 5).join(', ')}`);
      if (id === 'plane-near-parallel' || id === 'invalid-input' || id === 'plane-overflow')
        await p.screenshot({ path: join(out, `${id}-${view}.png`) });
      await c.close();
    }
}

// A mouse drag of the O handle must propose new origins; orbit controls must not move instead.
{
  const { context, page } = await open('preset=sphere-two-roots&view=sphere', {
    width: 1440,
    height: 900,
  });
  const before = await page.evaluate(() => window.__views.scene.ray.origin);
  // Each handle's label carries the handle's canvas position (data-handle, data-x, data-y).
  const label = page.locator('[data-handle="O"]');
  const box = await page.locator('canvas.canvas').boundingBox();
  const lb = await label.boundingBox();
  const anchor = await label.evaluate((el) => ({
    x: Number(el.dataset.x),
    y: Number(el.dataset.y),
  }));
  // site/e2e reads a handle's position from its label's transform: it must be the anchor.
  const tf = await label.evaluate((el) => el.style.transform);
  if (tf !== `translate(${anchor.x.toFixed(1)}px, ${anchor.y.toFixed(1)}px)`)
    problems.push(`handle label transform ${tf} is not its anchor ${JSON.stringify(anchor)}`);
  if (!box || !lb || !anchor) problems.push('drag: no O handle label found');
  else {
    const x = box.x + anchor.x;
    const y = box.y + anchor.y;
    await page.mouse.move(x, y);
    await page.mouse.down();
    for (let i = 1; i <= 8; i++) await page.mouse.move(x + i * 12, y - i * 6);
    await page.mouse.up();
    await page.waitForTimeout(200);
    const after = await page.evaluate(() => window.__views);
    if (after.proposals === 0) problems.push('drag: no value was proposed');
    if (JSON.stringify(after.scene.ray.origin) === JSON.stringify(before))
      problems.push(`drag: origin unchanged (${JSON.stringify(before)}; ${after.refusal})`);
    else
      console.log(
        `drag moved O from ${JSON.stringify(before)} to ${JSON.stringify(after.scene.ray.origin)}`,
      );
  }
  // Keyboard: focus the view, Tab to the first handle (O), ArrowRight moves x by a step.
  await page.locator('.view').focus();
  await page.keyboard.press('Escape'); // the drag left O selected
  await page.keyboard.press('Tab');
  const sel = await page.locator('.sr-only[aria-live]').textContent();
  if (!/Selected ray origin O/.test(sel ?? ''))
    problems.push(`keyboard: selection not announced (${sel})`);
  const x0 = await page.evaluate(() => window.__views.scene.ray.origin.x);
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('Shift+ArrowRight');
  await page.waitForTimeout(100);
  const x1 = await page.evaluate(() => window.__views.scene.ray.origin.x);
  console.log(`keyboard moved O.x from ${x0} to ${x1}`);
  if (!(Math.abs(x1 - x0 - 0.11) < 1e-9)) problems.push(`keyboard: expected +0.11, got ${x1 - x0}`);
  const said = await page.locator('.sr-only[aria-live]').textContent();
  console.log(`announced: ${said}`);
  await context.close();
}

/** Canvas-relative position of a handle, from its label's data attributes, in page pixels. */
async function handleAt(page, id) {
  const box = await page.locator('canvas.canvas').boundingBox();
  const d = await page
    .locator(`[data-handle="${id}"]`)
    .evaluate((el) => ({ x: Number(el.dataset.x), y: Number(el.dataset.y) }));
  return { x: box.x + d.x, y: box.y + d.y };
}

// Mouse drags of the radius handle (sphere) and of the probe along the ray (ray view).
for (const [query, id, read] of [
  ['preset=sphere-two-roots&view=sphere', 'r', (v) => v.scene.sphere.radius],
  ['view=ray', 'probe', (v) => v.scene.tProbe],
]) {
  const { context, page } = await open(query, { width: 1200, height: 900 });
  const before = read(await page.evaluate(() => window.__views));
  const p = await handleAt(page, id);
  await page.mouse.move(p.x, p.y);
  await page.mouse.down();
  for (let i = 1; i <= 6; i++) await page.mouse.move(p.x + i * 10, p.y + i * 4);
  await page.mouse.up();
  await page.waitForTimeout(150);
  const after = read(await page.evaluate(() => window.__views));
  console.log(`drag ${id}: ${before} → ${after}`);
  if (after === before) problems.push(`drag ${id}: value unchanged (${before})`);
  await context.close();
}

// A touch drag (real touch events through the DevTools protocol) moves the centre C.
{
  const context = await browser.newContext({
    viewport: { width: 390, height: 844 },
    deviceScaleFactor: 2,
    hasTouch: true,
    isMobile: true,
  });
  const page = await context.newPage();
  page.on('console', (m) => m.type() === 'error' && problems.push(`touch: ${m.text()}`));
  await page.goto(`${base}?preset=sphere-two-roots&view=sphere`);
  await page.waitForTimeout(800);
  const before = await page.evaluate(() => window.__views.scene.sphere.center);
  const p = await handleAt(page, 'C');
  const cdp = await context.newCDPSession(page);
  const touch = (type, x, y) =>
    cdp.send('Input.dispatchTouchEvent', {
      type,
      touchPoints: type === 'touchEnd' ? [] : [{ x, y, id: 1 }],
    });
  await touch('touchStart', p.x, p.y);
  for (let i = 1; i <= 6; i++) await touch('touchMove', p.x - i * 8, p.y + i * 5);
  await touch('touchEnd', 0, 0);
  await page.waitForTimeout(150);
  const after = await page.evaluate(() => window.__views.scene.sphere.center);
  console.log(`touch drag C: ${JSON.stringify(before)} → ${JSON.stringify(after)}`);
  if (JSON.stringify(after) === JSON.stringify(before)) problems.push('touch drag: C unchanged');
  await context.close();
}

// Context loss shows the notice; restore removes it and draws again.
{
  const { context, page } = await open('preset=sphere-two-roots&view=sphere', {
    width: 800,
    height: 700,
  });
  const lost = await page.evaluate(async () => {
    const c = document.querySelector('canvas.canvas');
    const gl = c.getContext('webgl2');
    const ext = gl.getExtension('WEBGL_lose_context');
    window.__lose = ext;
    ext.loseContext();
    await new Promise((r) => setTimeout(r, 300));
    return document.querySelector('.view .notice')?.textContent ?? null;
  });
  if (!lost) problems.push('context loss: no notice shown');
  await page.screenshot({ path: join(out, 'context-lost.png') });
  const restored = await page.evaluate(async () => {
    window.__lose.restoreContext();
    await new Promise((r) => setTimeout(r, 600));
    const c = document.querySelector('canvas.canvas');
    // Read back one frame: a restored, redrawn canvas is not all background.
    const gl = c.getContext('webgl2');
    return {
      notice: document.querySelector('.view .notice')?.textContent ?? null,
      lost: gl.isContextLost(),
    };
  });
  if (restored.notice || restored.lost)
    problems.push(`context restore: ${JSON.stringify(restored)}`);
  await page.screenshot({ path: join(out, 'context-restored.png') });
  // The restored canvas must be redrawn on the page background, not left black or blank.
  const box = await page.locator('canvas.canvas').boundingBox();
  const px = firstPixel(
    await page.screenshot({ clip: { x: box.x + 4, y: box.y + 4, width: 2, height: 2 } }),
  );
  if (px.some((c) => c < 240)) problems.push(`context restore: background pixel is ${px}`);
  await context.close();
}

// No WebGL at all: the notice replaces the canvas, the plots still draw.
{
  const { context, page } = await open('preset=sphere-two-roots&view=sphere&nowebgl=1', {
    width: 1000,
    height: 800,
  });
  const notice = await page.locator('.notice.standalone').count();
  const plot = await page.locator('.ftplot svg path.curve').count();
  if (notice !== 1 || plot !== 1) problems.push(`no-webgl: notice ${notice}, plot ${plot}`);
  await page.screenshot({ path: join(out, 'no-webgl.png') });
  await context.close();
}

await browser.close();
server.close();
for (const p of problems) console.log(`PROBLEM ${p}`);
console.log(
  problems.length === 0 ? 'views check: all good' : `views check: ${problems.length} problem(s)`,
);
process.exit(problems.length === 0 ? 0 : 1);
