<script lang="ts">
  // f(t) = a t² + b t + c as an SVG plot: the roots marked and labelled on the t axis, the
  // [tMin, tMax] window shaded, the chosen root emphasised. a, b, c and the roots come in as
  // props (computed by the library); evaluating the curve here is only drawing it. At extreme
  // scales it plots the scaled problem the library solved, f̃(t̃) with t = 2^scaledBy·t̃ (every
  // t-like prop then in t̃): at your scale a, b and c are 0 or ∞ as doubles.
  import { paletteVars } from './palette';
  import { formatDistinct, formatNum, formatTicks, niceStep, niceTicks } from './format';
  import { ftDomain, ftSamples, ftShape, ftYRange } from './ftScale';
  import { lerp, unlerp } from './scale';
  import { Held } from '../components/held.svelte';
  import type { FtPlotInput } from '../derivation/shapeViews';

  const props: FtPlotInput & { tProbe?: number } = $props();
  // Off screen the plot keeps its last input until the after-paint catch-up (held.svelte.ts).
  const held = new Held(() => ({ ...props }));
  const a = $derived(held.value.a);
  const b = $derived(held.value.b);
  const c = $derived(held.value.c);
  const roots = $derived(held.value.roots);
  const tMin = $derived(held.value.tMin);
  const tMax = $derived(held.value.tMax);
  const chosen = $derived(held.value.chosen);
  const tProbe = $derived(held.value.tProbe);
  const scaledBy = $derived(held.value.scaledBy);
  /** The plotted variable's name: t, or t̃ for the scaled problem. */
  const tv = $derived(scaledBy === undefined ? 't' : 't̃');
  const fv = $derived(scaledBy === undefined ? 'f(t)' : 'f̃(t̃)');

  const uid = $props.id();
  const H = 240;
  const M = { l: 40, r: 18, b: 50 }; // room for the f(t), tick and window labels
  let width = $state(0);
  const W = $derived(Math.max(300, width));

  const finiteRoots = $derived(roots.filter(Number.isFinite).sort((p, q) => p - q));
  const vertex = $derived(a !== 0 ? -b / (2 * a) : NaN);
  const dom = $derived(
    ftDomain(finiteRoots.length > 0 ? finiteRoots : [vertex], [
      tMin,
      tMax,
      ...(tProbe !== undefined ? [tProbe] : []),
    ]),
  );
  const samples = $derived(ftSamples(a, b, c, finiteRoots, dom, 200));
  const yr = $derived(ftYRange(samples));

  const x0 = M.l;
  const x1 = $derived(W - M.r);
  const inDom = (t: number): boolean => t >= dom.lo && t <= dom.hi;
  /** Rough width of a 13 px label, to keep labels inside the plot's width. */
  const textWidth = (text: string): number => text.length * 7.2;

  /** Context values outside the drawn range, shown as arrows at the frame's edge. */
  const offScale = $derived.by(() => {
    const left: string[] = [];
    const right: string[] = [];
    const add = (t: number, name: string): void => {
      if (Number.isNaN(t) || inDom(t)) return;
      if (t === Infinity) return; // tMax = ∞ has its own arrow on the window
      (t < dom.lo ? left : right).push(`${name} = ${formatNum(t, 6)}`);
    };
    add(tMin, 'tMin');
    add(tMax, 'tMax');
    if (tProbe !== undefined) add(tProbe, 'probe');
    for (const [i, r] of finiteRoots.entries()) add(r, i === 0 ? 't₀' : 't₁');
    const leftText = left.join(', ');
    const rightText = right.join(', ');
    // Both on one row unless they would run into each other; then the right one goes below.
    const crowded =
      leftText !== '' && rightText !== '' && textWidth(leftText + rightText) + 150 > x1 - x0;
    const rows = crowded ? 2 : leftText || rightText ? 1 : 0;
    return { left: leftText, right: rightText, crowded, rows };
  });

  // The top margin holds only the off-scale rows, so without them the frame starts near the
  // top; H stays fixed so that the page below does not move when a row comes or goes.
  const y0 = $derived(offScale.rows === 0 ? 10 : offScale.rows === 1 ? 24 : 40);
  const y1 = H - M.b;
  /** Screen x of t; values far outside are pinned a little past the frame (they get clipped). */
  function xs(t: number): number {
    const u = unlerp(dom.lo, dom.hi, t);
    return lerp(x0, x1, Math.max(-0.5, Math.min(1.5, u)));
  }
  function ys(g: number): number {
    const u = unlerp(yr.lo, yr.hi, g);
    return lerp(y1, y0, Math.max(-2, Math.min(3, u)));
  }
  /** x and anchor for a label next to x, preferring `side`, flipped or pinned to stay inside. */
  function placeLabel(x: number, text: string, side: number): { x: number; anchor: string } {
    const w = textWidth(text);
    if (side < 0 && x - 8 - w < 2) side = 1;
    if (side > 0 && x + 8 + w > W - 2) side = x - 8 - w >= 2 ? -1 : 0;
    if (side < 0) return { x: x - 8, anchor: 'end' };
    if (side > 0) return { x: x + 8, anchor: 'start' };
    return { x: Math.min(W - 2 - w / 2, Math.max(2 + w / 2, x)), anchor: 'middle' };
  }

  const path = $derived(
    samples.map(([t, g], i) => `${i ? 'L' : 'M'}${xs(t).toFixed(2)} ${ys(g).toFixed(2)}`).join(''),
  );
  const zeroY = $derived(ys(0));

  const rootLabels = $derived.by(() => {
    if (finiteRoots.length === 0) return [];
    const r0 = finiteRoots[0] as number;
    const r1 = finiteRoots[1] ?? r0;
    const [l0, l1] = formatDistinct([r0, r1]);
    if (r0 === r1)
      return [{ t: r0, text: `${tv}₀ = ${tv}₁ = ${l0}`, chosen: chosen === r0, side: 0 }];
    return [
      { t: r0, text: `${tv}₀ = ${l0}`, chosen: chosen === r0, side: -1 },
      { t: r1, text: `${tv}₁ = ${l1}`, chosen: chosen === r1, side: 1 },
    ];
  });

  /** Root labels beside their points; when the two would overlap, t₁'s goes under the axis. */
  const rootPlaced = $derived.by(() => {
    const yAbove = Math.max(y0 + 12, zeroY - 12);
    const boxes = rootLabels.map((r) => {
      const label = r.text + (r.chosen ? ' (chosen)' : '');
      const at = placeLabel(xs(r.t), label, r.side);
      const w = textWidth(label);
      const left = at.anchor === 'end' ? at.x - w : at.anchor === 'middle' ? at.x - w / 2 : at.x;
      return { ...r, label, x: at.x, anchor: at.anchor, left, right: left + w, y: yAbove };
    });
    const [p, q] = boxes;
    if (p && q && p.left < q.right + 6 && q.left < p.right + 6)
      q.y = zeroY + 22 < y1 ? zeroY + 22 : Math.max(y0 + 12, yAbove - 16);
    return boxes;
  });

  const win = $derived.by(() => {
    const lo = Math.max(tMin, dom.lo);
    const hi = Math.min(tMax, dom.hi);
    return lo <= hi ? { x: xs(lo), w: Math.max(1.5, xs(hi) - xs(lo)) } : null;
  });

  const ticks = $derived.by(() => {
    const n = Math.max(2, Math.floor((x1 - x0) / 80));
    const span = dom.hi - dom.lo;
    const ts = niceTicks(dom.lo, dom.hi, n);
    if (!(span > 0) || !Number.isFinite(span) || ts.length === 0)
      return [
        { t: dom.lo, text: formatNum(dom.lo) },
        { t: dom.hi, text: formatNum(dom.hi) },
      ];
    const labels = formatTicks(ts, niceStep(span, n));
    return ts.map((t, i) => ({ t, text: labels[i] ?? '' }));
  });

  const probe = $derived.by(() => {
    if (tProbe === undefined || !inDom(tProbe)) return null;
    const g = ftShape(a, b, c, finiteRoots, dom)(tProbe);
    return { x: xs(tProbe), y: ys(g), text: `probe ${tv} = ${formatNum(tProbe, 4)}` };
  });

  const description = $derived.by(() => {
    const coef =
      scaledBy === undefined
        ? `f(t) = a t² + b t + c with a = ${formatNum(a, 6)}, b = ${formatNum(b, 6)}, c = ${formatNum(c, 6)}`
        : `the scaled problem f̃(t̃) = ã t̃² + b̃ t̃ + c̃, where t = 2^${scaledBy}·t̃, with ã = ${formatNum(a, 6)}, b̃ = ${formatNum(b, 6)}, c̃ = ${formatNum(c, 6)}`;
    const rs =
      rootLabels.length === 0
        ? 'no real roots: the curve stays above the t axis'
        : rootLabels.map((r) => r.text + (r.chosen ? ' (chosen)' : '')).join(', ');
    const w = `window from ${formatNum(tMin, 6)} to ${formatNum(tMax, 6)}`;
    const ch =
      chosen === null
        ? 'no root is in the window'
        : `the chosen root is ${tv} = ${formatNum(chosen, 6)}`;
    return `Plot of ${coef}; ${rs}; ${w}; ${ch}.`;
  });
