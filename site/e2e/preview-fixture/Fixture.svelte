<script lang="ts">
  import { store } from '../../src/state/store.svelte';
  import Pixels from '../../src/sections/Pixels.svelte';
  import PrecisionPair from '../../src/views/PrecisionPair.svelte';

  store.loadFromHash(location.hash);
</script>

<main>
  <Pixels />
  <section aria-labelledby="pair-title">
    <h2 id="pair-title">Precision, seen</h2>
    <PrecisionPair distance={4096} />
  </section>
</main>
