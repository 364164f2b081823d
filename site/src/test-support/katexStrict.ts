// Typesets a derivation line the way the page's tests require: strict, no trust, errors thrown.
import katex from 'katex';

export function renderStrict(tex: string): void {
  katex.renderToString(tex, {
    trust: false,
    strict: 'error',
    throwOnError: true,
    displayMode: true,
  });
}
