// The browser tests' harness: serves the built page with site/serve.mjs on a free port of
// 127.0.0.1, drives Debian's Chromium through playwright-core, and records everything a page
// must never do (console errors, uncaught errors, requests to other origins, CSP violations).
// It builds nothing: `npm run build -w site` comes first (see global-setup.ts).
import { spawn } from 'node:child_process';
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import type { Browser, BrowserContext, Page } from 'playwright-core';
import { afterAll, beforeAll } from 'vitest';
import { CHROMIUM_PATH, launchChromium } from '../../scripts/chromium.mjs';

export const SITE_DIR = fileURLToPath(new URL('..', import.meta.url));
/** The built page; RAYHIT_DIST (relative to site/) names another build directory, as in vite.config.ts. */
export const DIST_INDEX = fileURLToPath(
  new URL(`../${process.env.RAYHIT_DIST ?? 'dist'}/index.html`, import.meta.url),
);
const SERVE = fileURLToPath(new URL('../serve.mjs', import.meta.url));

/** Throws a message saying what to run when the built page is missing. */
export function assertBuilt(): void {
  if (!existsSync(DIST_INDEX)) {
    throw new Error(
      `The browser tests need the built page, but ${DIST_INDEX} is missing. ` +
        'Run `npm run build -w site` (or `npm run build`) first.',
    );
  }
  if (!existsSync(CHROMIUM_PATH)) {
    throw new Error(
      `The browser tests need Chromium at ${CHROMIUM_PATH} (apt-get install chromium, ` +
        'or set CHROMIUM_PATH).',
    );
  }
}

export interface Server {
  /** e.g. http://127.0.0.1:40123 (no trailing slash). */
  readonly origin: string;
  /** The page: origin + '/'. */
  readonly url: string;
  close(): Promise<void>;
}

/** Starts `node site/serve.mjs` with PORT=0 (the OS picks a free port) and waits for its URL. */
export async function startServer(): Promise<Server> {
  assertBuilt();
  const child = spawn(process.execPath, [SERVE], {
    env: { ...process.env, PORT: '0' },
    stdio: ['ignore', 'pipe', 'pipe'],
  });
  let out = '';
  let err = '';
  child.stderr.on('data', (b: Buffer) => (err += b.toString()));
  const origin = await new Promise<string>((resolve, reject) => {
    const timer = setTimeout(() => {
      child.kill();
      reject(new Error(`serve.mjs printed no URL within 20 s. stdout: ${out} stderr: ${err}`));
    }, 20_000);
    child.stdout.on('data', (b: Buffer) => {
      out += b.toString();
      const m = /http:\/\/127\.0\.0\.1:(\d+)\//.exec(out);
      if (m) {
        clearTimeout(timer);
        resolve(`http://127.0.0.1:${m[1]}`);
      }
    });
    child.once('exit', (code) => {
      clearTimeout(timer);
      reject(new Error(`serve.mjs exited with ${code} before serving. stderr: ${err}`));
    });
  });
  return {
    origin,
    url: `${origin}/`,
    close: () =>
      new Promise<void>((resolve) => {
        if (child.exitCode !== null) return resolve();
        child.once('exit', () => resolve());
        child.kill();
      }),
  };
}

export async function launchBrowser(extraArgs: readonly string[] = []): Promise<Browser> {
  assertBuilt();
  return launchChromium(extraArgs);
}

/** What one test file shares: the built page served, and Chromium running. */
export interface Session {
  readonly server: Server;
  readonly browser: Browser;
  /** openPage on this session's browser and server. */
  open(opts?: OpenOptions): Promise<Opened>;
}

/**
 * Starts the server and the browser before the calling file's first test and closes both after
 * its last (vitest beforeAll / afterAll). Call it once, at the top of a test file.
 */
export function useSession(extraArgs: readonly string[] = []): Session {
  let server: Server | undefined;
  let browser: Browser | undefined;
  beforeAll(async () => {
    server = await startServer();
    browser = await launchBrowser(extraArgs);
  });
  afterAll(async () => {
    await browser?.close();
    await server?.close();
  });
  const session: Session = {
    get server() {
      return server ?? notStarted('server');
    },
    get browser() {
      return browser ?? notStarted('browser');
    },
    open: (opts) => openPage(session.browser, session.server, opts),
  };
  return session;
}

