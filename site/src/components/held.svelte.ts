// A value a component shows only while it is on or near the screen (nearness.ts). Off screen it
// keeps what it last showed, and a change waits for the catch-up right after the next paint
// (afterPaint.ts), so an input pays only for what the reader can see and the part is current a
// frame later. Like SectionScene, for one element inside a section that is itself near.
import { untrack } from 'svelte';
import { afterPaint } from './afterPaint';
import { watchNear } from './nearness';

export class Held<T> {
  // Near until the observer first reports, so a first render shows the real value.
  #near = $state(true);
  #held: T = $state.raw() as T;
  readonly #get: () => T;

  /** What to show: the current value while near, the held one off screen. */
  readonly value: T = $derived.by(() => (this.#near ? this.#get() : this.#held));

  /** Create during a component's initialisation; `get` reads the component's props. */
  constructor(get: () => T) {
    this.#get = get;
    this.#held = untrack(get);
    $effect(() => {
      if (this.#near) return;
      // Off screen: only this effect reads the props, and a change queues the catch-up.
      if (get() !== untrack(() => this.#held)) afterPaint(this.catchUp);
    });
  }

  /** An attachment for the component's root element: `<div {@attach held.track}>`. */
  track = (el: Element): (() => void) =>
    watchNear(el, (near) => {
      if (near === this.#near) return;
      if (!near) this.#held = untrack(this.#get);
      this.#near = near;
    });

  /** Shows the current value now (the after-paint task calls this). */
  catchUp = (): void => {
    if (!this.#near) this.#held = untrack(this.#get);
  };
}
