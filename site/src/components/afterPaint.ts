// Work an input need not wait for: what is off screen. It starts in a task right after the
// frame that shows the input has been painted, so the reader sees the change first and every
// part of the page is current soon after. It runs in slices of a few milliseconds, each its own
// task, so a key pressed meanwhile is handled between two slices instead of waiting for all of
// it (one long task of 20–60 ms on a slow machine was most of the delay before the next input).
import { flushSync } from 'svelte';

/** Longest a slice keeps the main thread before it lets input and frames through (ms). */
export const SLICE_MS = 4;

/** Jobs of the current round, in the order queued. */
const queue = new Set<() => void>();
/** Jobs that already ran this round: queued again, they wait for the next frame's round. */
const ran = new Set<() => void>();
const nextRound = new Set<() => void>();
/** A round is queued or under way (from the first job queued to the queue's last slice). */
let inRound = false;
let running = false;
let measured = 0;

/** The User Timing name of each slice (DevTools shows it; bench:page reports it per input). */
export const AFTER_PAINT_MEASURE = 'rayhit:after-paint';

/** Queues `job` (once, however often it is queued before it runs). */
export function afterPaint(job: () => void): void {
  if (ran.has(job)) nextRound.add(job);
  else queue.add(job);
  if (!inRound) startRound();
}

/** True inside an after-paint slice: work done there is already off the input's path. */
export function inAfterPaint(): boolean {
  return running;
}

function startRound(): void {
  inRound = true;
  // rAF runs before this frame's paint; a task posted from it runs after the paint.
  requestAnimationFrame(() => setTimeout(run, 0));
}

function run(): void {
  running = true;
  const start = performance.now();
  try {
    // At least one job a slice, so a job longer than a slice still makes progress. A key or
    // pointer event waiting ends the slice early: it is handled before the next one.
    do {
      const job = queue.values().next().value;
      if (!job) break;
      queue.delete(job);
      ran.add(job);
      job();
      flushSync();
    } while (performance.now() - start < SLICE_MS && !inputPending());
  } finally {
    running = false;
    performance.measure(AFTER_PAINT_MEASURE, { start });
    // The timeline keeps every entry: drop them now and then so a long session stays small.
    if (++measured % 1000 === 0) performance.clearMeasures(AFTER_PAINT_MEASURE);
    // Here, so a job that throws does not stop the jobs after it.
    next();
  }
}

/** Whether input is waiting for the main thread (Chromium's isInputPending; false elsewhere). */
function inputPending(): boolean {
  if (typeof navigator === 'undefined') return false;
  const scheduling = (navigator as Navigator & { scheduling?: { isInputPending?: () => boolean } })
    .scheduling;
  return scheduling?.isInputPending?.() ?? false;
}

function next(): void {
  // The round goes on in the next task (input that arrived meanwhile is handled first).
  if (queue.size > 0) {
    setTimeout(run, 0);
    return;
  }
  ran.clear();
  inRound = false;
  if (nextRound.size > 0) {
    for (const job of nextRound) queue.add(job);
    nextRound.clear();
    startRound();
  }
}
