// A preview's read-only handle for the browser tests and the benchmark, kept on its DOM element
// (no globals): which path is drawing, the frame, the data image, timings. It never changes
// the scene except through `pick`, which is the same validated path as a click.
import type { PixelRay } from './camera';
import type { CpuImage } from './cpuRenderer';
import type { Frame } from './frame';
import type { DataImage } from './gpu';

export interface PreviewProbe {
  path(): string;
  size(): { width: number; height: number; cssWidth: number; cssHeight: number; dpr: number };
  frame(): Frame;
  renders(): number;
  /** The CPU path's passes drawn so far, in order. */
  cpuPasses(): ('coarse' | 'full')[];
  /**
   * performance.now() when the first image was finished (the GPU's fence signalled, or the CPU
   * path's first pass drawn), or null.
   */
  firstImageMs(): number | null;
  /** performance.now() when the first image's draw was submitted, or null. */
  firstSubmitMs(): number | null;
  /** GPU path: milliseconds the page spent waiting for shader programs to compile (or 0). */
  compileMs(): number;
  readData(): Promise<DataImage & { path: string }>;
  /** GPU path only: renders and reads back the shaded image (RGBA8, GL row order). */
  readColour(): Uint8Array | null;
  pixelRay(col: number, row: number): PixelRay;
  /** The pixel last picked (click or Enter) and the ray it proposed, or null. */
  picked(): { col: number; row: number; ray: PixelRay } | null;
  pick(col: number, row: number): void;
  /**
   * GPU path only: draws n frames of the current frame's size, each waited for (a 1-pixel
   * readback after every draw); returns the total milliseconds.
   */
  renderGpuFrames(n: number): number;
  /**
   * Renders the current frame on the CPU with n workers (kept for later calls, so only the
   * first includes starting them); resolves with the full-frame time.
   */
  renderCpu(n: number): Promise<{ ms: number; coarseMs: number; image: CpuImage }>;
}

const KEY = 'rayhitProbe';

export interface PairCount {
  wrong: number;
  total: number;
  sphere: number;
  /** A hash of the per-pixel hit image, to compare the GPU and CPU paths pixel for pixel. */
  hits: string;
}

/** The precision pair's handle: the measured counts, and the distance to set. */
export interface PairProbe {
  path(): string;
  renders(): number;
  counts(): {
    distance: number;
    textbook: PairCount;
    rtg: PairCount;
  } | null;
  setDistance(d: number): void;
}

export function attachProbe(
  el: HTMLElement,
  probe: PreviewProbe | PairProbe,
  kind: 'preview' | 'precision-pair' = 'preview',
): () => void {
  Object.defineProperty(el, KEY, { value: probe, configurable: true, enumerable: false });
  el.dataset.probe = kind;
  return () => {
    delete (el as unknown as Record<string, unknown>)[KEY];
    delete el.dataset.probe;
  };
}