function notStarted(what: string): never {
  throw new Error(`the session's ${what} starts in beforeAll: use it inside a hook or a test`);
}

/** Everything the page did that it must not do; every list should stay empty. */
export interface Problems {
  readonly consoleErrors: string[];
  readonly pageErrors: string[];
  readonly foreignRequests: string[];
  readonly cspViolations: string[];
  readonly dialogs: string[];
}

export interface Opened {
  readonly context: BrowserContext;
  readonly page: Page;
  readonly problems: Problems;
  close(): Promise<void>;
}

export interface OpenOptions {
  /** The URL hash, with or without '#'. */
  readonly hash?: string;
  /** Extra query string (e.g. to force a real navigation); the server ignores it. */
  readonly query?: string;
  readonly viewport?: { width: number; height: number };
  /** false: canvas.getContext('webgl' | 'webgl2' | 'experimental-webgl') returns null. */
  readonly webgl?: boolean;
  /** Wait for the page to be drawn (default true). */
  readonly ready?: boolean;
  readonly hasTouch?: boolean;
  /** Mobile viewport rules (the meta viewport, touch-first defaults), as on a phone. */
  readonly isMobile?: boolean;
}

// Runs before any page script, in every frame: CSP violations go to a window array (for
// `cspViolations(page)`) and to the binding, so they are kept across navigations.
const CSP_RECORDER = `(() => {
  const list = [];
  Object.defineProperty(window, '__rayhitCsp', { value: list });
  document.addEventListener('securitypolicyviolation', (e) => {
    const text = e.violatedDirective + ' blocked ' + (e.blockedURI || '(inline)') +
      ' at ' + (e.sourceFile || '?') + ':' + e.lineNumber;
    list.push(text);
    if (typeof window.__rayhitReportCsp === 'function') window.__rayhitReportCsp(text);
  });
})();`;

// A browser without WebGL, as far as the page can tell (the launch flag --disable-webgl does
// the same for the whole browser; this one works per context).
const NO_WEBGL = `(() => {
  const kinds = new Set(['webgl', 'webgl2', 'experimental-webgl']);
  for (const C of [globalThis.HTMLCanvasElement, globalThis.OffscreenCanvas]) {
    if (!C) continue;
    const original = C.prototype.getContext;
    Object.defineProperty(C.prototype, 'getContext', {
      configurable: true,
      writable: true,
      value: function (kind, ...rest) {
        return kinds.has(String(kind)) ? null : original.call(this, kind, ...rest);
      },
    });
  }
  if (globalThis.WebGLRenderingContext) delete globalThis.WebGLRenderingContext;
  if (globalThis.WebGL2RenderingContext) delete globalThis.WebGL2RenderingContext;
})();`;

/** Opens the page in a fresh context (as @axe-core/playwright requires) and records problems. */
export async function openPage(
  browser: Browser,
  server: Server,
  opts: OpenOptions = {},
): Promise<Opened> {
  const context = await browser.newContext({
    viewport: opts.viewport ?? { width: 1280, height: 900 },
    deviceScaleFactor: 1,
    hasTouch: opts.hasTouch ?? false,
    isMobile: opts.isMobile ?? false,
  });
  const problems: Problems = {
    consoleErrors: [],
    pageErrors: [],
    foreignRequests: [],
    cspViolations: [],
    dialogs: [],
  };
  await context.exposeBinding('__rayhitReportCsp', (_source, text: unknown) => {
    problems.cspViolations.push(String(text));
  });
  await context.addInitScript(CSP_RECORDER);
  if (opts.webgl === false) await context.addInitScript(NO_WEBGL);
  context.on('request', (r) => {
    const u = new URL(r.url());
    if (u.protocol === 'data:' || u.protocol === 'blob:') return;
    if (u.origin !== server.origin) problems.foreignRequests.push(`${r.method()} ${r.url()}`);
  });
  const page = await context.newPage();
  // Fail fast with a clear locator message rather than at the test's long timeout.
  page.setDefaultTimeout(20_000);
  page.on('console', (m) => {
    if (m.type() !== 'error') return;
    const text = m.text();
    // Chromium reports a CSP refusal on the console too; count it as a CSP violation as well.
    if (/Content Security Policy/i.test(text)) problems.cspViolations.push(`console: ${text}`);
    problems.consoleErrors.push(text);
  });
  page.on('pageerror', (e) => problems.pageErrors.push(e.stack ?? e.message));
  page.on('dialog', (d) => {
    problems.dialogs.push(`${d.type()}: ${d.message()}`);
    void d.dismiss();
  });
  const hash = opts.hash ? (opts.hash.startsWith('#') ? opts.hash : `#${opts.hash}`) : '';
  const query = opts.query ? `?${opts.query}` : '';
  await page.goto(`${server.url}${query}${hash}`, { waitUntil: 'load' });
  if (opts.ready !== false) await waitForReady(page, { webgl: opts.webgl !== false });
  return { context, page, problems, close: () => context.close() };
}

