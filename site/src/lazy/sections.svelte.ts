// The article's later sections, loaded after the first screen. Their chunks are fetched together
// once the first screen is drawn (or as soon as the reader comes near one, or a link or preset
// asks for one), and they are mounted strictly top to bottom, one per task: a section never
// appears before every section above it, so the layout above what the reader is looking at is
// final, and a preset's target section always exists when the cheat sheet (the last) is shown.
import { tick, type Component } from 'svelte';

/** A section component as the page mounts it (sections take no props). */
export type SectionComponent = Component<Record<string, never>>;

export interface LazySpec {
  /** The section's element id (the `#id` of links to it). */
  readonly id: string;
  /** Its heading, shown while it loads, so the outline and `#id-title` exist from the start. */
  readonly title: string;
  readonly load: () => Promise<{ default: SectionComponent }>;
}

/** One later section: its component once mounted, or why it could not be loaded. */
export class LazySection {
  readonly id: string;
  readonly title: string;
  component: SectionComponent | null = $state.raw(null);
  failed: string | null = $state(null);
  readonly #load: () => Promise<{ default: SectionComponent }>;
  #fetched: Promise<{ default: SectionComponent }> | null = null;

  constructor(spec: LazySpec) {
    this.id = spec.id;
    this.title = spec.title;
    this.#load = spec.load;
  }

  /** Starts the fetch (once); mounting is the scheduler's, in order. */
  fetch(): Promise<{ default: SectionComponent }> {
    this.#fetched ??= this.#load();
    return this.#fetched;
  }
}

/** A task boundary: the next section mounts in a new task, so input can run in between. */
const nextTask = (): Promise<void> => new Promise((resolve) => setTimeout(resolve, 0));

export class LazySections {
  readonly sections: readonly LazySection[];
  /** Index of the last section asked for (−1: none yet). */
  #wanted = -1;
  #mounted = 0;
  #busy = false;
  #waiters: { index: number; resolve: () => void }[] = [];

  constructor(specs: readonly LazySpec[]) {
    this.sections = specs.map((s) => new LazySection(s));
  }

  has(id: string): boolean {
    return this.sections.some((s) => s.id === id);
  }

  /** Every later section, in order (after the first screen). */
  all(): Promise<void> {
    return this.upTo(this.sections.length - 1);
  }

  /**
   * Mounts every section up to and including `id` (and nothing below it); resolves once it is
   * in the DOM. An id that is not a later section resolves at once.
   */
  ensure(id: string): Promise<void> {
    const index = this.sections.findIndex((s) => s.id === id);
    return index < 0 ? Promise.resolve() : this.upTo(index);
  }

  upTo(index: number): Promise<void> {
    if (index < this.#mounted) return Promise.resolve();
    // Fetch everything asked for at once; only the mounting is sequential.
    for (const s of this.sections.slice(0, index + 1)) s.fetch().catch(() => undefined);
    this.#wanted = Math.max(this.#wanted, index);
    const done = new Promise<void>((resolve) => this.#waiters.push({ index, resolve }));
    if (!this.#busy) {
      this.#busy = true;
      void this.#run();
    }
    return done;
  }

  async #run(): Promise<void> {
    try {
      while (this.#mounted <= this.#wanted) {
        const s = this.sections[this.#mounted];
        if (!s) break;
        try {
          s.component = (await s.fetch()).default;
        } catch (e: unknown) {
          // The placeholder says so and keeps its heading; the sections below still load.
          s.failed = e instanceof Error ? e.message : String(e);
        }
        await tick();
        this.#mounted++;
        this.#release();
        if (this.#mounted <= this.#wanted) await nextTask();
      }
    } finally {
      // Cleared in the same step as the loop's last test, so a later upTo() always restarts it.
      this.#busy = false;
    }
  }

  #release(): void {
    const ready = this.#waiters.filter((w) => w.index < this.#mounted);
    this.#waiters = this.#waiters.filter((w) => w.index >= this.#mounted);
    for (const w of ready) w.resolve();
  }
}
