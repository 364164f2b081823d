<script lang="ts">
  import View3D from '../components/View3D.svelte';
  import FtPlot from '../views/FtPlot.svelte';
  import TLine from '../views/TLine.svelte';
  import Steps from '../components/Steps.svelte';
  import Legend from '../components/Legend.svelte';
  import Summary from '../components/Summary.svelte';
  import SphereFields from '../components/SphereFields.svelte';
  import RayFields from '../components/RayFields.svelte';
  import RangeFields from '../components/RangeFields.svelte';
  import PresetButtons from '../components/PresetButtons.svelte';
  import Tex from '../components/Tex.svelte';
  import { sphereDerivation } from '../derivation/sphere';
  import { marksOf } from '../derivation/views';
  import { ftPlotOf, sphereView } from '../derivation/shapeViews';
  import { sym } from '../derivation/colors';
  import { pow2Plain } from '../derivation/fmt';
  import { store } from '../state/store.svelte';
  import { SectionScene } from '../components/sectionScene.svelte';

  const view = new SectionScene(['ray', 'range', 'sphere']);
  const d = $derived(sphereDerivation(view.scene));
  const model = $derived(sphereView(view.scene, d));
  const s = $derived(d.solved);
  const hit = $derived(s.result.hit);
  const plot = $derived(ftPlotOf(view.scene, d));
</script>

<section id="sphere" class="section" {@attach view.track} aria-labelledby="sphere-title">
  <h2 id="sphere-title">4. Ray–sphere</h2>
  <div class="section-grid">
    <div class="lead">
      <div class="prose">
        <p>
          A sphere is every point at distance <Tex tex={sym('r')} /> from its centre
          <span class="nowrap"><Tex tex={sym('C')} />.</span> Start with C at the origin — then L = O
          − C is just O — and the same steps work for any centre. Squared distances keep square roots
          out until the very end.
        </p>
      </div>
      <Legend terms={['O', 'D', 't', 'C', 'r', 'L', 'a', 'b', 'c', 'Delta']} />
    </div>
    <div class="body">
      <h3 class="sub">Centred at the origin</h3>
      <Steps steps={d.origin} />
      <h3 class="sub">Any centre</h3>
      <Steps steps={d.steps} caseLabel={s.case} />
      <h3 class="sub">f(t) = a t² + b t + c on the ray's t axis</h3>
      <FtPlot {...plot} />
      {#if plot.scaledBy !== undefined}
        <div class="prose">
          <p>
            At your scale, squaring these numbers would overflow, underflow or lose digits, so this
            is the scaled problem the library solved: the same curve and roots, with t = {pow2Plain(
              plot.scaledBy,
            )}·t̃.
          </p>
        </div>
      {/if}
      <TLine
        tMin={view.scene.range.tMin}
        tMax={view.scene.range.tMax}
        marks={marksOf(model)}
        label="The ray's t axis: the range and the roots"
      />
      <h3 class="sub">The trap: min() of the roots</h3>
      <Steps steps={[d.minTrap]} />
      <div class="prose">
        <p>
          Many snippets return <code>min(t0, t1)</code>. With the origin inside the sphere t0 is
          negative — a point behind the ray — and the right answer is t1, where the ray leaves. With
          no real root, √Δ is NaN, so both roots and their minimum are NaN, and NaN compares false
          with everything: whether that is a hit or a miss depends on how the comparison is written.
          The rule that is always right: the smallest root inside [tMin, tMax].
        </p>
      </div>
      <h3 class="sub">Shorter: half-b, and a = 1</h3>
      <Steps steps={d.halfB} />
    </div>
    <div class="side controls">
      <View3D {model} propose={store.propose} label="The ray and the sphere |P − C| = r" />
      <Summary section="sphere" text={d.summary} {hit} />
      <PresetButtons section="sphere" />
      <SphereFields />
      <RayFields />
      <RangeFields />
    </div>
  </div>
</section>
