<script lang="ts">
  import View3D from '../components/View3D.svelte';
  import TLine from '../views/TLine.svelte';
  import Steps from '../components/Steps.svelte';
  import Legend from '../components/Legend.svelte';
  import Summary from '../components/Summary.svelte';
  import VecField from '../components/VecField.svelte';
  import RayFields from '../components/RayFields.svelte';
  import RangeFields from '../components/RangeFields.svelte';
  import PresetButtons from '../components/PresetButtons.svelte';
  import Tex from '../components/Tex.svelte';
  import { planeDerivation } from '../derivation/plane';
  import { marksOf } from '../derivation/views';
  import { planeView } from '../derivation/shapeViews';
  import { sym } from '../derivation/colors';
  import { fmt } from '../derivation/fmt';
  import { store } from '../state/store.svelte';
  import { SectionScene } from '../components/sectionScene.svelte';

  const view = new SectionScene(['ray', 'range', 'plane']);
  const d = $derived(planeDerivation(view.scene));
  const model = $derived(planeView(view.scene, d));
  const hit = $derived(d.solved.result.hit);
  // When D·n = 0 (or t overflows), show where the unguarded division would put the hit.
  const unchecked = $derived(
    d.solved.valid && (d.caseName === 'parallel' || d.caseName === 'in-plane')
      ? d.solved.tRaw
      : undefined,
  );
</script>

<section id="plane" class="section" {@attach view.track} aria-labelledby="plane-title">
  <h2 id="plane-title">2. Ray–plane</h2>
  <div class="section-grid">
    <div class="lead">
      <div class="prose">
        <p>
          Start with the plane through the origin whose normal is (0, 1, 0): the floor y = 0. A
          point P is on it when P·n = 0. Put the ray in for P and solve for t.
        </p>
      </div>
      <Legend terms={['O', 'D', 't', 'n', 'P0']} />
    </div>
    <div class="body">
      <h3 class="sub">Through the origin</h3>
      <Steps steps={d.origin} />
      <h3 class="sub">Any plane</h3>
      <div class="prose">
        <p>
          A plane anywhere is a point <Tex tex={sym('P0')} /> on it and a normal
          <span class="nowrap"><Tex tex={sym('n')} />.</span>
          The condition is (P − P₀)·n = 0:
          <em>
            the dot product of a point with the normal is zero only for a plane through the origin
          </em>; in general it is the vector from P₀ to P that is perpendicular to n.
        </p>
      </div>
      <TLine
        tMin={view.scene.range.tMin}
        tMax={view.scene.range.tMax}
        marks={marksOf(model, unchecked)}
        label="The ray's t axis: the range and the plane's t"
      />
      <Steps steps={d.steps} caseLabel={d.caseName} />
      <div class="note">
        <h3>It is linear: no quadratic formula</h3>
        <p>
          t appears once, to the first power. One division gives the answer; a quadratic formula
          here would be solving a problem that is not there.
        </p>
      </div>
      <div class="note">
        <h3>Division by zero happens at run time</h3>
        <p>
          When D·n = 0 the division is not a compile error. IEEE 754 gives
          <Tex tex={`${fmt(1)}/0 = ${fmt(Infinity)}`} /> or, when the numerator is zero too,
          <span class="nowrap"><Tex tex={`0/0 = ${fmt(NaN)}`} />.</span> An unchecked ∞ passes
          <code>t ≥ tMin</code>
          and becomes a hit at infinity; NaN fails every comparison and silently becomes a miss. So test
          <code>denom === 0</code> first, then require a finite t in range (a tiny denominator can still
          overflow).
        </p>
      </div>
      <div class="note">
        <h3>Why not <code>abs(denom) &lt; 1e-6</code>?</h3>
        <p>
          D·n scales with |D| and |n|: multiply D by 1000 and the same ray has a denominator 1000
          times larger, so any fixed epsilon rejects good rays in a small scene and accepts parallel
          ones in a large one. The exact test <code>denom === 0</code> plus "is t finite and in [tMin,
          tMax]" is scale free; a ray that is almost parallel is simply a hit very far away (try the "nearly
          parallel" case), and tMax decides how far is too far.
        </p>
      </div>
    </div>
    <div class="side controls">
      <View3D {model} propose={store.propose} label="The ray and the plane (P − P₀)·n = 0" />
      <Summary section="plane" text={d.summary} {hit} />
      <PresetButtons section="plane" />
      <VecField
        path="plane.point"
        value={store.current.plane.point}
        legend="plane point"
        tex={sym('P0')}
      />
      <VecField
        path="plane.normal"
        value={store.current.plane.normal}
        legend="normal"
        tex={sym('n')}
      />
      <RayFields />
      <RangeFields />
    </div>
  </div>
</section>
