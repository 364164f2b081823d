// Work an input need not wait for: what is off screen. It runs in one task right after the
// frame that shows the input has been painted, so the reader sees the change first and every
// part of the page is current a frame later. Jobs queued while it runs (a section that caught
// up re-typesets its formulas) run in the same task.
import { flushSync } from 'svelte';

const queue = new Set<() => void>();
let scheduled = false;
let running = false;
let measured = 0;

/** The User Timing name of each run (DevTools shows it; bench:page reports it per input). */
export const AFTER_PAINT_MEASURE = 'rayhit:after-paint';

/** Queues `job` (once, however often it is queued before it runs). */
export function afterPaint(job: () => void): void {
  queue.add(job);
  if (scheduled || running) return;
  scheduled = true;
  // rAF runs before this frame's paint; a task posted from it runs after the paint.
  requestAnimationFrame(() => setTimeout(run, 0));
}

/** True inside the after-paint task: work done there is already off the input's path. */
export function inAfterPaint(): boolean {
  return running;
}

function run(): void {
  scheduled = false;
  running = true;
  const start = performance.now();
  try {
    // Bounded: a job that keeps queueing itself waits for the next frame instead of looping.
    for (let round = 0; round < 4 && queue.size > 0; round++) {
      const jobs = [...queue];
      queue.clear();
      for (const job of jobs) job();
      flushSync();
    }
  } finally {
    running = false;
    performance.measure(AFTER_PAINT_MEASURE, { start });
    // The timeline keeps every entry: drop them now and then so a long session stays small.
    if (++measured % 1000 === 0) performance.clearMeasures(AFTER_PAINT_MEASURE);
  }
  if (queue.size > 0) {
    scheduled = true;
    requestAnimationFrame(() => setTimeout(run, 0));
  }
}
