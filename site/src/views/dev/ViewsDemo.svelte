<script lang="ts">
  // A harness to look at the views alone: one preset (?preset=id) in one 3D view (?view=kind),
  // fed by the page's real pipeline (scene → library → derivation → ViewModel), plus the f(t)
  // plot and the t line, and (?extreme=1) the plot and the line fed with extreme values.
  import Scene3D from '../Scene3D.svelte';
  import FtPlot from '../FtPlot.svelte';
  import TLine from '../TLine.svelte';
  import type { HandlePath, V3, ViewKind, ViewModel } from '../types';
  import { presetById, PRESETS } from '../../state/presets';
  import { DEFAULT_SCENE, applySet, type Scene } from '../../state/scene';
  import { planeDerivation } from '../../derivation/plane';
  import { sphereDerivation } from '../../derivation/sphere';
  import { geometricDerivation } from '../../derivation/geometric';
  import { transformDerivation } from '../../derivation/transform';
  import { marksOf, rayView } from '../../derivation/views';
  import { geometricView, planeView, sphereView } from '../../derivation/shapeViews';
  import { transformView } from '../../derivation/transformView';
  import { at } from 'rayhit';

  const params = new URLSearchParams(location.search);
  const KINDS: ViewKind[] = ['ray', 'plane', 'transform', 'sphere', 'geometric'];
  const asKind = (k: string | null): ViewKind => KINDS.find((x) => x === k) ?? 'sphere';

  let scene: Scene = $state.raw(presetById(params.get('preset') ?? '')?.scene ?? DEFAULT_SCENE);
  let kind: ViewKind = $state(asKind(params.get('view')));
  let refusal = $state('');
  let proposals = $state(0);
  const extreme = params.get('extreme') === '1';

  function propose(path: HandlePath, value: V3 | number): void {
    proposals++;
    const r = applySet(scene, path, value);
    if (r.ok) {
      scene = r.scene;
      refusal = '';
    } else refusal = r.error;
  }

  const sd = $derived(sphereDerivation(scene));
  const model: ViewModel = $derived.by(() => {
    switch (kind) {
      case 'ray':
        return rayView(scene, at(scene.ray.origin, scene.ray.direction, scene.tProbe));
      case 'plane':
        return planeView(scene, planeDerivation(scene));
      case 'transform':
        return transformView(scene, transformDerivation(scene));
      case 'geometric':
        return geometricView(scene, geometricDerivation(scene), sd);
      default:
        return sphereView(scene, sd);
    }
  });
  const s = $derived(sd.solved);
  const roots = $derived(s.valid && s.disc >= 0 ? [s.t0, s.t1] : []);
  const chosen = $derived(s.result.hit ? s.result.t : null);

  // Expose the state for the harness's browser checks (dev only).
  $effect(() => {
    (window as unknown as { __views: unknown }).__views = {
      scene: $state.snapshot(scene),
      proposals,
      refusal,
    };
  });
</script>

<main class="demo">
  <h1>Views demo</h1>
  <p class="pick">
    <label>
      Preset
      <select
        value={params.get('preset') ?? 'sphere-two-roots'}
        onchange={(e) => {
          const p = presetById((e.currentTarget as HTMLSelectElement).value);
          if (p) scene = p.scene;
        }}
      >
        {#each PRESETS as p (p.id)}
          <option value={p.id}>{p.id}</option>
        {/each}
      </select>
    </label>
    <label>
      View
      <select bind:value={kind}>
        {#each KINDS as k (k)}
          <option value={k}>{k}</option>
        {/each}
      </select>
    </label>
    <span class="refusal" role="status">{refusal}</span>
  </p>
  <div class="grid">
    <section aria-label="3D view">
      <Scene3D {model} {propose} label="Demo 3D view ({kind})" />
    </section>
    <section aria-label="plots">
      <h2>f(t)</h2>
      <FtPlot
        a={s.a}
        b={s.b}
        c={s.c}
        {roots}
        tMin={scene.range.tMin}
        tMax={scene.range.tMax}
        {chosen}
        tProbe={scene.tProbe}
      />
      <h2>t line</h2>
      <TLine tMin={scene.range.tMin} tMax={scene.range.tMax} marks={marksOf(model)} />
    </section>
  </div>
  {#if extreme}
    <section aria-label="extreme values" class="extreme">
      <h2>Extremes</h2>
      <FtPlot
        a={1}
        b={-2e8}
        c={1e16 - 1}
        roots={[1e8 - 1, 1e8 + 1]}
        tMin={0}
        tMax={Infinity}
        chosen={1e8 - 1}
      />
      <FtPlot
        a={1e-150}
        b={0}
        c={1e150}
        roots={[]}
        tMin={-1e150}
        tMax={1e150}
        chosen={null}
        tProbe={1e-150}
      />
      <TLine
        tMin={0}
        tMax={Infinity}
        marks={[
          { t: 1e8 - 1, label: 'entry', kind: 'root' },
          { t: 1e8 + 1, label: 'exit', kind: 'root' },
          { t: 1e-150, label: 'tiny', kind: 'probe' },
          { t: NaN, label: 'min()', kind: 'miss' },
        ]}
      />
      <TLine
        tMin={-Infinity}
        tMax={1e150}
        marks={[
          { t: -1e150, label: 'far back', kind: 'root' },
          { t: 1e-150, label: 'hit', kind: 'hit' },
          { t: Number.MAX_VALUE, label: 'max', kind: 'miss' },
        ]}
      />
    </section>
  {/if}
</main>

<style>
  .demo {
    font:
      15px/1.45 system-ui,
      sans-serif;
    color: #222222;
    max-width: 1400px;
    margin: 0 auto;
    padding: 0.75rem;
  }
  h1 {
    font-size: 1.3rem;
    margin: 0 0 0.5rem;
  }
  h2 {
    font-size: 1rem;
    margin: 0.6rem 0 0.2rem;
  }
  .pick {
    display: flex;
    flex-wrap: wrap;
    gap: 0.5rem 1rem;
  }
  .refusal {
    color: #b0002a;
  }
  .grid {
    display: grid;
    gap: 1rem;
  }
  @media (min-width: 900px) {
    .grid {
      grid-template-columns: 3fr 2fr;
    }
  }
</style>
