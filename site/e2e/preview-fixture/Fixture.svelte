<script lang="ts">
  import { store } from '../../src/state/store.svelte';
  import Pixels from '../../src/sections/Pixels.svelte';

  store.loadFromHash(location.hash);
</script>

<main>
  <Pixels />
</main>
