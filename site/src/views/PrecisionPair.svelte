<!--
  Precision, seen: the same small sphere, `distance` radii away, traced in float32 by the
  textbook formula (b² − 4ac) and by the Ray Tracing Gems form, side by side, each with its
  measured fraction of wrong pixels against the library's float64 result for the same rays.
  Both images come from ports/glsl/rayhit.glsl on the GPU (one off-screen WebGL2 context for
  the pair), or, without WebGL2, from the library's float32 emulation of each formula.
-->
<script lang="ts">
  import { onMount } from 'svelte';
  import { createContext, GpuRenderer } from './preview/gpu';
  import { attachProbe, type PairCount } from './preview/probe';
  import {
    clampDistance,
    countWrong,
    emulatedImage,
    fromGpu,
    pairScene,
    referenceImage,
    shaderRays,
    MAX_DISTANCE,
    MIN_DISTANCE,
    PAIR_SIZE,
    T_TOLERANCE_RADII,
    type HitImage,
    type PairScene,
    type WrongCount,
  } from './preview/precision';
  import { renderBand } from './preview/cpu';
  import { rayThroughPixel } from './preview/camera';
  import { PRIM_NONE, SPHERE_ALBEDO, sky, type RGB } from './preview/shading';

  interface Props {
    /** The sphere's distance in radii (1 … 1e8); the slider starts here and follows changes. */
    distance?: number;
    /**
     * Called when the reader moves this slider, so that the page keeps one distance for its
     * table and this pair; without it the slider sets the pair's own distance only.
     */
    onDistance?: (distance: number) => void;
  }

  let { distance = 4096, onDistance }: Props = $props();

  const RESTORE_WAIT_MS = 1500;
  // A new distance is drawn once the slider rests this long: one pair costs a full GPU
  // readback (hundreds of ms on a software GPU), which must not run on every step of a drag.
  const SETTLE_MS = 150;

  // The distance in use: follows the prop, and the reader (or the probe) may set it. The slider
  // shows log10 of it.
  let current = $derived(clampDistance(distance));
  const exponent = $derived(Math.log10(current));

  function onSlide(e: Event): void {
    current = clampDistance(10 ** Number((e.currentTarget as HTMLInputElement).value));
    onDistance?.(current);
  }

  let mark = $state(false);
  let path = $state<'starting' | 'gpu' | 'gpu-lost' | 'cpu'>('starting');
  let counts = $state.raw<{
    /** The distance these images and counts are for (the slider may have moved on). */
    distance: number;
    textbook: WrongCount;
    rtg: WrongCount;
    hits: { textbook: Uint8Array; rtg: Uint8Array };
  } | null>(null);
  let renders = 0;

  let root: HTMLDivElement;
  let leftCanvas: HTMLCanvasElement;
  let rightCanvas: HTMLCanvasElement;
  let glCanvas: HTMLCanvasElement | null = null;
  let gpu: GpuRenderer | null = null;
  let raf = 0;
  let lostTimer: ReturnType<typeof setTimeout> | undefined;

  function fmtDistance(d: number): string {
    if (d < 1e4) return d.toFixed(d < 10 ? 2 : 0);
    const e = Math.floor(Math.log10(d));
    return `${(d / 10 ** e).toFixed(2)}·10^${e}`;
  }

  function pct(c: WrongCount): string {
    const p = (100 * c.wrong) / c.total;
    return p === 0 ? '0%' : p < 0.01 ? '< 0.01%' : `${p.toFixed(p < 1 ? 2 : 1)}%`;
  }

  /** Paints one image: RGBA8 rows in GL order into a 2D canvas, wrong pixels in magenta if asked. */
  function paint(
    canvas: HTMLCanvasElement,
    rgba: Uint8Array | Uint8ClampedArray,
    wrong: Uint8Array,
  ): void {
    const ctx = canvas.getContext('2d');
    if (!ctx) return;
    const img = new ImageData(PAIR_SIZE, PAIR_SIZE);
    for (let row = 0; row < PAIR_SIZE; row++) {
      for (let col = 0; col < PAIR_SIZE; col++) {
        const src = row * PAIR_SIZE + col;
        const dst = ((PAIR_SIZE - 1 - row) * PAIR_SIZE + col) * 4;
        if (mark && wrong[src] === 1) {
          img.data.set([230, 0, 160, 255], dst);
        } else {
          img.data[dst] = rgba[src * 4] as number;
          img.data[dst + 1] = rgba[src * 4 + 1] as number;
          img.data[dst + 2] = rgba[src * 4 + 2] as number;
          img.data[dst + 3] = 255;
        }
      }
    }
    ctx.putImageData(img, 0, 0);
  }

  function summary(c: WrongCount, hits: Uint8Array): PairCount {
    return { wrong: c.wrong, total: c.total, sphere: c.sphere, hits: hashBytes(hits) };
  }

  /** FNV-1a of a byte image, as hex. */
  function hashBytes(b: Uint8Array): string {
    let h = 0x811c9dc5;
    for (let i = 0; i < b.length; i++) h = Math.imul(h ^ (b[i] as number), 0x01000193);
    return (h >>> 0).toString(16).padStart(8, '0');
  }

  /**
   * Colours for an emulated (CPU) image: the CPU path's shading of the true sphere where the
   * formula agrees that it hit, a flat dark sphere colour for its false hits, sky elsewhere.
   */
  function emulatedColour(scene: PairScene, image: HitImage): Uint8ClampedArray {
    const band = renderBand(scene.frames.rtg, 0, PAIR_SIZE, 1);
    const rgba = band.rgba;
    const b = scene.basis;
    for (let row = 0; row < PAIR_SIZE; row++) {
      for (let col = 0; col < PAIR_SIZE; col++) {
        const i = row * PAIR_SIZE + col;
        const hitHere = image.hit[i] === 1;
        if (hitHere && band.prim[i] !== PRIM_NONE) continue;
        const ray = rayThroughPixel(b, col, row);
        const c: RGB = hitHere
          ? [SPHERE_ALBEDO[0] * 0.6, SPHERE_ALBEDO[1] * 0.6, SPHERE_ALBEDO[2] * 0.6]
          : sky(ray.direction.x, ray.direction.y, ray.direction.z);
        rgba.set([c[0] * 255, c[1] * 255, c[2] * 255, 255], i * 4);
      }
    }
    return rgba;
  }

  function gpuImage(
    r: GpuRenderer,
    scene: PairScene,
    v: 'textbook' | 'rtg',
  ): { image: HitImage; colour: Uint8Array } {
    const data = r.readData(scene.frames[v]);
    return { image: fromGpu(data.prim, data.t), colour: r.readColour(scene.frames[v]) };
  }

  function draw(): void {
    const distance = current;
    const scene = pairScene(distance);
    const rays = shaderRays(scene.basis);
    const ref = referenceImage(scene, rays);
    if (path === 'gpu' && gpu) {
      const images = {
        textbook: gpuImage(gpu, scene, 'textbook'),
        rtg: gpuImage(gpu, scene, 'rtg'),
      };
      const ct = countWrong(images.textbook.image, ref);
      const cr = countWrong(images.rtg.image, ref);
      paint(leftCanvas, images.textbook.colour, ct.mask);
      paint(rightCanvas, images.rtg.colour, cr.mask);
      counts = {
        distance,
        textbook: ct,
        rtg: cr,
        hits: { textbook: images.textbook.image.hit, rtg: images.rtg.image.hit },
      };
    } else if (path === 'cpu') {
      const tb = emulatedImage(scene, rays, 'textbook');
      const rt = emulatedImage(scene, rays, 'rtg');
      const ct = countWrong(tb, ref);
      const cr = countWrong(rt, ref);
      paint(leftCanvas, emulatedColour(scene, tb), ct.mask);
      paint(rightCanvas, emulatedColour(scene, rt), cr.mask);
      counts = { distance, textbook: ct, rtg: cr, hits: { textbook: tb.hit, rtg: rt.hit } };
    } else return;
    renders++;
  }

  function schedule(): void {
    if (raf) return;
    raf = requestAnimationFrame(() => {
      raf = 0;
      draw();
    });
  }

  let settle: ReturnType<typeof setTimeout> | undefined;
  let drawnOnce = false;

  // The marking and the path redraw at once; a new distance after the slider settles.
  $effect(() => {
    void mark;
    void path;
    schedule();
  });

  $effect(() => {
    void current;
    if (!drawnOnce) {
      drawnOnce = true;
      return;
    }
    clearTimeout(settle);
    settle = setTimeout(schedule, SETTLE_MS);
  });

  const stale = $derived(counts !== null && counts.distance !== current);

  function startGpu(): boolean {
    glCanvas = document.createElement('canvas');
    glCanvas.width = PAIR_SIZE;
    glCanvas.height = PAIR_SIZE;
    const gl = createContext(glCanvas);
    if (!gl) return false;
    try {
      gpu = new GpuRenderer(gl, pairScene(current).frames.rtg);
    } catch {
      return false;
    }
    glCanvas.addEventListener('webglcontextlost', (e) => {
      e.preventDefault();
      gpu = null;
      path = 'gpu-lost';
      clearTimeout(lostTimer);
      lostTimer = setTimeout(() => {
        if (path === 'gpu-lost') path = 'cpu';
      }, RESTORE_WAIT_MS);
    });
    glCanvas.addEventListener('webglcontextrestored', () => {
      clearTimeout(lostTimer);
      const ctx = glCanvas?.getContext('webgl2');
      try {
        if (ctx) {
          gpu = new GpuRenderer(ctx);
          path = 'gpu';
          return;
        }
      } catch {
        // fall through to the CPU path
      }
      path = 'cpu';
    });
    path = 'gpu';
    return true;
  }

  onMount(() => {
    if (!startGpu()) path = 'cpu';
    const detach = attachProbe(
      root,
      {
        path: () => path,
        renders: () => renders,
        counts: () =>
          counts && {
            distance: counts.distance,
            textbook: summary(counts.textbook, counts.hits.textbook),
            rtg: summary(counts.rtg, counts.hits.rtg),
          },
        setDistance: (d: number) => {
          current = clampDistance(d);
        },
      },
      'precision-pair',
    );
    return () => {
      detach();
      cancelAnimationFrame(raf);
      clearTimeout(lostTimer);
      clearTimeout(settle);
      gpu?.dispose();
      gpu = null;
    };
  });
