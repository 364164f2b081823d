<script lang="ts">
  import View3D from '../components/View3D.svelte';
  import Steps from '../components/Steps.svelte';
  import Legend from '../components/Legend.svelte';
  import Summary from '../components/Summary.svelte';
  import SphereFields from '../components/SphereFields.svelte';
  import RayFields from '../components/RayFields.svelte';
  import { geometricDerivation } from '../derivation/geometric';
  import { sphereDerivation } from '../derivation/sphere';
  import { geometricView } from '../derivation/shapeViews';
  import { store } from '../state/store.svelte';
  import { SectionScene } from '../components/sectionScene.svelte';

  const view = new SectionScene(['ray', 'range', 'sphere']);
  const g = $derived(geometricDerivation(view.scene));
  const sd = $derived(sphereDerivation(view.scene));
  const model = $derived(geometricView(view.scene, g, sd));
</script>

<section id="geometric" class="section" {@attach view.track} aria-labelledby="geometric-title">
  <h2 id="geometric-title">5. The geometric view</h2>
  <div class="section-grid">
    <div class="lead">
      <div class="prose">
        <p>
          Forget the algebra for a moment. Drop a perpendicular from the centre onto the ray: its
          foot is the point of the line nearest C. If that point is farther than r from C the ray
          misses; otherwise a right triangle — hypotenuse r, one side the distance d — gives the
          half-chord, and the two hits sit that far either side of the foot.
        </p>
      </div>
      <Legend terms={['O', 'D', 't', 'C', 'r', 'L', 'a', 'Delta']} />
    </div>
    <div class="body">
      <Steps steps={g.steps} caseLabel={g.solved.case} />
    </div>
    <div class="side controls">
      <View3D
        {model}
        propose={store.propose}
        label="The sphere, the foot of the perpendicular from C and the half-chord"
      />
      <Summary section="geometric" text={g.summary} />
      <p class="prose">
        The scene is the one from section 4: change C, r or the ray there or here, and both
        derivations follow.
      </p>
      <SphereFields />
      <RayFields />
    </div>
  </div>
</section>
