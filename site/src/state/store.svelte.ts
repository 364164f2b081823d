// The one store: the scene as Svelte 5 state (plain data, replaced on every change, never
// mutated in place), the validated setter, and the link in the URL hash.
import { DEFAULT_SCENE, applySet, type Path, type Scene } from './scene';
import { decodeScene, sceneLink } from './url';
import type { Preset } from './presets';
import type { HandlePath, V3 } from '../views/types';

const URL_DEBOUNCE_MS = 150;

class SceneStore {
  /** The current scene. Read it; change it only through `set`, `load` or `reset`. */
  current: Scene = $state.raw(decodeScene('').scene);
  /** A notice about the link (e.g. it was rejected), shown by the page; null when none. */
  notice: string | null = $state(null);
  /** Id of the preset last loaded, while the scene still equals it. */
  presetId: string | null = $state(null);

  /** The last refusal of a drag from a view (shown next to it), or null. */
  refusal: string | null = $state(null);

  /** What the views call: the same validated setter as the fields. */
  propose = (path: HandlePath, value: V3 | number): void => {
    this.refusal = this.set(path, value);
  };

  #timer: ReturnType<typeof setTimeout> | undefined;
  #presetScene: Scene | null = null;

  /** Validated update; returns a message naming the field, or null when the scene changed. */
  set(path: Path | string, value: unknown): string | null {
    const r = applySet(this.current, path, value);
    if (!r.ok) return r.error;
    this.#commit(r.scene);
    return null;
  }

  load(preset: Preset): void {
    this.#commit(preset.scene);
    this.presetId = preset.id;
    this.#presetScene = preset.scene;
  }

  /** Back to the default scene. */
  reset(): void {
    this.#commit(DEFAULT_SCENE);
  }

  /** Reads the scene from a hash (on start); a rejected link leaves the default and a notice. */
  loadFromHash(hash: string): void {
    const d = decodeScene(hash);
    this.current = d.scene;
    // A pasted link or Back/Forward is not a preset: no row or button stays marked as current.
    this.presetId = null;
    this.#presetScene = null;
    this.notice =
      d.error === null
        ? null
        : `This link could not be used (${d.error}); showing the default scene.`;
  }

  dismissNotice(): void {
    this.notice = null;
  }

  #commit(next: Scene): void {
    this.current = next;
    if (this.#presetScene !== next) {
      this.presetId = null;
      this.#presetScene = null;
    }
    this.#scheduleUrl();
  }

  #scheduleUrl(): void {
    if (typeof window === 'undefined') return;
    clearTimeout(this.#timer);
    this.#timer = setTimeout(() => {
      history.replaceState(history.state, '', sceneLink(this.current, location));
    }, URL_DEBOUNCE_MS);
  }
}

export const store = new SceneStore();
