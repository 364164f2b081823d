<script lang="ts">
  // The ray's t axis as an SVG number line: the [tMin, tMax] window (∞ as an arrow), marks for
  // roots, hits and the probe, the t < 0 side dashed. Values from 1e-150 to 1e150 share one
  // line through ⫽ breaks between clusters (see brokenScale), so nothing ends up on a NaN.
  import { paletteVars } from './palette';
  import { formatDistinct, formatNum, formatTicks, niceStep, niceTicks } from './format';
  import { brokenScale } from './scale';
  import type { TMark } from './types';
  import { Held } from '../components/held.svelte';

  let {
    tMin: tMinIn,
    tMax: tMaxIn,
    marks: marksIn,
    label = 'Number line of the ray parameter t',
  }: { tMin: number; tMax: number; marks: TMark[]; label?: string } = $props();
  // Off screen the line keeps its last input until the after-paint catch-up (held.svelte.ts).
  const held = new Held(() => ({ tMin: tMinIn, tMax: tMaxIn, marks: marksIn }));
  const tMin = $derived(held.value.tMin);
  const tMax = $derived(held.value.tMax);
  const marks = $derived(held.value.marks);

  const ARROW = 34;
  const ROW = 16;
  /** Most rows of mark labels: crowded labels beyond it share the top row. */
  const MAX_ROWS = 3;
  let width = $state(0);
  const W = $derived(Math.max(300, width));

  const finiteMarks = $derived(marks.filter((m) => Number.isFinite(m.t)));
  const offLine = $derived(marks.filter((m) => !Number.isFinite(m.t)));

  // Room above the axis for as many label rows as there are marks (up to MAX_ROWS), and for the
  // off-line note: no empty band over a lone mark. The room only grows, so the derivation below
  // does not jump each time a drag makes a mark appear and disappear.
  let roomRows = 1;
  let roomNote = false;
  const room = $derived.by(() => {
    roomRows = Math.max(roomRows, Math.min(MAX_ROWS, finiteMarks.length));
    roomNote ||= offLine.length > 0;
    return { rows: roomRows, note: roomNote };
  });
  // The top row's text starts 3 px below the note row (12 px type, ~10 px above its baseline).
  const AXIS_Y = $derived((room.note ? ROW : 0) + 13 + ROW * room.rows);
  // tMin / tMax labels sit 36 px below the axis.
  const H = $derived(AXIS_Y + 42);
  const leftInf = $derived(tMin === -Infinity);
  const rightInf = $derived(tMax === Infinity);
  const x0 = $derived(14 + (leftInf ? ARROW : 0));
  const x1 = $derived(W - 14 - (rightInf ? ARROW : 0));
  const scale = $derived(
    brokenScale([0, tMin, tMax, ...finiteMarks.map((m) => m.t)].filter(Number.isFinite), x0, x1),
  );
  const xs = (t: number): number => (t === Infinity ? W - 10 : t === -Infinity ? 10 : scale.map(t));

  /** Axis pieces: each segment split at t = 0 into a dashed (t < 0) and a solid part. */
  const pieces = $derived.by(() => {
    const out: Array<{ xa: number; xb: number; dashed: boolean }> = [];
    for (const s of scale.segments) {
      if (s.point) {
        out.push({ xa: s.x0, xb: s.x1, dashed: s.hi < 0 });
      } else if (s.hi <= 0) out.push({ xa: s.x0, xb: s.x1, dashed: true });
      else if (s.lo >= 0) out.push({ xa: s.x0, xb: s.x1, dashed: false });
      else {
        const z = scale.map(0);
        out.push({ xa: s.x0, xb: z, dashed: true }, { xa: z, xb: s.x1, dashed: false });
      }
    }
    return out;
  });

  const ticks = $derived.by(() => {
    const out: Array<{ x: number; text: string }> = [];
    for (const s of scale.segments) {
      if (s.point) {
        out.push({ x: (s.x0 + s.x1) / 2, text: formatDistinct([s.lo])[0] ?? '' });
        continue;
      }
      const n = Math.max(1, Math.floor((s.x1 - s.x0) / 72));
      const span = s.hi - s.lo;
      const ts = niceTicks(s.lo, s.hi, n);
      if (ts.length === 0 || !Number.isFinite(span)) {
        const [a, b] = formatDistinct([s.lo, s.hi]);
        out.push({ x: scale.map(s.lo), text: a ?? '' }, { x: scale.map(s.hi), text: b ?? '' });
        continue;
      }
      const labels = formatTicks(ts, niceStep(span, n));
      ts.forEach((t, i) => out.push({ x: scale.map(t), text: labels[i] ?? '' }));
    }
    return out;
  });

  const win = $derived.by(() => {
    if (!(tMin <= tMax)) return null;
    const xa = leftInf ? 10 : xs(tMin);
    const xb = rightInf ? W - 10 : xs(tMax);
    return { x: xa, w: Math.max(3, xb - xa) };
  });

  /** Mark labels above the axis, lifted a row when they would overlap the previous one. */
  const placed = $derived.by(() => {
    const texts = formatDistinct(finiteMarks.map((m) => m.t));
    const items = finiteMarks
      .map((m, i) => ({
        ...m,
        x: xs(m.t),
        // A label that already states its value ('t = 1.5') gets no second one.
        text: m.label.includes('=') ? m.label : `${m.label} ${texts[i] ?? ''}`,
      }))
      .sort((p, q) => p.x - q.x);
    const rowEnd: number[] = Array.from({ length: room.rows }, () => -Infinity);
    return items.map((m) => {
      const w = m.text.length * 6.6;
      let row = rowEnd.findIndex((end) => m.x - w / 2 > end + 4);
      if (row < 0) row = rowEnd.indexOf(Math.min(...rowEnd));
      rowEnd[row] = m.x + w / 2;
      return { ...m, y: AXIS_Y - ROW - row * ROW };
    });
  });

  const description = $derived.by(() => {
    const w = `window from t = ${formatNum(tMin, 6)} to ${formatNum(tMax, 6)}`;
    const ms = finiteMarks.map((m) => `${m.label} at t = ${formatNum(m.t, 6)}`);
    const off = offLine.map((m) => `${m.label} is ${formatNum(m.t)} (not on the line)`);
    const broken = scale.breaks.length > 0 ? '; the line is broken where values are far apart' : '';
    return `${label}: ${w}; ${[...ms, ...off].join(', ') || 'no marks'}; t below 0 (behind the origin) dashed${broken}.`;
  });
