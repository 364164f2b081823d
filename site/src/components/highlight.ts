// Syntax highlighting with Prism, loaded when the Code section needs it (or, once the whole page
// is up, ahead of time by lazy/offline.ts, so it works offline). Prism tokenises;
// the page builds the DOM from the tokens itself (no innerHTML anywhere).
import type PrismType from 'prismjs';

export type Lang = 'typescript' | 'glsl' | 'c' | 'rust' | 'python';

/** A token: plain text, or a typed span that may nest. */
export type Tok =
  string | { readonly type: string; readonly alias: string; readonly content: Tok[] };

let loading: Promise<typeof PrismType> | null = null;

async function loadPrism(): Promise<typeof PrismType> {
  // Prism highlights every <code class="language-…"> on load unless told it is manual.
  (globalThis as { Prism?: { manual: boolean; disableWorkerMessageHandler: boolean } }).Prism = {
    manual: true,
    disableWorkerMessageHandler: true,
  };
  const Prism = (await import('prismjs')).default;
  // Language definitions extend the global Prism; order matters (glsl and typescript build on others).
  await import('prismjs/components/prism-clike');
  await import('prismjs/components/prism-c');
  await import('prismjs/components/prism-glsl');
  await import('prismjs/components/prism-rust');
  await import('prismjs/components/prism-python');
  await import('prismjs/components/prism-javascript');
  await import('prismjs/components/prism-typescript');
  return Prism;
}

function convert(stream: PrismType.TokenStream): Tok[] {
  if (typeof stream === 'string') return [stream];
  if (!Array.isArray(stream)) return convert([stream]);
  return stream.map((t) =>
    typeof t === 'string'
      ? t
      : {
          type: t.type,
          alias: Array.isArray(t.alias) ? t.alias.join(' ') : (t.alias ?? ''),
          content: convert(t.content),
        },
  );
}

/** Prism with every language the page highlights, loaded once (now, if not yet). */
export function loadHighlighter(): Promise<typeof PrismType> {
  loading ??= loadPrism();
  return loading;
}

/** Tokens of `code` in `lang`. */
export async function tokenize(code: string, lang: Lang): Promise<Tok[]> {
  const Prism = await loadHighlighter();
  const grammar = Prism.languages[lang];
  if (!grammar) return [code];
  return convert(Prism.tokenize(code, grammar));
}
