<!--
  The ray-traced preview: one primary ray per pixel through the scene, traced by
  ports/glsl/rayhit.glsl in a WebGL2 full-screen pass (or by the library in Web Workers where
  WebGL2 is missing or its context is lost for good). Renders on demand, only when the scene,
  the options or the size change. Clicking a pixel (or moving the keyboard cursor and pressing
  Enter) proposes that pixel's primary ray as the scene's ray, through the validated setter.
-->
<script lang="ts">
  import { onMount, untrack } from 'svelte';
  import type { Propose } from './types';
  import {
    cameraForScene,
    pixelAt,
    pixelBasis,
    rayThroughPixel,
    type Camera,
    type PixelBasis,
    type PixelRay,
  } from './preview/camera';
  import {
    DEFAULT_OPTIONS,
    frameFor,
    type Frame,
    type PreviewOptions,
    type PreviewSceneInput,
  } from './preview/frame';
  import { createContext, GpuRenderer, type DataImage } from './preview/gpu';
  import { CpuRenderer, type CpuImage } from './preview/cpuRenderer';
  import { attachProbe, type PreviewProbe } from './preview/probe';

  interface Props {
    /** The scene (plain data from the store). */
    scene: PreviewSceneInput & { readonly ray: PixelRay };
    /** The validated setter: a picked pixel proposes ray.origin and ray.direction. */
    propose?: Propose;
    options?: PreviewOptions;
    /** The camera; by default the 3D views' framing of the scene's sphere (cameraForScene). */
    camera?: Camera;
    /** Device-pixel-ratio cap: sharp on HiDPI, bounded cost. */
    maxDpr?: number;
    /** Cap on the image's pixel count (the DPR is lowered to fit): bounded cost on big screens. */
    maxPixels?: number;
    /** Web Workers for the CPU path; by default 2, or 1 where there are only 2 cores (the page
     * itself needs one). */
    workers?: number;
    /** Accessible name of the image. */
    label?: string;
  }

  let {
    scene,
    propose,
    options = DEFAULT_OPTIONS,
    camera,
    maxDpr = 2,
    maxPixels = 1_500_000,
    workers = typeof navigator !== 'undefined' && (navigator.hardwareConcurrency || 2) <= 2 ? 1 : 2,
    label = 'Ray-traced preview of the scene',
  }: Props = $props();

  /** How long a lost context may stay lost before the CPU path takes over. */
  const RESTORE_WAIT_MS = 1500;

  let wrap: HTMLDivElement;
  let glCanvas: HTMLCanvasElement;
  let cpuCanvas: HTMLCanvasElement;
  let cssW = $state(0);
  let cssH = $state(0);
  let dpr = $state(1);
  let path = $state<'starting' | 'gpu' | 'gpu-lost' | 'cpu'>('starting');
  let why = $state('');
  let cpuPass = $state<'coarse' | 'full' | null>(null);
  let frameError = $state<string | null>(null);
  /** The keyboard/pointer cursor, in image pixels (GL order), and the pixel last picked. */
  let cursor = $state<{ col: number; row: number } | null>(null);
  let picked = $state.raw<{ col: number; row: number; ray: PixelRay } | null>(null);
  let announce = $state('');

  let gpu: GpuRenderer | null = null;
  let cpu: CpuRenderer | null = null;
  let lostTimer: ReturnType<typeof setTimeout> | undefined;
  let raf = 0;
  let renders = 0;
  /** When the first image's draw was submitted, and when it was finished (GPU fence or CPU). */
  let firstSubmitMs: number | null = null;
  let firstImageMs: number | null = null;
  let lastCpu: CpuImage | null = null;
  let lastCpuFrame: Frame | null = null;
  let cpuWaiters: ((img: CpuImage) => void)[] = [];
  /** CPU renderers the probe's renderCpu keeps, by worker count (disposed with the view). */
  const benchRenderers: Partial<Record<number, CpuRenderer>> = {};
  /** The CPU passes drawn so far, in order (the tests check coarse comes first). */
  const cpuPasses: ('coarse' | 'full')[] = [];

  // The DPR in use: the device's, capped by maxDpr and by the pixel budget.
  const scale = $derived(
    cssW > 0 && cssH > 0 ? Math.min(dpr, Math.sqrt(maxPixels / (cssW * cssH))) : dpr,
  );
  const width = $derived(Math.max(1, Math.round(cssW * scale)));
  const height = $derived(Math.max(1, Math.round(cssH * scale)));
  // Framed on what is drawn: the sphere, or the ellipsoid (M's translation, its largest scale).
  const view: Camera = $derived(
    camera ??
      cameraForScene(
        options.shape === 'ellipsoid'
          ? {
              sphere: {
                center: scene.transform.translate,
                radius: Math.max(
                  Math.abs(scene.transform.scale.x),
                  Math.abs(scene.transform.scale.y),
                  Math.abs(scene.transform.scale.z),
                  1e-6,
                ),
              },
            }
          : scene,
      ),
  );
  const basis: PixelBasis = $derived(pixelBasis(view, width, height));
  // The image depends on the sphere, the plane, the matrix, the options and the pixel basis,
  // not on the ray (picking a pixel changes the ray): only these parts rebuild the frame.
  const sceneKey = $derived(
    JSON.stringify([scene.sphere, scene.plane, scene.transform, options, basis]),
  );
  const built = $derived.by(() => {
    void sceneKey;
    return untrack(() => frameFor(scene, basis, options));
  });
  const frame: Frame = $derived(built.frame);

  const notice = $derived(
    path === 'gpu'
      ? `WebGL2: ports/glsl/rayhit.glsl on the GPU, ${width}×${height} px.`
      : path === 'gpu-lost'
        ? 'The WebGL context was lost; waiting for the browser to restore it…'
        : path === 'cpu'
          ? `CPU fallback (${why}): the library's batch kernels in ${workers} Web Worker${workers === 1 ? '' : 's'}${cpuPass === 'coarse' ? ', coarse pass (1 ray per 8×8 block)…' : cpuPass === 'full' ? `, ${width}×${height} px.` : '…'}`
          : 'Starting…',
  );

  // The marker shows while the scene's ray is the primary ray of the picked pixel (the camera
  // or the size may have changed since, or the ray been edited).
  const markerOn = $derived.by(() => {
    if (picked === null || picked.col >= width || picked.row >= height) return false;
    const now = rayThroughPixel(basis, picked.col, picked.row);
    return sameVec(scene.ray.origin, now.origin) && sameVec(scene.ray.direction, now.direction);
  });

  function sameVec(a: PixelRay['origin'], b: PixelRay['origin']): boolean {
    return a.x === b.x && a.y === b.y && a.z === b.z;
  }

  function cssOf(p: { col: number; row: number }): { left: number; top: number } {
    return {
      left: ((p.col + 0.5) / width) * cssW,
      top: ((height - 1 - p.row + 0.5) / height) * cssH,
    };
  }

  function schedule(): void {
    if (raf) return;
    raf = requestAnimationFrame(() => {
      raf = 0;
      draw();
    });
  }

  /** The GL canvas's drawing buffer at the frame's size (a resize clears it). */
  function sizeGlCanvas(f: Frame): void {
    if (glCanvas.width !== f.basis.width) glCanvas.width = f.basis.width;
    if (glCanvas.height !== f.basis.height) glCanvas.height = f.basis.height;
  }

  function draw(): void {
    if (cssW === 0 || cssH === 0) return;
    frameError = built.error;
    if (path === 'gpu' && gpu) {
      sizeGlCanvas(frame);
      try {
        gpu.render(frame);
      } catch (err) {
        // A program for these options did not compile here: draw this scene on the CPU.
        gpu = null;
        useCpu(err instanceof Error ? err.message : 'the shader did not compile');
        return;
      }
      renders++;
      if (firstSubmitMs === null) {
        firstSubmitMs = performance.now();
        void gpu.whenFinished().then((t) => {
          firstImageMs ??= t;
        });
      }
    } else if (path === 'cpu') {
      drawCpu();
    }
  }

  function drawCpu(): void {
    if (!cpu) cpu = new CpuRenderer(workers);
    const f = frame;
    cpu.render(
      f,
      (img, pass) => {
        cpuPass = pass;
        cpuPasses.push(pass);
        if (cpuCanvas.width !== img.width) cpuCanvas.width = img.width;
        if (cpuCanvas.height !== img.height) cpuCanvas.height = img.height;
        const ctx = cpuCanvas.getContext('2d');
        if (!ctx) return;
        const out = new ImageData(img.width, img.height);
        const rowBytes = img.width * 4;
        // GL order (row 0 at the bottom) to canvas order (row 0 at the top).
        for (let y = 0; y < img.height; y++) {
          out.data.set(
            img.rgba.subarray(y * rowBytes, (y + 1) * rowBytes),
            (img.height - 1 - y) * rowBytes,
          );
        }
        ctx.putImageData(out, 0, 0);
        renders++;
        firstSubmitMs ??= performance.now();
        firstImageMs ??= performance.now();
        if (pass === 'full') {
          lastCpu = img;
          lastCpuFrame = f;
          const waiting = cpuWaiters;
          cpuWaiters = [];
          for (const w of waiting) w(img);
        }
      },
      (message) => {
        why = message;
      },
    );
  }

  function useCpu(reason: string): void {
    why = reason;
    path = 'cpu';
    lastCpu = null;
    lastCpuFrame = null;
    schedule();
  }

  function startGpu(): boolean {
    const gl = createContext(glCanvas);
    if (!gl) return false;
    try {
      gpu = new GpuRenderer(gl);
    } catch (err) {
      gpu = null;
      useCpu(err instanceof Error ? err.message : 'the shader did not compile');
      return true;
    }
    path = 'gpu';
    return true;
  }

  function onLost(e: Event): void {
    // preventDefault tells the browser we will handle a restore.
    e.preventDefault();
    gpu = null;
    path = 'gpu-lost';
    clearTimeout(lostTimer);
    lostTimer = setTimeout(() => {
      if (path === 'gpu-lost') useCpu('the WebGL context was lost and not restored');
    }, RESTORE_WAIT_MS);
  }

  function onRestored(): void {
    clearTimeout(lostTimer);
    cpu?.cancel();
    const gl = glCanvas.getContext('webgl2');
    if (!gl) {
      useCpu('the WebGL context could not be restored');
      return;
    }
    try {
      gpu = new GpuRenderer(gl);
      path = 'gpu';
      cpuPass = null;
      schedule();
    } catch (err) {
      useCpu(err instanceof Error ? err.message : 'the shader did not compile after restore');
    }
  }

  /** Proposes the primary ray of pixel (col, row) as the scene's ray. */
  function pick(col: number, row: number): void {
    const ray = rayThroughPixel(basis, col, row);
    cursor = { col, row };
    if (!propose) return;
    propose('ray.origin', ray.origin);
    propose('ray.direction', ray.direction);
    picked = { col, row, ray };
    announce = `Pixel column ${col + 1}, row ${height - row} of ${width}×${height} is now the ray.`;
  }

  function onPointer(e: MouseEvent): void {
    const r = glCanvas.getBoundingClientRect();
    const p = pixelAt(basis, e.clientX - r.left, e.clientY - r.top, r.width, r.height);
    pick(p.col, p.row);
  }

  function onKey(e: KeyboardEvent): void {
    const stepCss = e.shiftKey ? 24 : 4;
    const step = Math.max(1, Math.round(stepCss * scale));
    const c = cursor ?? { col: Math.floor(width / 2), row: Math.floor(height / 2) };
    let next: { col: number; row: number };
    if (e.key === 'ArrowLeft') next = { col: c.col - step, row: c.row };
    else if (e.key === 'ArrowRight') next = { col: c.col + step, row: c.row };
    else if (e.key === 'ArrowUp') next = { col: c.col, row: c.row + step };
    else if (e.key === 'ArrowDown') next = { col: c.col, row: c.row - step };
    else if (e.key === 'Enter' || e.key === ' ') {
      e.preventDefault();
      pick(c.col, c.row);
      return;
    } else return;
    e.preventDefault();
    cursor = {
      col: Math.min(width - 1, Math.max(0, next.col)),
      row: Math.min(height - 1, Math.max(0, next.row)),
    };
    announce = `Cursor at column ${cursor.col + 1}, row ${height - cursor.row}; Enter makes it the ray.`;
  }

  /** The data image of the current frame from whichever path is active. */
  async function readData(): Promise<DataImage & { path: string }> {
    if (path === 'gpu' && gpu) return { ...gpu.readData(frame), path };
    if (lastCpu && lastCpuFrame === frame && cpuPass === 'full') {
      return { ...lastCpu, path };
    }
    const img = await new Promise<CpuImage>((resolve) => cpuWaiters.push(resolve));
    return { ...img, path };
  }

  const probe: PreviewProbe = {
    path: () => path,
    size: () => ({ width, height, cssWidth: cssW, cssHeight: cssH, dpr: scale }),
    frame: () => frame,
    renders: () => renders,
    cpuPasses: () => [...cpuPasses],
    firstImageMs: () => firstImageMs,
    firstSubmitMs: () => firstSubmitMs,
    compileMs: () => gpu?.compileMs ?? 0,
    readData,
    readColour: () => (path === 'gpu' && gpu ? gpu.readColour(frame) : null),
    pixelRay: (col, row) => rayThroughPixel(basis, col, row),
    picked: () => picked,
    pick,
    renderGpuFrames: (n) => {
      if (!gpu) throw new Error('the GPU path is not active');
      // The frame's size, even if the resize's own draw has not run yet.
      sizeGlCanvas(frame);
      const one = new Uint8Array(4);
      const t0 = performance.now();
      for (let i = 0; i < n; i++) {
        gpu.render(frame);
        // Reading one pixel waits for the frame to finish: fps measures real work.
        gpu.gl.readPixels(0, 0, 1, 1, gpu.gl.RGBA, gpu.gl.UNSIGNED_BYTE, one);
      }
      return performance.now() - t0;
    },
    renderCpu: (n) =>
      new Promise((resolve, reject) => {
        // One renderer per worker count, kept: the first call includes starting the workers.
        const r = (benchRenderers[n] ??= new CpuRenderer(n));
        let coarse = NaN;
        r.render(
          frame,
          (img, pass, ms) => {
            if (pass === 'coarse') coarse = ms;
            else resolve({ ms, coarseMs: coarse, image: img });
          },
          (m) => reject(new Error(m)),
        );
      }),
  };

  $effect(() => {
    // Re-render whenever anything the image depends on changes (and only then).
    void frame;
    void path;
    schedule();
  });

  onMount(() => {
    dpr = Math.min(window.devicePixelRatio || 1, maxDpr);
    const ro = new ResizeObserver(() => {
      const r = glCanvas.getBoundingClientRect();
      cssW = Math.round(r.width);
      cssH = Math.round(r.height);
      dpr = Math.min(window.devicePixelRatio || 1, maxDpr);
    });
    ro.observe(wrap);
    // The DPR also changes without a resize (the window moved to another screen).
    let dprQuery: MediaQueryList | null = null;
    const onDpr = (): void => {
      dpr = Math.min(window.devicePixelRatio || 1, maxDpr);
      watchDpr();
    };
    const watchDpr = (): void => {
      dprQuery?.removeEventListener('change', onDpr);
      dprQuery = window.matchMedia(`(resolution: ${window.devicePixelRatio || 1}dppx)`);
      dprQuery.addEventListener('change', onDpr);
    };
    watchDpr();
    glCanvas.addEventListener('webglcontextlost', onLost);
    glCanvas.addEventListener('webglcontextrestored', onRestored);
    if (!startGpu()) useCpu('WebGL2 is not available in this browser');
    const detach = attachProbe(wrap, probe);
    return () => {
      ro.disconnect();
      dprQuery?.removeEventListener('change', onDpr);
      detach();
      cancelAnimationFrame(raf);
      clearTimeout(lostTimer);
      glCanvas.removeEventListener('webglcontextlost', onLost);
      glCanvas.removeEventListener('webglcontextrestored', onRestored);
      gpu?.dispose();
      cpu?.dispose();
      for (const r of Object.values(benchRenderers)) r?.dispose();
    };
  });

  const cursorCss = $derived(cursor ? cssOf(cursor) : null);
  const markerCss = $derived(picked && markerOn ? cssOf(picked) : null);