</script>

<div class="tline" bind:clientWidth={width} use:paletteVars {@attach held.track}>
  {#if width > 0}
    <svg role="img" aria-label={description} width={W} height={H} viewBox="0 0 {W} {H}">
      {#if win}
        <rect class="window" x={win.x} y={AXIS_Y - 7} width={win.w} height="14" rx="3" />
        {#if !leftInf}
          <text class="small halo win-label" x={win.x} y={AXIS_Y + 36} text-anchor="middle">
            tMin
          </text>
        {/if}
        {#if !rightInf}
          <text class="small halo win-label" x={win.x + win.w} y={AXIS_Y + 36} text-anchor="middle">
            tMax
          </text>
        {/if}
      {/if}
      {#each pieces as p, i (i)}
        <line
          class={p.dashed ? 'axis dashed' : 'axis'}
          x1={p.xa}
          x2={p.xb}
          y1={AXIS_Y}
          y2={AXIS_Y}
        />
      {/each}
      {#each scale.breaks as bx, i (i)}
        <line class="axis dashed" x1={bx - 13} x2={bx + 13} y1={AXIS_Y} y2={AXIS_Y} />
        <path
          class="break"
          d="M{bx - 6} {AXIS_Y + 7} L{bx - 1} {AXIS_Y - 7} M{bx + 1} {AXIS_Y + 7} L{bx +
            6} {AXIS_Y - 7}"
        />
      {/each}
      {#if rightInf}
        <line class="axis" {x1} x2={W - 12} y1={AXIS_Y} y2={AXIS_Y} />
        <path class="arrow" d="M{W - 4} {AXIS_Y} L{W - 14} {AXIS_Y - 5} L{W - 14} {AXIS_Y + 5} Z" />
        <text class="small halo win-label" x={W - 6} y={AXIS_Y + 36} text-anchor="end">
          tMax = ∞
        </text>
      {/if}
      {#if leftInf}
        <line class="axis dashed" x1={12} x2={x0} y1={AXIS_Y} y2={AXIS_Y} />
        <path class="arrow" d="M4 {AXIS_Y} L14 {AXIS_Y - 5} L14 {AXIS_Y + 5} Z" />
        <text class="small halo win-label" x="6" y={AXIS_Y + 36}>tMin = −∞</text>
      {/if}
      {#each ticks as tk, i (i)}
        <line class="tick" x1={tk.x} x2={tk.x} y1={AXIS_Y} y2={AXIS_Y + 5} />
        <text class="small" x={tk.x} y={AXIS_Y + 19} text-anchor="middle">{tk.text}</text>
      {/each}
      <text class="axis-name" x={W - 4} y={AXIS_Y - 10} text-anchor="end">t</text>
      {#each placed as m, i (i)}
        <line class="leader" x1={m.x} x2={m.x} y1={m.y + 3} y2={AXIS_Y - 6} />
        {#if m.kind === 'probe'}
          <path
            class="mark probe"
            d="M{m.x} {AXIS_Y - 7} L{m.x + 6} {AXIS_Y} L{m.x} {AXIS_Y + 7} L{m.x - 6} {AXIS_Y} Z"
          />
        {:else}
          <circle class="mark {m.kind}" cx={m.x} cy={AXIS_Y} r={m.kind === 'hit' ? 6.5 : 5} />
        {/if}
        <text class="mark-label halo {m.kind}" x={m.x} y={m.y} text-anchor="middle">{m.text}</text>
      {/each}
      {#if offLine.length > 0}
        <text class="small halo" x="6" y="12">
          {offLine.map((m) => `${m.label} = ${formatNum(m.t)}`).join(', ')} (not on the line)
        </text>
      {/if}
    </svg>
  {/if}
</div>

<style>
  .tline {
    width: 100%;
    /* The height of one label row (see H), until the width is known and the line is drawn. */
    min-height: 71px;
    font:
      12px/1.2 system-ui,
      sans-serif;
  }
  svg {
    display: block;
    overflow: visible;
  }
  .axis {
    stroke: var(--c-ray);
    stroke-width: 2;
  }
  .axis.dashed {
    stroke-dasharray: 6 4;
  }
  .break {
    stroke: var(--c-O);
    stroke-width: 1.6;
    fill: none;
  }
  .arrow {
    fill: var(--c-ray);
  }
  .window {
    fill: var(--c-t);
    fill-opacity: 0.22;
    stroke: var(--c-t);
    stroke-width: 1;
  }
  .tick {
    stroke: var(--c-ray);
  }
  .leader {
    stroke: #9a9a9a;
    stroke-width: 1;
  }
  .mark {
    stroke-width: 2;
  }
  .mark.root {
    fill: #ffffff;
    stroke: var(--c-t);
  }
  .mark.hit {
    fill: var(--c-hit);
    stroke: var(--c-O);
  }
  .mark.miss {
    fill: #ffffff;
    stroke: var(--c-miss);
  }
  .mark.probe {
    fill: var(--c-D);
    stroke: #ffffff;
    stroke-width: 1;
  }
  text {
    fill: #333333;
  }
  .small {
    font-size: 12px;
  }
  .axis-name {
    font-style: italic;
    font-size: 13px;
  }
  .mark-label {
    font-size: 12px;
    font-weight: 600;
  }
  .mark-label.root {
    fill: var(--c-t);
  }
  .mark-label.hit {
    fill: var(--c-hit);
  }
  .mark-label.miss {
    fill: var(--c-miss);
  }
  .mark-label.probe {
    fill: var(--c-D);
  }
  .win-label {
    fill: var(--c-t);
  }
  .halo {
    paint-order: stroke;
    stroke: #ffffff;
    stroke-width: 3px;
    stroke-linejoin: round;
  }
</style>
