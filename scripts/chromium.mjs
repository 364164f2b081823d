// How every browser run in this repository starts Chromium: the browser tests (site/e2e), the
// GLSL vector tests, the screenshots and the page and preview benchmarks. One list, so that a
// flag added for one of them (or a Chromium that needs a new one) reaches all.
import { chromium } from 'playwright-core';

/** Debian's Chromium (playwright's own download is not reachable here); CHROMIUM_PATH overrides. */
export const CHROMIUM_PATH = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';

/** WebGL and WebGL2 through SwiftShader, and no network beyond 127.0.0.1. */
export const CHROMIUM_ARGS = Object.freeze([
  '--headless=new',
  '--no-sandbox',
  '--disable-gpu',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1',
  '--component-updater=url-source=http://127.0.0.1:9',
]);

/**
 * Launches Chromium with CHROMIUM_ARGS and any extra switches.
 * @param {readonly string[]} [extraArgs]
 * @returns {Promise<import('playwright-core').Browser>}
 */
export function launchChromium(extraArgs = []) {
  return chromium.launch({ executablePath: CHROMIUM_PATH, args: [...CHROMIUM_ARGS, ...extraArgs] });
}