</script>

<figure class="preview" data-path={path}>
  <!-- role="application": a custom 2D picker with its own arrow-key handling. -->
  <!-- svelte-ignore a11y_no_noninteractive_tabindex, a11y_no_noninteractive_element_interactions -->
  <div
    class="frame"
    bind:this={wrap}
    tabindex="0"
    role="application"
    aria-roledescription="ray-traced image"
    aria-label={`${label}. Click a pixel, or move with the arrow keys and press Enter, to make that pixel's primary ray the ray of the derivation.`}
    onclick={onPointer}
    onkeydown={onKey}
  >
    <canvas bind:this={glCanvas} class="gl" class:hidden={path === 'cpu'} aria-hidden="true"
    ></canvas>
    <canvas bind:this={cpuCanvas} class="cpu" class:hidden={path !== 'cpu'} aria-hidden="true"
    ></canvas>
    {#if cursorCss && !(markerCss && cursor && picked && cursor.col === picked.col && cursor.row === picked.row)}
      <span
        class="cursor"
        aria-hidden="true"
        style:left="{cursorCss.left}px"
        style:top="{cursorCss.top}px"
      ></span>
    {/if}
    {#if markerCss}
      <span
        class="marker"
        aria-hidden="true"
        style:left="{markerCss.left}px"
        style:top="{markerCss.top}px"
      ></span>
    {/if}
  </div>
  <figcaption>
    <span class="notice" data-testid="preview-notice">{notice}</span>
    {#if frameError}<span class="warn">{frameError}</span>{/if}
    <span class="visually-hidden" aria-live="polite">{announce}</span>
  </figcaption>
</figure>

<style>
  .preview {
    margin: 0;
  }
  .frame {
    position: relative;
    width: 100%;
    aspect-ratio: 16 / 10;
    background: #e9edf2;
    border-radius: 4px;
    overflow: hidden;
  }
  canvas {
    position: absolute;
    inset: 0;
    width: 100%;
    height: 100%;
    display: block;
    cursor: crosshair;
    image-rendering: auto;
  }
  .frame:focus-visible {
    outline: 3px solid #0072b2;
    outline-offset: 2px;
  }
  .hidden {
    visibility: hidden;
  }
  .marker,
  .cursor {
    position: absolute;
    width: 18px;
    height: 18px;
    margin: -9px 0 0 -9px;
    border-radius: 50%;
    pointer-events: none;
    box-sizing: border-box;
  }
  .marker {
    border: 2px solid #fff;
    box-shadow:
      0 0 0 2px #b35900,
      inset 0 0 0 2px #b35900;
  }
  .cursor {
    border: 2px dashed #0072b2;
    background: rgba(255, 255, 255, 0.25);
  }
  figcaption {
    font-size: 0.85rem;
    color: #444;
    margin-top: 0.35rem;
    display: flex;
    flex-wrap: wrap;
    gap: 0.5rem;
  }
  .warn {
    color: #7a5200;
  }
</style>
