// Which elements are on or near the screen, from one IntersectionObserver for the whole page:
// formulas, step lists and plots do their work for an input only while near (off screen it
// waits for the after-paint catch-up, afterPaint.ts).

/** How far outside the viewport an element still counts as near. */
const MARGIN = '64px 0px';

const listeners = new Map<Element, (near: boolean) => void>();
let observer: IntersectionObserver | null = null;

/**
 * Calls `onChange` whenever `el` comes near the viewport or leaves it (the first report comes
 * after the next layout; until then, callers should treat the element as near). Returns the
 * function that stops watching.
 */
export function watchNear(el: Element, onChange: (near: boolean) => void): () => void {
  observer ??= new IntersectionObserver(
    (entries) => {
      for (const e of entries) listeners.get(e.target)?.(e.isIntersecting);
    },
    { rootMargin: MARGIN },
  );
  listeners.set(el, onChange);
  observer.observe(el);
  return () => {
    listeners.delete(el);
    observer?.unobserve(el);
  };
}
