<script lang="ts">
  // The 3D view of one section: a pure display of `model` whose handles only `propose` values.
  // three.js objects live in a plain SceneRenderer (never in Svelte state), rendered on demand.
  import { onMount, tick, untrack } from 'svelte';
  import type { Propose, V3, ViewModel } from './types';
  import { SceneRenderer } from './scene3d/SceneRenderer';
  import { LabelLayer } from './scene3d/labels';
  import { caseColour, caseStyle, paletteVars } from './palette';
  import {
    add,
    currentValue,
    dragValue,
    keyMove,
    keyValue,
    len,
    onDragPlane,
    pickNearest,
    roundToStep,
    stepsFor,
    sub,
    type Handle,
    type HandleId,
  } from './geom';
  import { formatNum } from './format';

  let { model, propose, label }: { model: ViewModel; propose: Propose; label: string } = $props();

  const uid = $props.id();
  let view: HTMLDivElement | undefined = $state();
  let canvas: HTMLCanvasElement | undefined = $state();
  let overlay: HTMLDivElement | undefined = $state();
  let caption: HTMLParagraphElement | undefined = $state();
  let status: 'starting' | 'ok' | 'no-webgl' | 'lost' = $state('starting');
  let announcement = $state('');
  let selectedId: HandleId | null = $state(null);

  // Plain (non-reactive) holders: three.js objects must never become deep proxies.
  let sr: SceneRenderer | null = null;
  let layer: LabelLayer | null = null;
  // Drag geometry is in the renderer's view units (a handle's point, the pointer's ray); only
  // the proposed value goes back to world units (sr.toWorld).
  let drag: {
    handle: Handle;
    pointerId: number;
    planePoint: V3;
    planeNormal: V3;
    offset: V3;
  } | null = null;

  const hasHit = $derived(model.markers.some((m) => m.kind === 'hit'));
  const style = $derived(caseStyle(model.caseName, hasHit, model.kind));
  const captionText = $derived(model.caseLabel ?? model.caseName.replace(/-/g, ' '));

  onMount(() => {
    if (!canvas || !overlay || !view) return;
    const el = view;
    const layerRoot = overlay;
    try {
      sr = new SceneRenderer(canvas, (r) => layer?.place(r));
    } catch {
      status = 'no-webgl';
      return;
    }
    const s = sr;
    layer = new LabelLayer(layerRoot);
    status = 'ok';
    const lost = (e: Event): void => {
      e.preventDefault(); // lets the browser restore the context later
      s.setContextLost(true);
      layerRoot.hidden = true; // labels of a picture that is gone would float over nothing
      status = 'lost';
    };
    const restored = (): void => {
      s.setContextLost(false);
      layerRoot.hidden = false;
      status = 'ok';
    };
    canvas.addEventListener('webglcontextlost', lost);
    canvas.addEventListener('webglcontextrestored', restored);
    const resize = (): void => {
      // The padding box (inside the border) is what the canvas and the label overlay fill. Read
      // here (after layout, from the observer) so placing labels each frame reads no layout.
      const w = el.clientWidth;
      const h = el.clientHeight;
      layer?.setSize(w, h);
      s.setSize(w, h, window.devicePixelRatio || 1);
    };
    const ro = new ResizeObserver(resize);
    ro.observe(el);
    // A zoom or a move to another screen changes the pixel ratio without resizing anything.
    let mq: MediaQueryList | null = null;
    const watchDpr = (): void => {
      mq?.removeEventListener('change', onDpr);
      mq = window.matchMedia(`(resolution: ${window.devicePixelRatio || 1}dppx)`);
      mq.addEventListener('change', onDpr);
    };
    const onDpr = (): void => {
      resize();
      watchDpr();
    };
    watchDpr();
    el.addEventListener('pointerdown', onPointerDown, { capture: true });
    el.addEventListener('pointermove', onPointerMove);
    el.addEventListener('pointerup', endDrag);
    el.addEventListener('pointercancel', endDrag);
    el.addEventListener('pointerleave', onPointerLeave);
    el.addEventListener('keydown', onKeyDown);
    resize();
    s.setModel(untrack(() => model));
    return () => {
      ro.disconnect();
      mq?.removeEventListener('change', onDpr);
      el.removeEventListener('pointerdown', onPointerDown, { capture: true });
      el.removeEventListener('pointermove', onPointerMove);
      el.removeEventListener('pointerup', endDrag);
      el.removeEventListener('pointercancel', endDrag);
      el.removeEventListener('pointerleave', onPointerLeave);
      el.removeEventListener('keydown', onKeyDown);
      canvas?.removeEventListener('webglcontextlost', lost);
      canvas?.removeEventListener('webglcontextrestored', restored);
      layer?.clear();
      s.dispose();
      sr = null;
      layer = null;
    };
  });

  $effect(() => {
    // Every caller derives a new plain model per change: the prop itself is the dependency, and
    // the renderer gets it as it is (a deep copy of it cost ~0.3 ms an input).
    const m = model;
    untrack(() => sr?.setModel(m, { keepCamera: drag !== null }));
  });

  $effect(() => {
    if (caption) caption.style.setProperty('--case-colour', caseColour(style));
  });

  function local(e: PointerEvent): { x: number; y: number } {
    const r = (canvas ?? view)!.getBoundingClientRect();
    return { x: e.clientX - r.left, y: e.clientY - r.top };
  }

  function pick(x: number, y: number, radius: number): Handle | null {
    if (!sr) return null;
    const s = sr;
    const i = pickNearest(
      s.handles.map((h) => s.project(h.point)),
      x,
      y,
      radius,
    );
    return i >= 0 ? (s.handles[i] ?? null) : null;
  }

  function onPointerDown(e: PointerEvent): void {
    if (!sr || status !== 'ok' || (e.pointerType === 'mouse' && e.button !== 0)) return;
    const { x, y } = local(e);
    const h = pick(x, y, e.pointerType === 'mouse' ? 16 : 28);
    if (!h) return;
    // Keep OrbitControls (listening on the canvas, below us) from starting an orbit.
    e.stopPropagation();
    e.preventDefault();
    const { eye, dir } = sr.pointerRay(x, y);
    const planeNormal = sr.cameraAxes().forward;
    const grab = onDragPlane(eye, dir, h.point, planeNormal);
    drag = {
      handle: h,
      pointerId: e.pointerId,
      planePoint: h.point,
      planeNormal,
      offset: grab ? sub(h.point, grab) : { x: 0, y: 0, z: 0 },
    };
    view?.setPointerCapture(e.pointerId);
    view?.classList.add('dragging');
    sr.setOrbit(false);
    select(h.id, false);
    view?.focus({ preventScroll: true });
  }

  function onPointerMove(e: PointerEvent): void {
    if (!sr) return;
    const { x, y } = local(e);
    if (drag && e.pointerId === drag.pointerId) {
      const { eye, dir } = sr.pointerRay(x, y);
      const h = drag.handle;
      const { fine } = stepsFor(sr.sceneBounds);
      const m = untrack(() => model);
      if (h.id === 'probe') {
        const t = sr.probeT(x, y);
        const dl = len(m.direction);
        if (t !== null && dl > 0) propose('tProbe', roundToStep(t, fine / dl));
        return;
      }
      const hit = onDragPlane(eye, dir, drag.planePoint, drag.planeNormal);
      if (!hit) return;
      const value = dragValue(h, sr.toWorld(add(hit, drag.offset)), m, fine);
      if (value !== null) propose(h.path, value);
      return;
    }
    if (!drag && e.pointerType === 'mouse') {
      const h = pick(x, y, 16);
      const id = h?.id ?? null;
      if (id !== sr.hovered) {
        sr.hovered = id;
        view?.classList.toggle('over-handle', id !== null);
        sr.requestRender();
      }
    }
  }

  function endDrag(e: PointerEvent): void {
    if (!drag || e.pointerId !== drag.pointerId) return;
    if (view?.hasPointerCapture(e.pointerId)) view.releasePointerCapture(e.pointerId);
    drag = null;
    view?.classList.remove('dragging');
    if (sr) {
      sr.setOrbit(true);
      sr.requestRender();
    }
  }

  function onPointerLeave(): void {
    if (sr && sr.hovered && !drag) {
      sr.hovered = null;
      view?.classList.remove('over-handle');
      sr.requestRender();
    }
  }

  function valueText(h: Handle, m: ViewModel): string {
    const v = currentValue(h, m);
    if (v === null) return '';
    if (typeof v === 'number') return h.id === 'probe' ? `t = ${formatNum(v, 6)}` : formatNum(v, 6);
    return `(${formatNum(v.x, 6)}, ${formatNum(v.y, 6)}, ${formatNum(v.z, 6)})`;
  }

  function keysHelp(h: Handle): string {
    if (h.id === 'r' || h.id === 'probe') return 'Arrow keys change it, Shift for fine steps.';
    return 'Left and Right move x, Up and Down move y, Page Up and Page Down move z, Shift for fine steps.';
  }

  function select(id: HandleId | null, speak = true): void {
    selectedId = id;
    if (sr) {
      sr.selected = id;
      sr.requestRender();
    }
    if (!speak) return;
    const h = sr?.handles.find((k) => k.id === id);
    announcement = h
      ? `Selected ${h.name}: ${valueText(
          h,
          untrack(() => model),
        )}. ${keysHelp(h)}`
      : 'No handle selected.';
  }

  async function onKeyDown(e: KeyboardEvent): Promise<void> {
    if (!sr || status !== 'ok') return;
    const handles = sr.handles;
    const idx = handles.findIndex((h) => h.id === selectedId);
    if (e.key === 'Tab') {
      // Tab walks through the handles, then leaves the view: focus is never trapped.
      const next = e.shiftKey ? (idx < 0 ? -1 : idx - 1) : idx + 1;
      if (next >= 0 && next < handles.length) {
        e.preventDefault();
        select(handles[next]!.id);
      } else if (idx >= 0) {
        if (e.shiftKey) e.preventDefault();
        select(null, false);
      }
      return;
    }
    if (e.key === 'Escape') {
      if (idx >= 0) select(null);
      return;
    }
    if (e.key === 'Home') {
      e.preventDefault();
      sr.resetView();
      announcement = 'View reset.';
      return;
    }
    const move = keyMove(e.key);
    if (!move) return;
    e.preventDefault();
    const h = handles[idx];
    if (!h) {
      if (handles[0]) select(handles[0].id);
      return;
    }
    const m = untrack(() => model);
    const cur = currentValue(h, m);
    if (cur === null) return;
    const { coarse, fine } = stepsFor(sr.sceneBounds);
    let step = e.shiftKey ? fine : coarse;
    if (h.id === 'probe') step /= len(m.direction) || 1;
    // A number (radius, t) goes up with → and ↑ and down with ← and ↓.
    const numMove = move.axis === 'y' || move.axis === 'z' ? { ...move, axis: 'x' as const } : move;
    propose(h.path, keyValue(cur, typeof cur === 'number' ? numMove : move, step));
    await tick();
    const now = sr?.handles.find((k) => k.id === h.id);
    if (now)
      announcement = `${now.label} ${valueText(
        now,
        untrack(() => model),
      )}`;
  }

  function resetView(): void {
    sr?.resetView();
  }
