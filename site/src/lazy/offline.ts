// "Works offline once loaded". Some of the page is only fetched when it is used, which would
// need the network long after the page has loaded. So once everything else is up (the first
// screen, then every later section: App.svelte calls this last, through a dynamic import, and it
// waits for an idle period), it loads those parts ahead of time:
//  - the Code section's listings (one `?raw` chunk per file, fetched when its tab or file is
//    chosen) and Prism with the languages it highlights: imported, so a later import() of them
//    is answered from the module map, with no request;
//  - the preview's CPU fallback Worker, started only when WebGL2 is missing or lost for good:
//    its script is fetched into the HTTP cache, and as site/serve.mjs serves the hashed assets
//    as immutable, the Worker's own request for it is answered from there, offline too. (Vite
//    bundles the Worker once: this `?worker&url` and cpuRenderer.ts's `new URL('./worker.ts')`
//    name the same file. The CSP is unchanged: the Worker is still a same-origin script.)
//  - KaTeX's font faces no formula has used yet: another scene's formula may need one (a
//    bigger delimiter, a bold symbol), and a face loaded once stays loaded in the document.
// Not here: three.js's orbit controls, which the first 3D view imports when idle after its first
// frame, long before this runs (importing them here too would split three.js out of its chunk).
// Then <html data-offline="ready"> says so (site/e2e/offline.e2e.ts waits for it), or
// "incomplete" when something could not be loaded (the network went away first).
import workerUrl from '../views/preview/worker.ts?worker&url';

/** Longest wait for an idle period before the warm-up starts anyway. */
const IDLE_TIMEOUT_MS = 2000;

/** After the load event, in the next idle period. */
function idle(): Promise<void> {
  return new Promise<void>((resolve) => {
    const wait = (): void => {
      if (typeof requestIdleCallback === 'function')
        requestIdleCallback(() => resolve(), { timeout: IDLE_TIMEOUT_MS });
      else setTimeout(resolve, 50);
    };
    if (document.readyState === 'complete') wait();
    else window.addEventListener('load', wait, { once: true });
  });
}

/** Fetches `url` whole (a partly read body may not be kept), so the HTTP cache holds it. */
async function intoHttpCache(url: string): Promise<void> {
  const response = await fetch(url);
  if (!response.ok) throw new Error(`${url}: HTTP ${response.status}`);
  await response.arrayBuffer();
}

/** Every font face the page's CSS declares that has not been loaded yet. */
function unloadedFonts(): Promise<FontFace>[] {
  const loads: Promise<FontFace>[] = [];
  document.fonts.forEach((face) => {
    if (face.status === 'unloaded') loads.push(face.load());
  });
  return loads;
}

/** Loads what the page can still need, then marks <html data-offline>. Never rejects. */
export async function warmForOffline(): Promise<void> {
  await idle();
  const results = await Promise.allSettled([
    import('../sections/CodeSection.svelte').then((m) => m.preloadCode()),
    intoHttpCache(workerUrl),
    ...unloadedFonts(),
  ]);
  const ok = results.every((r) => r.status === 'fulfilled');
  document.documentElement.dataset.offline = ok ? 'ready' : 'incomplete';
}
