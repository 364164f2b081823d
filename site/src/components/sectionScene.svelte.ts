// The scene as one section shows it: only the parts the section derives from (its ray, its
// primitive, the range …), so an edit to another part (the sphere's radius, for the plane section)
// leaves it as it was and costs it nothing. While the section is on or near the screen the parts
// are store.current's, recomputed in the same flush as the input. Off screen the section keeps
// the scene it last showed, so an edit pays only for what the reader can see; it catches up right
// after the next paint (afterPaint.ts), or, for `follow: 'near'`, only once it comes near.
import { untrack } from 'svelte';
import { store } from '../state/store.svelte';
import { afterPaint } from './afterPaint';
import type { Scene, SceneParts } from '../state/scene';

/** How far outside the viewport a section still counts as near (it is typeset before it shows). */
const NEAR_MARGIN = '25% 0px';

export class SectionScene<K extends keyof Scene> {
  readonly #parts: readonly K[];
  // Near until the observer first reports, so the first render shows the real scene everywhere.
  #near = $state(true);
  #held: Scene = $state.raw(untrack(() => store.current));
  readonly #follow: 'after-paint' | 'near';
  /** What `scene` last gave (not state: only `scene` reads it). */
  #shown: SceneParts<K> | null = null;

  /**
   * The scene to derive from: read it instead of store.current in the section's $derived. The
   * same object as before while none of the section's parts changed, so nothing derived from it
   * runs again (updates share unchanged parts: applySet in scene.ts).
   */
  readonly scene: SceneParts<K> = $derived.by(() => {
    const next = this.#near ? store.current : this.#held;
    const shown = this.#shown;
    if (shown && this.#same(shown, next)) return shown;
    return (this.#shown = next);
  });

  /**
   * Create during a component's initialisation, naming every part of the scene the section
   * reads (its type allows no other). `follow: 'near'` is for views too heavy to redraw unseen
   * (the ray-traced preview): they catch up only when they come near.
   */
  constructor(parts: readonly K[], follow: 'after-paint' | 'near' = 'after-paint') {
    this.#parts = parts;
    this.#follow = follow;
    $effect(() => {
      if (this.#near || this.#follow === 'near') return;
      // Off screen: only this effect reads the scene, and a change to a part queues the catch-up.
      if (
        !this.#same(
          untrack(() => this.#held),
          store.current,
        )
      )
        afterPaint(this.catchUp);
    });
  }

  #same(a: SceneParts<K>, b: SceneParts<K>): boolean {
    for (const k of this.#parts) if (a[k] !== b[k]) return false;
    return true;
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
