<script lang="ts">
  import View3D from '../components/View3D.svelte';
  import Steps from '../components/Steps.svelte';
  import Legend from '../components/Legend.svelte';
  import Summary from '../components/Summary.svelte';
  import VecField from '../components/VecField.svelte';
  import PresetButtons from '../components/PresetButtons.svelte';
  import { transformDerivation } from '../derivation/transform';
  import { transformView } from '../derivation/transformView';
  import { sym } from '../derivation/colors';
  import { store } from '../state/store.svelte';
  import { SectionScene } from '../components/sectionScene.svelte';

  const view = new SectionScene(['ray', 'range', 'plane', 'transform']);
  const d = $derived(transformDerivation(view.scene));
  const model = $derived(transformView(view.scene, d));
  const hit = $derived(d.plane.hit || d.sphere.hit);
</script>

<section id="transform" class="section" {@attach view.track} aria-labelledby="transform-title">
  <h2 id="transform-title">3. Moving the plane with a matrix</h2>
  <div class="section-grid">
    <div class="lead">
      <div class="prose">
        <p>
          Renderers place objects with an object-to-world matrix M: scale, rotate, translate.
          Instead of moving the plane, move the ray the other way — by M⁻¹ — and intersect with the
          plane as it was. Two details decide whether the answer is right: the direction must not be
          renormalised, and the normal must come back by (M⁻¹)ᵀ. The plane here is the plane of
          section 2 (P₀ and n are its object-space values); the ellipsoid is the unit sphere under
          the same M.
        </p>
      </div>
      <Legend terms={['O', 'D', 't', 'n']} />
    </div>
    <div class="body">
      <Steps steps={d.steps} caseLabel={d.plane.hit ? 'hit' : d.plane.reason} />
      <h3 class="sub">The sphere becomes an ellipsoid</h3>
      <Steps steps={d.ellipsoid} caseLabel={d.sphere.hit ? 'hit' : d.sphere.reason} />
    </div>
    <div class="side controls">
      <View3D
        {model}
        propose={store.propose}
        label="The plane and the unit sphere moved by M, with the right and the wrong normal"
      />
      <Summary section="transform" text={d.summary} {hit} />
      <PresetButtons section="transform" />
      <VecField
        path="transform.translate"
        value={store.current.transform.translate}
        legend="translate T"
      />
      <VecField
        path="transform.rotate"
        value={store.current.transform.rotate}
        legend="rotate R (degrees, x then y then z)"
      />
      <VecField path="transform.scale" value={store.current.transform.scale} legend="scale S" />
      <VecField
        path="plane.normal"
        value={store.current.plane.normal}
        legend="object-space normal"
        tex={sym('n')}
      />
    </div>
  </div>
</section>
