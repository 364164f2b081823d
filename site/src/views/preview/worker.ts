// A CPU fallback worker: renders one band of rows per message with the library (cpu.ts) and
// sends the pixels back, transferring the buffers.
import { BandScratch, renderBand } from './cpu';
import type { Frame } from './frame';

export interface BandTask {
  readonly job: number;
  readonly frame: Frame;
  readonly y0: number;
  readonly y1: number;
  readonly step: number;
}

// Kept between bands: the ray and hit arrays are reused, only the results are new.
const scratch = new BandScratch();

self.onmessage = (e: MessageEvent<BandTask>) => {
  const { job, frame, y0, y1, step } = e.data;
  try {
    const band = renderBand(frame, y0, y1, step, scratch);
    (self as unknown as Worker).postMessage({ job, band }, [
      band.rgba.buffer,
      band.t.buffer,
      band.prim.buffer,
      band.shadowed.buffer,
    ]);
  } catch (err) {
    (self as unknown as Worker).postMessage({
      job,
      error: err instanceof Error ? err.message : String(err),
    });
  }
};
