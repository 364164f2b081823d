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
  /* Each section's height as measured in the built page (px / 16, to half a rem) at 390, 600,
     800, 1100 and 1280 px wide, one per width band, so the page below keeps its place when a
     section arrives. Approximate: the prose reflows within a band. */
  .later {
    min-height: var(--h);
    box-sizing: border-box;
  }
  .later-plane {
    --h: 291.5rem;
  }
  .later-transform {
    --h: 203.5rem;
  }
  .later-sphere {
    --h: 322rem;
  }
  .later-geometric {
    --h: 136.5rem;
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
      --h: 248.5rem;
    }
    .later-transform {
      --h: 172rem;
    }
    .later-sphere {
      --h: 271.5rem;
    }
    .later-geometric {
      --h: 121.5rem;
    }
    .later-precision {
      --h: 129rem;
    }
    .later-pixels {
      --h: 69.5rem;
    }
    .later-code {
      --h: 61.5rem;
    }
    .later-cheat {
      --h: 222.5rem;
    }
  }
  @media (min-width: 700px) {
    .later-plane {
      --h: 236.5rem;
    }
    .later-transform {
      --h: 164rem;
    }
    .later-sphere {
      --h: 261rem;
    }
    .later-geometric {
      --h: 124.5rem;
    }
    .later-precision {
      --h: 124.5rem;
    }
    .later-pixels {
      --h: 71rem;
    }
    .later-code {
      --h: 60rem;
    }
    .later-cheat {
      --h: 101.5rem;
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
      --h: 208.5rem;
    }
    .later-geometric {
      --h: 67.5rem;
    }
    .later-precision {
      --h: 106.5rem;
    }
    .later-pixels {
      --h: 82.5rem;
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
      --h: 199rem;
    }
    .later-geometric {
      --h: 65.5rem;
    }
    .later-precision {
      --h: 105rem;
    }
    .later-pixels {
      --h: 89.5rem;
    }
    .later-code {
      --h: 61rem;
    }
    .later-cheat {
      --h: 87.5rem;
    }
  }
</style>