</script>

<div class="pair" bind:this={root} data-path={path} data-kind="precision-pair">
  <div class="controls">
    <label for="pair-distance">
      Distance of the sphere: <strong>{fmtDistance(current)}</strong> radii
    </label>
    <input
      id="pair-distance"
      type="range"
      min={Math.log10(MIN_DISTANCE)}
      max={Math.log10(MAX_DISTANCE)}
      step="0.01"
      value={exponent}
      oninput={onSlide}
      aria-valuetext={`${fmtDistance(current)} radii`}
    />
    <label class="mark">
      <input type="checkbox" bind:checked={mark} /> mark wrong pixels (magenta)
    </label>
  </div>
  <div class="images">
    <figure>
      <canvas bind:this={leftCanvas} width={PAIR_SIZE} height={PAIR_SIZE} aria-hidden="true"
      ></canvas>
      <figcaption>
        <strong>textbook</strong> b² − 4ac, float32:
        <span data-testid="wrong-textbook">{counts && !stale ? pct(counts.textbook) : '…'}</span> of pixels
        wrong
      </figcaption>
    </figure>
    <figure>
      <canvas bind:this={rightCanvas} width={PAIR_SIZE} height={PAIR_SIZE} aria-hidden="true"
      ></canvas>
      <figcaption>
        <strong>RTG</strong> a(r² − |L − (b′/a)D|²), float32:
        <span data-testid="wrong-rtg">{counts && !stale ? pct(counts.rtg) : '…'}</span> of pixels wrong
      </figcaption>
    </figure>
  </div>
  <p class="note">
    {path === 'gpu'
      ? 'Both images: ports/glsl/rayhit.glsl on the GPU (WebGL2, float32).'
      : path === 'cpu'
        ? 'No WebGL2 here: both images from the library’s float32 emulation of each formula (CPU).'
        : path === 'gpu-lost'
          ? 'The WebGL context was lost; waiting for it to come back…'
          : 'Starting…'}
    A pixel is wrong when its hit or miss differs from the library’s float64 answer for the same ray,
    or its t is more than {T_TOLERANCE_RADII} radius off. The RTG form stays right until the closest point
    itself rounds away: float32 keeps about 7 digits of |L|, so past roughly 10⁶ radii it frays too —
    use float64 there, or move the origin.
  </p>
</div>

<style>
  .pair {
    max-width: 48rem;
  }
  .controls {
    display: flex;
    flex-wrap: wrap;
    align-items: center;
    gap: 0.5rem 1rem;
  }
  .controls input[type='range'] {
    flex: 1 1 14rem;
  }
  .images {
    display: grid;
    grid-template-columns: 1fr 1fr;
    gap: 0.75rem;
    margin-top: 0.75rem;
  }
  figure {
    margin: 0;
  }
  canvas {
    width: 100%;
    aspect-ratio: 1;
    display: block;
    image-rendering: pixelated;
    background: #e9edf2;
    border-radius: 4px;
  }
  figcaption {
    font-size: 0.9rem;
    margin-top: 0.3rem;
  }
  .note {
    font-size: 0.85rem;
    color: #444;
  }
</style>
