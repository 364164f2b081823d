<script lang="ts">
  import View3D from '../components/View3D.svelte';
  import TLine from '../views/TLine.svelte';
  import Steps from '../components/Steps.svelte';
  import Legend from '../components/Legend.svelte';
  import Summary from '../components/Summary.svelte';
  import RayFields from '../components/RayFields.svelte';
  import NumberField from '../components/NumberField.svelte';
  import Tex from '../components/Tex.svelte';
  import { rayDerivation } from '../derivation/ray';
  import { marksOf, rayView } from '../derivation/views';
  import { sym } from '../derivation/colors';
  import { NUM_SPECS } from '../state/scene';
  import { store } from '../state/store.svelte';
  import { SectionScene } from '../components/sectionScene.svelte';

  const view = new SectionScene(['ray', 'range', 'tProbe']);
  const d = $derived(rayDerivation(view.scene));
  const model = $derived(rayView(view.scene, d.probe));
  const sliderMax = $derived(Math.max(10, Math.ceil(Math.abs(store.current.tProbe))));

  function onslide(e: Event & { currentTarget: HTMLInputElement }): void {
    store.set('tProbe', Number(e.currentTarget.value));
  }
</script>

<section id="ray" class="section" {@attach view.track} aria-labelledby="ray-title">
  <h2 id="ray-title">1. What is a ray</h2>
  <div class="section-grid">
    <div class="lead">
      <div class="prose">
        <p>
          A ray is a starting point <Tex tex={sym('O')} /> and a direction
          <span class="nowrap"><Tex tex={sym('D')} />.</span>
          Every point on it is <Tex tex={`${sym('O')} + ${sym('t')}\\,${sym('D')}`} /> for one number
          <span class="nowrap"><Tex tex={sym('t')} />:</span> t = 0 is the origin, t = 1 is one step of
          D further. Negative t is the half-line behind the origin, drawn dashed — on the line, but not
          on the ray.
        </p>
        <p>
          <strong>t is a distance only when |D| = 1.</strong> Otherwise it counts steps of length |D|.
          The library never normalises D for you: every t it returns is in units of |D|.
        </p>
      </div>
      <Legend terms={['O', 'D', 't']} />
    </div>
    <div class="body">
      <TLine
        tMin={view.scene.range.tMin}
        tMax={view.scene.range.tMax}
        marks={marksOf(model)}
        label="The ray's t axis with the probe point"
      />
      <Steps steps={d.steps} />
    </div>
    <div class="side controls">
      <View3D {model} propose={store.propose} label="The ray R(t) = O + tD and the point at t" />
      <Summary section="ray" text={d.summary} />
      <!-- t is this section's subject: its slider comes first, in view beside the 3D view -->
      <div class="probe">
        <label for="t-slider">t along the ray</label>
        <input
          id="t-slider"
          type="range"
          min={-sliderMax}
          max={sliderMax}
          step="0.05"
          value={store.current.tProbe}
          oninput={onslide}
        />
        <NumberField
          path="tProbe"
          spec={NUM_SPECS.tProbe}
          label="t"
          labelTex="t probe"
          value={store.current.tProbe}
        />
      </div>
      <RayFields />
    </div>
  </div>
</section>

<style>
  .probe {
    display: grid;
    grid-template-columns: auto minmax(0, 1fr) 6rem;
    gap: 0.5rem;
    align-items: end;
  }
  .probe label {
    font-size: 0.9rem;
    align-self: center;
  }
  input[type='range'] {
    width: 100%;
    min-height: 2.25rem;
    accent-color: var(--accent);
  }
</style>
