<script lang="ts">
  // A later section: its placeholder (the real heading, and the section's usual height reserved,
  // so nothing moves when it arrives) until the scheduler mounts it.
  import type { LazySection } from './sections.svelte';

  let { section, near }: { section: LazySection; near: (id: string) => void } = $props();

  // A quarter screen ahead: a section the first screen shows (a tall window) loads with it, one
  // just below the fold does not. Every section loads right after the first screen anyway; this
  // is for a reader who scrolls (or a window that grows) before that.
  const NEAR_MARGIN = '25% 0px';

  const watch = (el: Element): (() => void) => {
    const io = new IntersectionObserver(
      (entries) => {
        if (entries.some((e) => e.isIntersecting)) {
          io.disconnect();
          near(section.id);
        }
      },
      { rootMargin: NEAR_MARGIN },
    );
    io.observe(el);
    return () => io.disconnect();
  };
</script>

{#if section.component}
  <section.component />
{:else}
  <section
    id={section.id}
    class="section later later-{section.id}"
    aria-labelledby="{section.id}-title"
    aria-busy={section.failed ? undefined : 'true'}
    {@attach watch}
  >
    <h2 id="{section.id}-title">{section.title}</h2>
    <p>
      {section.failed ? `This section could not be loaded (${section.failed}).` : 'Loading…'}
    </p>
  </section>
{/if}

<style>
  /* Each section's height as measured in the built page (px / 16, rounded), per width band, so
     the page below keeps its place when a section arrives. Approximate: the prose reflows. */
  .later {
    min-height: var(--h);
    box-sizing: border-box;
  }
  .later-plane {
    --h: 291rem;
  }
  .later-transform {
    --h: 203rem;
  }
  .later-sphere {
    --h: 322rem;
  }
  .later-geometric {
    --h: 136rem;
  }
  .later-precision {
    --h: 154rem;
  }
  .later-pixels {
    --h: 82rem;
  }
  .later-code {
    --h: 74.5rem;
  }
  .later-cheat {
    --h: 245rem;
  }
  @media (min-width: 480px) {
    .later-plane {
      --h: 252rem;
    }
    .later-transform {
      --h: 176rem;
    }
    .later-sphere {
      --h: 274rem;
    }
    .later-geometric {
      --h: 120rem;
    }
    .later-precision {
      --h: 134rem;
    }
    .later-pixels {
      --h: 71rem;
    }
    .later-code {
      --h: 62.5rem;
    }
    .later-cheat {
      --h: 225rem;
    }
  }
  @media (min-width: 700px) {
    .later-plane {
      --h: 234rem;
    }
    .later-transform {
      --h: 164rem;
    }
    .later-sphere {
      --h: 261rem;
    }
    .later-geometric {
      --h: 124rem;
    }
    .later-precision {
      --h: 119rem;
    }
    .later-pixels {
      --h: 72rem;
    }
    .later-code {
      --h: 60rem;
    }
    .later-cheat {
      --h: 100rem;
    }
  }
  @media (min-width: 1000px) {
    .later-plane {
      --h: 184rem;
    }
    .later-transform {
      --h: 121rem;
    }
    .later-sphere {
      --h: 208rem;
    }
    .later-geometric {
      --h: 67.5rem;
    }
    .later-precision {
      --h: 103rem;
    }
    .later-pixels {
      --h: 82rem;
    }
    .later-code {
      --h: 61rem;
    }
    .later-cheat {
      --h: 89rem;
    }
  }
  @media (min-width: 1200px) {
    .later-plane {
      --h: 175rem;
    }
    .later-transform {
      --h: 108rem;
    }
    .later-sphere {
      --h: 197rem;
    }
    .later-geometric {
      --h: 65rem;
    }
    .later-precision {
      --h: 102rem;
    }
    .later-pixels {
      --h: 91rem;
    }
    .later-code {
      --h: 61rem;
    }
    .later-cheat {
      --h: 86rem;
    }
  }
</style>