</script>

<div class="ftplot" bind:clientWidth={width} use:paletteVars {@attach held.track}>
  {#if width > 0}
    <svg role="img" aria-label={description} width={W} height={H} viewBox="0 0 {W} {H}">
      <defs>
        <clipPath id="{uid}-clip">
          <rect x={x0} y={y0} width={x1 - x0} height={y1 - y0} />
        </clipPath>
      </defs>
      {#if win}
        <rect class="window" x={win.x} y={y0} width={win.w} height={y1 - y0} />
        {#if inDom(tMin)}
          <line class="edge" x1={xs(tMin)} x2={xs(tMin)} y1={y0} y2={y1} />
          <text class="small halo" x={xs(tMin)} y={y1 + 36} text-anchor="middle">tMin</text>
        {/if}
        {#if inDom(tMax)}
          <line class="edge" x1={xs(tMax)} x2={xs(tMax)} y1={y0} y2={y1} />
          <text class="small halo" x={xs(tMax)} y={y1 + 36} text-anchor="middle">tMax</text>
        {:else if tMax === Infinity}
          <text class="small halo" x={x1 - 4} y={y1 + 36} text-anchor="end">tMax = ∞ →</text>
        {/if}
      {/if}
      <rect class="frame" x={x0} y={y0} width={x1 - x0} height={y1 - y0} />
      {#if zeroY >= y0 && zeroY <= y1}
        <line class="zero" x1={x0} x2={x1} y1={zeroY} y2={zeroY} />
        <text class="small" x={x0 - 6} y={zeroY + 4} text-anchor="end">0</text>
      {/if}
      <text class="axis-name" x={x0 - 6} y={y0 + 10} text-anchor="end">{fv}</text>
      <text class="axis-name" x={x1 + 5} y={y1 + 18}>{tv}</text>
      {#each ticks as tk, i (i)}
        <line class="tick" x1={xs(tk.t)} x2={xs(tk.t)} {y1} y2={y1 + 5} />
        {@const at = placeLabel(xs(tk.t), tk.text, 0)}
        <text class="small" x={at.x} y={y1 + 18} text-anchor={at.anchor}>{tk.text}</text>
      {/each}
      <path class="curve" d={path} clip-path="url(#{uid}-clip)" />
      {#if probe}
        <line class="probe" x1={probe.x} x2={probe.x} y1={y0} y2={y1} />
        <circle class="probe-dot" cx={probe.x} cy={Math.max(y0, Math.min(y1, probe.y))} r="4" />
        {@const at = placeLabel(probe.x, probe.text, 0)}
        <text class="small halo" x={at.x} y={y0 + 12} text-anchor={at.anchor}>{probe.text}</text>
      {/if}
      {#each rootPlaced as r, i (i)}
        {#if inDom(r.t)}
          <circle
            class={r.chosen ? 'root chosen' : 'root'}
            cx={xs(r.t)}
            cy={zeroY}
            r={r.chosen ? 6.5 : 4.5}
          />
          <text
            class={r.chosen ? 'root-label halo strong' : 'root-label halo'}
            x={r.x}
            y={r.y}
            text-anchor={r.anchor}
          >
            {r.label}
          </text>
        {/if}
      {/each}
      {#if offScale.left}
        <text class="small halo off" x={x0} y="14">← {offScale.left} (off scale)</text>
      {/if}
      {#if offScale.right}
        <text class="small halo off" x={x1} y={offScale.crowded ? 30 : 14} text-anchor="end">
          {offScale.right} (off scale) →
        </text>
      {/if}
    </svg>
  {/if}
</div>

<style>
  .ftplot {
    width: 100%;
    min-height: 240px;
    font:
      12px/1.2 system-ui,
      sans-serif;
  }
  svg {
    display: block;
    overflow: visible;
  }
  .frame {
    fill: none;
    stroke: #767676;
    stroke-width: 1;
  }
  .window {
    fill: var(--c-t);
    fill-opacity: 0.1;
  }
  .edge {
    stroke: var(--c-t);
    stroke-width: 1.5;
    stroke-dasharray: 4 3;
  }
  .zero {
    stroke: var(--c-ray);
    stroke-width: 1.2;
  }
  .tick {
    stroke: var(--c-ray);
  }
  .curve {
    fill: none;
    stroke: var(--c-O);
    stroke-width: 2.2;
  }
  .probe {
    stroke: var(--c-D);
    stroke-width: 1.2;
    stroke-dasharray: 3 3;
  }
  .probe-dot {
    fill: var(--c-D);
  }
  .root {
    fill: #ffffff;
    stroke: var(--c-t);
    stroke-width: 2;
  }
  .root.chosen {
    fill: var(--c-t);
    stroke: var(--c-O);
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
  .root-label {
    fill: var(--c-t);
    font-size: 13px;
  }
  .strong {
    font-weight: 700;
  }
  .off {
    fill: #555555;
  }
  .halo {
    paint-order: stroke;
    stroke: #ffffff;
    stroke-width: 3px;
    stroke-linejoin: round;
  }
</style>