// What the page still lacks before it counts as up ('' when ready), so a timeout says what
// never came. A string, so no bundler helper ends up inside the page's copy of it.
const MISSING = `(webgl) => {
  const out = [];
  for (const id of ['ray', 'plane', 'transform', 'sphere', 'geometric']) {
    if (!document.querySelector('#' + id + ' .steps .katex')) out.push('#' + id + ' has no typeset derivation');
  }
  if (document.querySelectorAll('#precision tbody tr').length === 0) out.push('the precision table is empty');
  const first = document.querySelector('#ray .view3d');
  const box = first ? first.getBoundingClientRect() : null;
  // Only a view on screen is drawn (a link to a later section opens scrolled past it).
  if (first && box.top < innerHeight && box.bottom > 0) {
    const view = first.querySelector('.scene3d');
    if (!view || !view.querySelector(webgl ? '.overlay .label-handle' : '.notice'))
      out.push('the first 3D view has not drawn');
  }
  return out.join('; ');
}`;

/**
 * Waits until the page is up: every derivation typeset, the precision table filled, and (with
 * WebGL) the first 3D view drawn. Later views load when scrolled near (see page.ts showView).
 */
export async function waitForReady(page: Page, opts: { webgl?: boolean } = {}): Promise<void> {
  // Polled from here: waitForFunction would compile the string in the page, which the CSP forbids.
  const expr = `(${MISSING})(${opts.webgl !== false})`;
  const deadline = Date.now() + 60_000;
  let what: unknown = 'not checked';
  while (Date.now() < deadline) {
    // A page whose main thread is stuck never answers: race each look against the clock.
    what = await Promise.race([
      page.evaluate(expr).catch((e: unknown) => `the page did not answer (${String(e)})`),
      new Promise((resolve) =>
        setTimeout(() => resolve('the page did not answer in 15 s'), 15_000),
      ),
    ]);
    if (what === '') return;
    await new Promise((resolve) => setTimeout(resolve, 200));
  }
  throw new Error(`the page at ${page.url()} never got ready in 60 s: ${String(what)}`);
}

/** TeX lines KaTeX refused (the page then shows their source as plain text). */
export async function texErrors(page: Page): Promise<string[]> {
  return page.$$eval('.tex-error', (els) =>
    els.map((e) => `#${e.closest('section')?.id}: ${(e.textContent ?? '').slice(0, 300)}`),
  );
}

/** The CSP violations this document recorded (also in problems.cspViolations). */
export async function cspViolations(page: Page): Promise<string[]> {
  return page.evaluate(() => [
    ...((window as unknown as { __rayhitCsp?: string[] }).__rayhitCsp ?? []),
  ]);
}

/** Waits two animation frames, so effects ran and every view drew what changed. */
export async function settle(page: Page): Promise<void> {
  await page.evaluate(
    () =>
      new Promise<void>((resolve) =>
        requestAnimationFrame(() => requestAnimationFrame(() => resolve())),
      ),
  );
}

/** A readable dump of the problems, for assertion messages. */
export function describe(problems: Problems): string {
  return JSON.stringify(problems, null, 2);
}

/** All problem lists together, for `expect(allProblems(p)).toEqual([])`. */
export function allProblems(p: Problems): string[] {
  return [
    ...p.consoleErrors.map((s) => `console error: ${s}`),
    ...p.pageErrors.map((s) => `page error: ${s}`),
    ...p.foreignRequests.map((s) => `foreign request: ${s}`),
    ...p.cspViolations.map((s) => `CSP: ${s}`),
    ...p.dialogs.map((s) => `dialog: ${s}`),
  ];
}
