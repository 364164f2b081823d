// Screenshots of the built page in headless Chromium, and every console error / CSP violation.
// Usage: node site/scripts/screenshot.mjs [outDir] [hash] [--readme]   (serves site/dist itself)
//   --readme also copies the README's two pictures into docs/: the top of the page at 1440×900
//   (docs/screenshot-desktop.png) and the ray–sphere section on a phone (docs/screenshot-phone.png).
import { launchChromium } from '../../scripts/chromium.mjs';
import { spawn } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { copyFileSync, mkdirSync } from 'node:fs';

const readme = process.argv.includes('--readme');
const args = process.argv.slice(2).filter((a) => a !== '--readme');
const outDir = args[0] ?? '/tmp/rayhit-shots';
const hash = args[1] ?? '';
mkdirSync(outDir, { recursive: true });
const port = 4400 + Math.floor(Math.random() * 500);
const server = spawn(process.execPath, [fileURLToPath(new URL('../serve.mjs', import.meta.url))], {
  env: { ...process.env, PORT: String(port) },
  stdio: ['ignore', 'pipe', 'inherit'],
});
await new Promise((resolve) => server.stdout.once('data', resolve));

const browser = await launchChromium();
const problems = [];
try {
  for (const [name, width, height] of [
    ['phone', 390, 844],
    ['wide', 1440, 900],
  ]) {
    const context = await browser.newContext({
      viewport: { width, height },
      deviceScaleFactor: 1,
      hasTouch: name === 'phone',
    });
    const page = await context.newPage();
    page.on('console', (m) => {
      if (m.type() === 'error') problems.push(`${name} console.${m.type()}: ${m.text()}`);
    });
    page.on('pageerror', (e) => problems.push(`${name} pageerror: ${e.message}`));
    page.on('request', (r) => {
      if (
        !r.url().startsWith(`http://127.0.0.1:${port}/`) &&
        !r.url().startsWith('data:') &&
        !r.url().startsWith('blob:')
      )
        problems.push(`${name} foreign request: ${r.url()}`);
    });
    await page.addInitScript(() => {
      document.addEventListener('securitypolicyviolation', (e) =>
        console.error(`CSP violation: ${e.violatedDirective} ${e.blockedURI}`),
      );
    });
    await page.goto(`http://127.0.0.1:${port}/${hash}`, { waitUntil: 'networkidle' });
    await page.waitForTimeout(1500);
    await page.screenshot({ path: `${outDir}/${name}-top.png` });
    const sections = await page.$$eval('main > section[id]', (els) => els.map((e) => e.id));
    for (const id of sections) {
      await page.locator(`#${id}`).scrollIntoViewIfNeeded();
      await page.evaluate(
        (i) => document.getElementById(i)?.scrollIntoView({ block: 'start' }),
        id,
      );
      await page.waitForTimeout(600);
      await page.screenshot({ path: `${outDir}/${name}-${id}.png` });
    }
    const overflow = await page.evaluate(
      () => document.documentElement.scrollWidth - window.innerWidth,
    );
    if (overflow > 0) problems.push(`${name}: page is ${overflow}px wider than the viewport`);
    await context.close();
  }
} finally {
  await browser.close();
  server.kill();
}
console.log(
  problems.length ? problems.join('\n') : 'no console errors, CSP violations or foreign requests',
);
console.log(`screenshots in ${outDir}`);
if (readme) {
  const docs = fileURLToPath(new URL('../../docs/', import.meta.url));
  copyFileSync(`${outDir}/wide-top.png`, `${docs}screenshot-desktop.png`);
  copyFileSync(`${outDir}/phone-sphere.png`, `${docs}screenshot-phone.png`);
  console.log(`README pictures: ${docs}screenshot-desktop.png, ${docs}screenshot-phone.png`);
}