</script>

<div class="scene3d" use:paletteVars>
  {#if status === 'no-webgl'}
    <div class="notice standalone" role="note">
      The 3D view needs WebGL 2, which this browser does not provide (or has turned off). Every
      derivation, number and plot on the page works without it.
    </div>
  {:else}
    <!-- role="application": arrow keys drive the handles, so screen readers pass keys through -->
    <!-- svelte-ignore a11y_no_noninteractive_tabindex -->
    <div
      class="view case-{style}"
      bind:this={view}
      tabindex="0"
      role="application"
      aria-label={label}
      aria-describedby="{uid}-help"
    >
      <canvas class="canvas" bind:this={canvas}></canvas>
      <div class="overlay" bind:this={overlay} aria-hidden="true"></div>
      {#if status === 'lost'}
        <div class="notice" role="status">
          The 3D view lost its graphics context. It comes back by itself when the browser restores
          it; the numbers on the page are unaffected.
        </div>
      {/if}
    </div>
  {/if}
  <div class="caption">
    <p class="case" bind:this={caption}>
      <span class="swatch" aria-hidden="true"></span>
      <span class="case-name">Case: {captionText}</span>
    </p>
    {#if status !== 'no-webgl'}
      <p class="help" id="{uid}-help">
        Drag a coloured handle to move it; drag elsewhere to orbit, scroll or pinch to zoom.
        Keyboard: Tab picks a handle, arrow keys move it (x, y), Page Up/Down move z, Shift for fine
        steps, Home resets the view.
      </p>
      <button type="button" class="reset" onclick={resetView}>Reset view</button>
    {/if}
  </div>
  <p class="visually-hidden" aria-live="polite">{announcement}</p>
</div>

<style>
  .scene3d {
    margin: 0;
    display: flex;
    flex-direction: column;
    gap: 0.4rem;
  }
  .view {
    position: relative;
    width: 100%;
    aspect-ratio: 1 / 1;
    max-height: 72vh;
    border: 2px solid #d6d6d6;
    border-radius: 6px;
    overflow: hidden;
    background: #ffffff;
    outline-offset: 2px;
    /* Its size comes from the width and aspect ratio alone: labels moving every frame lay out
       and repaint only inside the view. */
    contain: strict;
  }
  @media (min-width: 600px) {
    .view {
      aspect-ratio: 4 / 3;
    }
  }
  @media (min-width: 1200px) {
    .view {
      aspect-ratio: 16 / 10;
    }
  }
  .view:focus-visible {
    outline: 3px solid var(--c-D);
  }
  .view.case-hit {
    border-color: var(--c-hit);
  }
  .view.case-miss {
    border-color: var(--c-miss);
  }
  .view.case-degenerate {
    border-color: var(--c-degenerate);
  }
  .view.case-neutral {
    border-color: #767676;
  }
  .view.over-handle {
    cursor: grab;
  }
  .view.dragging {
    cursor: grabbing;
  }
  .canvas {
    position: absolute;
    inset: 0;
    width: 100%;
    height: 100%;
    display: block;
    touch-action: none;
  }
  .overlay {
    position: absolute;
    inset: 0;
    pointer-events: none;
    overflow: hidden;
    font:
      12px/1.2 system-ui,
      sans-serif;
  }
  .overlay :global(.label) {
    position: absolute;
    left: 0;
    top: 0;
    white-space: nowrap;
    padding: 1px 4px;
    border-radius: 3px;
    background: rgba(255, 255, 255, 0.94);
  }
  .overlay :global(.label-handle) {
    font-weight: 700;
    font-size: 14px;
  }
  .overlay :global(.label-marker) {
    font-weight: 600;
  }
  .overlay :global(.label-tick) {
    font-size: 11px;
  }
  .overlay :global(.label-note) {
    font-style: italic;
  }
  .notice {
    position: absolute;
    inset: auto 1rem 1rem 1rem;
    padding: 0.6rem 0.8rem;
    background: #fff8e1;
    color: #3b2a00;
    border: 1px solid #7a5200;
    border-radius: 4px;
  }
  .notice.standalone {
    position: static;
  }
  .caption {
    display: flex;
    flex-wrap: wrap;
    align-items: baseline;
    gap: 0.3rem 1rem;
    font-size: 0.9rem;
  }
  .case {
    margin: 0;
    font-weight: 700;
    color: var(--case-colour, #222222);
  }
  .swatch {
    display: inline-block;
    width: 0.8em;
    height: 0.8em;
    margin-right: 0.3em;
    border-radius: 50%;
    background: var(--case-colour, #222222);
  }
  .help {
    margin: 0;
    flex: 1 1 20rem;
    color: #444444;
  }
  .reset {
    font: inherit;
    padding: 0.25rem 0.7rem;
    border: 1px solid #555555;
    border-radius: 4px;
    background: #ffffff;
    color: #222222;
    cursor: pointer;
  }
  .reset:focus-visible {
    outline: 3px solid var(--c-D);
  }
</style>
