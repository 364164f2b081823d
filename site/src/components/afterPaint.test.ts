import { afterAll, beforeAll, describe, expect, test, vi } from 'vitest';
import { AFTER_PAINT_MEASURE, SLICE_MS, afterPaint, inAfterPaint } from './afterPaint';

// Frames are run by hand, so a test can tell "in the frame" from "in the task after it".
const frames: Array<() => void> = [];
const runFrame = (): void => {
  for (const cb of frames.splice(0)) cb();
};
const nextTask = (): Promise<void> => new Promise((r) => setTimeout(r, 0));

beforeAll(() => {
  vi.stubGlobal('requestAnimationFrame', (cb: () => void) => frames.push(cb));
});
afterAll(() => {
  vi.unstubAllGlobals();
});

describe('afterPaint', () => {
  test('runs a job once, in the task after the next frame, however often it was queued', async () => {
    const seen: boolean[] = [];
    const job = () => seen.push(inAfterPaint());
    afterPaint(job);
    afterPaint(job);
    expect(seen).toEqual([]);
    expect(frames.length).toBe(1);
    runFrame();
    // Still nothing inside the frame itself: the paint comes first.
    expect(seen).toEqual([]);
    await nextTask();
    expect(seen).toEqual([true]);
    expect(inAfterPaint()).toBe(false);
    expect(frames.length).toBe(0);
  });

  test('a job queued by a running job runs in the same task', async () => {
    const order: string[] = [];
    afterPaint(() => {
      order.push('section');
      afterPaint(() => order.push('formula'));
    });
    runFrame();
    await nextTask();
    expect(order).toEqual(['section', 'formula']);
    expect(frames.length).toBe(0);
  });

  test('a job that queues itself again runs once a round, and again after the next frame', async () => {
    let runs = 0;
    const again = (): void => {
      runs++;
      if (runs < 3) afterPaint(again);
    };
    afterPaint(again);
    runFrame();
    await nextTask();
    expect(runs).toBe(1);
    expect(frames.length).toBe(1);
    runFrame();
    await nextTask();
    expect(runs).toBe(2);
    runFrame();
    await nextTask();
    expect(runs).toBe(3);
    expect(frames.length).toBe(0);
  });

  test(`stops a slice after ${SLICE_MS} ms and goes on in the next task, without a frame`, async () => {
    const busy = (ms: number): void => {
      const t = performance.now();
      while (performance.now() - t < ms);
    };
    const order: string[] = [];
    // Each long job fills a slice by itself; the quick ones share one.
    for (const name of ['long 1', 'long 2'])
      afterPaint(() => {
        order.push(name);
        busy(SLICE_MS + 1);
      });
    for (const name of ['quick 1', 'quick 2']) afterPaint(() => order.push(name));
    runFrame();
    await nextTask();
    expect(order).toEqual(['long 1']);
    await nextTask();
    expect(order).toEqual(['long 1', 'long 2']);
    await nextTask();
    expect(order).toEqual(['long 1', 'long 2', 'quick 1', 'quick 2']);
    expect(frames.length).toBe(0);
  });

  test('ends a slice early when input is waiting, and goes on in the next task', async () => {
    let pending = false;
    vi.stubGlobal('navigator', { scheduling: { isInputPending: () => pending } });
    const order: string[] = [];
    afterPaint(() => {
      order.push('first');
      pending = true; // a key press arrives while the first job runs
    });
    afterPaint(() => order.push('second'));
    runFrame();
    await nextTask();
    expect(order).toEqual(['first']);
    pending = false;
    await nextTask();
    expect(order).toEqual(['first', 'second']);
    vi.stubGlobal('navigator', {});
  });

  test('a job that throws does not stop the ones queued after it, nor later rounds', async () => {
    const order: string[] = [];
    afterPaint(() => {
      order.push('first');
      throw new Error('a failing job');
    });
    afterPaint(() => order.push('second'));
    runFrame();
    // The error surfaces in its own task (as an uncaught error would); the queue goes on.
    await expect(
      new Promise((resolve, reject) => {
        const onError = (e: unknown): void => reject(e as Error);
        process.once('uncaughtException', onError);
        setTimeout(() => {
          process.off('uncaughtException', onError);
          resolve(undefined);
        }, 0);
      }),
    ).rejects.toThrow('a failing job');
    await nextTask();
    expect(order).toEqual(['first', 'second']);
    afterPaint(() => order.push('later'));
    runFrame();
    await nextTask();
    expect(order).toEqual(['first', 'second', 'later']);
  });

  test('each task is a User Timing measure', async () => {
    performance.clearMeasures(AFTER_PAINT_MEASURE);
    afterPaint(() => undefined);
    runFrame();
    await nextTask();
    const m = performance.getEntriesByName(AFTER_PAINT_MEASURE, 'measure');
    expect(m.length).toBe(1);
    expect(m[0]!.duration).toBeGreaterThanOrEqual(0);
  });
});
