// What the first render does not need (the exact oracle, the precision pair, the preview, the
// code listings) is fetched once the page has loaded and the main thread is idle, or earlier
// when the reader scrolls near it — never in the way of the first paint.

/** How close to the viewport something lazy starts loading (one screen ahead). */
const NEAR_MARGIN = '100% 0px';

let idle: Promise<void> | null = null;

/** Resolves after the load event, in the first idle period (at most a second later). */
export function afterFirstRender(): Promise<void> {
  idle ??= new Promise<void>((resolve) => {
    const wait = (): void => {
      if (typeof requestIdleCallback === 'function')
        requestIdleCallback(() => resolve(), { timeout: 1000 });
      else setTimeout(resolve, 50);
    };
    if (document.readyState === 'complete') wait();
    else window.addEventListener('load', wait, { once: true });
  });
  return idle;
}

/** Resolves when `el` comes within a screen of the viewport. */
export function whenNear(el: Element): Promise<void> {
  return new Promise<void>((resolve) => {
    const io = new IntersectionObserver(
      (entries) => {
        if (entries.some((e) => e.isIntersecting)) {
          io.disconnect();
          resolve();
        }
      },
      { rootMargin: NEAR_MARGIN },
    );
    io.observe(el);
  });
}

/** Whichever comes first: the reader nearing `el`, or the idle time after the first render. */
export function wanted(el: Element): Promise<void> {
  return Promise.race([whenNear(el), afterFirstRender()]);
}
