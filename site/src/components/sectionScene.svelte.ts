// The scene as one section shows it. While the section is on or near the screen it is
// store.current, recomputed in the same flush as the input. Off screen the section keeps the
// scene it last showed, so an edit pays only for what the reader can see; it catches up right
// after the next paint (afterPaint.ts), or, for `follow: 'near'`, only once it comes near.
import { untrack } from 'svelte';
import { store } from '../state/store.svelte';
import { afterPaint } from './afterPaint';
import type { Scene } from '../state/scene';

/** How far outside the viewport a section still counts as near (it is typeset before it shows). */
const NEAR_MARGIN = '25% 0px';

export class SectionScene {
  // Near until the observer first reports, so the first render shows the real scene everywhere.
  #near = $state(true);
  #held: Scene = $state.raw(untrack(() => store.current));
  readonly #follow: 'after-paint' | 'near';

  /** The scene to derive from: read it instead of store.current in the section's $derived. */
  readonly scene: Scene = $derived.by(() => (this.#near ? store.current : this.#held));

  /**
   * Create during a component's initialisation. `follow: 'near'` is for views too heavy to
   * redraw unseen (the ray-traced preview): they catch up only when they come near.
   */
  constructor(follow: 'after-paint' | 'near' = 'after-paint') {
    this.#follow = follow;
    $effect(() => {
      if (this.#near || this.#follow === 'near') return;
      // Off screen: only this effect reads the scene, and a change queues the catch-up.
      if (store.current !== untrack(() => this.#held)) afterPaint(this.catchUp);
    });
  }

  /** An attachment for the section's element: `<section {@attach view.track}>`. */
  track = (el: Element): (() => void) => {
    const io = new IntersectionObserver(
      (entries) => {
        const near = entries[entries.length - 1]?.isIntersecting ?? false;
        if (near === this.#near) return;
        if (!near) this.#held = store.current;
        this.#near = near;
      },
      { rootMargin: NEAR_MARGIN },
    );
    io.observe(el);
    return () => io.disconnect();
  };

  /** Shows the current scene now (the after-paint task calls this). */
  catchUp = (): void => {
    if (!this.#near) this.#held = store.current;
  };
}
