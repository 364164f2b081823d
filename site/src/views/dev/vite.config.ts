// Builds the views' demo harness (site/views-demo.html) into site/src/views/dev/dist, leaving
// the page's own build (site/vite.config.ts, index.html only) untouched:
//   npx vite build -c site/src/views/dev/vite.config.ts
import { defineConfig, mergeConfig } from 'vite';
import { fileURLToPath } from 'node:url';
import page from '../../../vite.config';

const site = fileURLToPath(new URL('../../../', import.meta.url));

export default mergeConfig(
  page,
  defineConfig({
    build: {
      outDir: fileURLToPath(new URL('./dist', import.meta.url)),
      emptyOutDir: true,
      rollupOptions: { input: { demo: `${site}views-demo.html` } },
    },
  }),
);
