<script lang="ts">
  // The sphere's centre and radius fields, shared by the ray–sphere and geometric sections.
  import VecField from './VecField.svelte';
  import NumberField from './NumberField.svelte';
  import { sym } from '../derivation/colors';
  import { NUM_SPECS } from '../state/scene';
  import { store } from '../state/store.svelte';
</script>

<VecField path="sphere.center" value={store.current.sphere.center} legend="centre" tex={sym('C')} />
<div class="controls-row">
  <NumberField
    path="sphere.radius"
    spec={NUM_SPECS['sphere.radius']}
    label="radius r"
    labelTex="radius r"
    value={store.current.sphere.radius}
  />
</div>
