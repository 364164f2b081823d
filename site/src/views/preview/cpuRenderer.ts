// The CPU fallback's scheduler: a pool of module workers (CSP-safe: a same-origin script, no
// blob or eval) that render the image progressively — a coarse pass (one ray per 8×8 block)
// first, then the full image in bands — and drop the work of a frame as soon as a newer one
// is requested. Each worker has at most two bands in hand (one running, one queued, so it
// never waits for the main thread between bands), so a stale frame costs at most two bands.
import type { Band } from './cpu';
import type { Frame } from './frame';
import type { BandTask } from './worker';

export const COARSE_STEP = 8;
/** Bands per worker in the full pass: few round trips, yet a stale frame is dropped soon. */
const BANDS_PER_WORKER = 4;
const MIN_BAND_ROWS = 16;
const IN_FLIGHT_PER_WORKER = 2;

/** A whole image, GL row order (row 0 at the bottom). */
export interface CpuImage {
  readonly width: number;
  readonly height: number;
  readonly rgba: Uint8ClampedArray;
  readonly t: Float32Array;
  readonly prim: Uint8Array;
  readonly shadowed: Uint8Array;
}

export type CpuProgress = (image: CpuImage, pass: 'coarse' | 'full', ms: number) => void;

interface Job {
  readonly id: number;
  readonly frame: Frame;
  readonly image: CpuImage;
  readonly queue: { y0: number; y1: number; step: number }[];
  readonly start: number;
  readonly onProgress: CpuProgress;
  readonly onError: (message: string) => void;
  pending: number;
  coarseLeft: number;
}

function tasksFor(height: number, workers: number): { y0: number; y1: number; step: number }[] {
  const tasks: { y0: number; y1: number; step: number }[] = [];
  // Coarse pass: one task per worker, each a multiple of the block height.
  const blocks = Math.ceil(height / COARSE_STEP);
  const per = Math.ceil(blocks / workers);
  for (let b = 0; b < blocks; b += per) {
    tasks.push({
      y0: b * COARSE_STEP,
      y1: Math.min(height, (b + per) * COARSE_STEP),
      step: COARSE_STEP,
    });
  }
  const rows = Math.max(MIN_BAND_ROWS, Math.ceil(height / (workers * BANDS_PER_WORKER)));
  for (let y = 0; y < height; y += rows) {
    tasks.push({ y0: y, y1: Math.min(height, y + rows), step: 1 });
  }
  return tasks;
}

export class CpuRenderer {
  readonly workers: number;
  #pool: Worker[] = [];
  /** Tasks each worker has been given and not yet returned. */
  #inFlight = new Map<Worker, number>();
  #job: Job | null = null;
  #nextId = 1;

  constructor(workers: number) {
    if (!(Number.isInteger(workers) && workers >= 1 && workers <= 16)) {
      throw new RangeError(`CpuRenderer: workers ${workers} must be an integer in 1…16`);
    }
    this.workers = workers;
    for (let i = 0; i < workers; i++) {
      const w = new Worker(new URL('./worker.ts', import.meta.url), { type: 'module' });
      w.onmessage = (e: MessageEvent<{ job: number; band?: Band; error?: string }>) =>
        this.#done(w, e.data);
      w.onerror = (e) => {
        e.preventDefault();
        this.#job?.onError(`CPU worker failed: ${e.message}`);
      };
      this.#pool.push(w);
      this.#inFlight.set(w, 0);
    }
  }

  /** Starts rendering a frame (abandoning any earlier one); progress arrives per pass. */
  render(
    frame: Frame,
    onProgress: CpuProgress,
    onError: (message: string) => void = () => {},
  ): void {
    const { width, height } = frame.basis;
    const queue = tasksFor(height, this.workers);
    const n = width * height;
    this.#job = {
      id: this.#nextId++,
      frame,
      image: {
        width,
        height,
        rgba: new Uint8ClampedArray(n * 4),
        t: new Float32Array(n),
        prim: new Uint8Array(n),
        shadowed: new Uint8Array(n),
      },
      queue,
      start: performance.now(),
      onProgress,
      onError,
      pending: queue.length,
      coarseLeft: queue.filter((q) => q.step !== 1).length,
    };
    this.#dispatch();
  }

  cancel(): void {
    this.#job = null;
  }

  dispose(): void {
    this.#job = null;
    for (const w of this.#pool) w.terminate();
    this.#pool = [];
    this.#inFlight.clear();
  }

  #dispatch(): void {
    const job = this.#job;
    if (!job) return;
    for (let round = 0; round < IN_FLIGHT_PER_WORKER; round++) {
      for (const w of this.#pool) {
        if (job.queue.length === 0) return;
        // The coarse pass must finish before full bands start, so the first image is complete.
        if (job.coarseLeft > 0 && job.queue[0]?.step === 1) return;
        const n = this.#inFlight.get(w) ?? 0;
        if (n > round) continue;
        const task = job.queue.shift() as { y0: number; y1: number; step: number };
        const msg: BandTask = { job: job.id, frame: job.frame, ...task };
        this.#inFlight.set(w, n + 1);
        w.postMessage(msg);
      }
    }
  }

  #done(w: Worker, data: { job: number; band?: Band; error?: string }): void {
    this.#inFlight.set(w, Math.max(0, (this.#inFlight.get(w) ?? 1) - 1));
    const job = this.#job;
    if (!job || data.job !== job.id) {
      this.#dispatch();
      return;
    }
    if (data.error !== undefined || !data.band) {
      this.#job = null;
      job.onError(data.error ?? 'CPU worker returned nothing');
      return;
    }
    const b = data.band;
    const img = job.image;
    const off = b.y0 * img.width;
    img.rgba.set(b.rgba, off * 4);
    img.t.set(b.t, off);
    img.prim.set(b.prim, off);
    img.shadowed.set(b.shadowed, off);
    job.pending--;
    const ms = performance.now() - job.start;
    if (b.step !== 1) {
      job.coarseLeft--;
      if (job.coarseLeft === 0) job.onProgress(img, 'coarse', ms);
    } else if (job.pending === 0) {
      this.#job = null;
      job.onProgress(img, 'full', ms);
    }
    this.#dispatch();
  }
}
