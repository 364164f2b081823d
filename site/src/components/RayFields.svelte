<script lang="ts">
  // The ray's origin and direction fields, the same in every section that lets the reader move the ray.
  import VecField from './VecField.svelte';
  import { sym } from '../derivation/colors';
  import { store } from '../state/store.svelte';
</script>

<VecField path="ray.origin" value={store.current.ray.origin} legend="origin" tex={sym('O')} />
<VecField
  path="ray.direction"
  value={store.current.ray.direction}
  legend="direction"
  tex={sym('D')}
/>
