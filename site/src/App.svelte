<script lang="ts">
  import { store } from './state/store.svelte';

  store.loadFromHash(location.hash);
</script>

<main>
  <h1>rayhit</h1>
  {#if store.notice}<p role="alert">{store.notice}</p>{/if}
</main>
