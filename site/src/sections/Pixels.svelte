<!--
  Section "From formulas to pixels": one primary ray per pixel, the two kernels from the
  sections above, and an image. Hosts the live preview; a picked pixel becomes the ray.
-->
<script lang="ts">
  import { store } from '../state/store.svelte';
  import { SectionScene } from '../components/sectionScene.svelte';
  import Preview from '../views/Preview.svelte';
  import { DEFAULT_OPTIONS, type PreviewOptions } from '../views/preview/frame';
  import { SPAWN_K } from '../views/preview/shading';
  import type { HandlePath, V3 } from '../views/types';

  // The image is the page's heaviest redraw: off screen it waits until the reader comes near.
  const view = new SectionScene(['ray', 'plane', 'sphere', 'transform'], 'near');
  let ellipsoid = $state(false);
  let naiveShadow = $state(false);
  let refused: string | null = $state(null);

  const options: PreviewOptions = $derived({
    ...DEFAULT_OPTIONS,
    shape: ellipsoid ? 'ellipsoid' : 'sphere',
    naiveShadow,
  });

  function propose(path: HandlePath, value: V3 | number): void {
    refused = store.set(path, value);
  }
</script>

<section id="pixels" class="section" {@attach view.track} aria-labelledby="pixels-title">
  <h2 id="pixels-title">7. From formulas to pixels</h2>
  <p class="prose">
    An image is one question per pixel: which surface does the ray through this pixel meet first?
    The camera sits at a point E; for the pixel whose centre is (x, y) it builds the direction D =
    base + x·Δx + y·Δy, so R(t) = E + tD is a ray exactly like the one above. The shader below asks
    the plane and the sphere with the same two kernels this page derived —
    <code>ports/glsl/rayhit.glsl</code>, the very file the GLSL tests run — keeps the smaller t, and
    shades the hit with Lambert's cosine law.
  </p>
  <p class="prose">
    A second ray from the hit point P towards the light decides the shadow. Started at t = 0 it may
    hit the surface it leaves: P is rounded, and half the time it sits a hair below the surface —
    shadow acne, the speckle the first checkbox shows. The preview starts it at tMin = {SPAWN_K}·ulp(|E|
    + |P| + |C| + r)/(n·l) (|P₀| in place of |C| + r on the plane), the rule the library's tests
    prove for secondary rays, here with float32's ulp: it grows with the size of the numbers that
    were rounded and with how grazing the new ray leaves, instead of a fixed 0.001 that is too small
    far from the origin and too big near it.
  </p>
  <div class="controls">
    <label><input type="checkbox" bind:checked={naiveShadow} /> naive shadow rays (tMin = 0)</label>
    <label>
      <input type="checkbox" bind:checked={ellipsoid} /> the ellipsoid: unit sphere under M
    </label>
  </div>
  <Preview scene={view.scene} {propose} {options} />
  {#if refused}<p class="refused" role="alert">{refused}</p>{/if}
  <p class="prose">
    Click any pixel, or focus the image, move with the arrow keys (Shift for bigger steps) and press
    Enter: that pixel's primary ray becomes the ray of every derivation on this page, so you can
    follow the shader's arithmetic for it step by step. The ring marks the pixel.
  </p>
</section>

<style>
  .controls {
    display: flex;
    flex-wrap: wrap;
    gap: 0.5rem 1.5rem;
    margin: 0.5rem 0;
  }
  .refused {
    color: #b0002a;
  }
</style>
