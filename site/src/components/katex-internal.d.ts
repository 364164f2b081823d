// KaTeX's tree-building entry point and its node classes: named exports of the package's module
// (and of its sources), absent from its published types. texDom.ts patches the page's formulas
// from the tree it returns.
import type { TexNode } from './texDom';

declare module 'katex' {
  export function __renderToDomTree(expression: string, options?: KatexOptions): TexNode;
  /** The classes of KaTeX's HTML tree (texDom.ts compares constructors with them). */
  export const __domTree: { readonly SymbolNode: abstract new (...args: never[]) => unknown };
}
