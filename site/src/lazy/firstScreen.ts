// When the first screen is up: the first section's derivation typeset and, if its 3D view is on
// screen, that view drawn (the labels its renderer places after its first frame, or the notice
// it shows without WebGL). The later sections' chunks are fetched only after it, so they never
// compete with three.js for the network or the main thread. bench/page.mjs and the browser
// tests' harness use the same test.

/** Longest wait after the load event: a view that never draws must not hold the page back. */
const FALLBACK_MS = 4000;

/** True when `section` shows everything the reader's first screen holds of it. */
export function firstScreenDrawn(section: Element): boolean {
  if (!section.querySelector('.steps .katex')) return false;
  const view = section.querySelector('.view3d');
  if (!view || view.getBoundingClientRect().top >= innerHeight) return true;
  return !!view.querySelector('.scene3d .overlay .label-handle, .scene3d .notice');
}

/** Resolves in the first animation frame where `firstScreenDrawn(section)` holds. */
export function whenFirstScreen(section: Element): Promise<void> {
  return new Promise<void>((resolve) => {
    let done = false;
    const finish = (): void => {
      if (done) return;
      done = true;
      resolve();
    };
    const look = (): void => {
      if (done) return;
      if (firstScreenDrawn(section)) finish();
      else requestAnimationFrame(look);
    };
    requestAnimationFrame(look);
    const fallback = (): void => void setTimeout(finish, FALLBACK_MS);
    if (document.readyState === 'complete') fallback();
    else window.addEventListener('load', fallback, { once: true });
  });
}
