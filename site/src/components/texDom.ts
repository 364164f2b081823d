// Typesets TeX into an element and, for a formula shown before, changes only the DOM nodes whose
// part of the formula changed. KaTeX builds a tree of plain objects first (its "DOM tree"), then
// turns it into DOM nodes with toNode(): comparing the new object tree with the one the element
// was built from finds what changed without building (and comparing) a whole new DOM tree, most
// of the cost of re-typesetting a formula in which one number changed.
import { __domTree, __renderToDomTree, type KatexOptions } from 'katex';

/** A node of KaTeX's tree (HTML span, symbol, SVG, MathML node …): what this file relies on. */
export interface TexNode {
  toNode(): Node;
  readonly children?: readonly TexNode[];
  readonly [field: string]: unknown;
}

/**
 * Typesets `tex` into `target`, which must hold what an earlier call built from `previous`
 * (or anything, when `previous` is null: it is then replaced). Returns the tree to pass as
 * `previous` next time. Throws KaTeX's ParseError as katex.render does.
 */
export function typesetInto(
  target: Element,
  tex: string,
  options: KatexOptions,
  previous: TexNode | null,
): TexNode {
  const tree = build(tex, options);
  const live = target.firstChild;
  if (previous && live && live === target.lastChild) patchNode(target, live, previous, tree);
  else target.replaceChildren(tree.toNode());
  return tree;
}

/**
 * Trees built lately, by options and TeX (a Map keeps insertion order: the first is the oldest).
 * Stepping a value back and forth, or switching between presets, shows the same lines again;
 * a tree is never changed once built, so one built before serves as it is.
 */
const built = new Map<string, TexNode>();
/** About two screens of formulas in a few states each. */
const KEEP = 600;

function build(tex: string, options: KatexOptions): TexNode {
  const key = `${JSON.stringify(options)}\n${tex}`;
  let tree = built.get(key);
  if (tree) built.delete(key);
  else {
    tree = __renderToDomTree(tex, options);
    if (built.size >= KEEP) built.delete(built.keys().next().value!);
  }
  built.set(key, tree);
  return tree;
}

/** Makes `live` (built from `was`) what `now` builds, replacing only the subtrees that differ. */
function patchNode(parent: Node, live: Node, was: TexNode, now: TexNode): void {
  if (!sameShallow(was, now)) {
    // A new number is mostly glyphs whose text alone changed: change the text node's data.
    const text = textOnlyChange(live, was, now);
    if (text) text.data = now.text as string;
    else parent.replaceChild(now.toNode(), live);
    return;
  }
  const a = was.children ?? [];
  const b = now.children ?? [];
  if (a.length === 0 && b.length === 0) return;
  const run = textRun(live, a, b);
  if (run) {
    const text = b.map((n) => n.text as string).join('');
    if (run.data !== text) run.data = text;
    return;
  }
  if (!childrenMap(live, a, b)) {
    if (!sameDeep(a, b)) parent.replaceChild(now.toNode(), live);
    return;
  }
  let c = live.firstChild;
  for (let i = 0; i < a.length && c; i++) {
    const next: ChildNode | null = c.nextSibling;
    patchNode(live, c, a[i]!, b[i]!);
    c = next;
  }
}

/**
 * The one DOM text node of a MathML element whose children, in both trees, are text only. KaTeX
 * writes a number as one <mn> with a text child per character and joins them into one DOM text
 * node (KaTeX #3995), so a number with another count of characters changes that text, not the
 * element (without this, every new number replaced its <mn>).
 */
function textRun(live: Node, a: readonly TexNode[], b: readonly TexNode[]): Text | null {
  if (a.length === 0 || b.length === 0 || !a.every(isText) || !b.every(isText)) return null;
  const only = live.firstChild;
  return only && only === live.lastChild && isTextNode(only) ? only : null;
}

/**
 * Whether child i of `live` is the node built from child i of both trees. Only an element-like
 * node (one with attributes) appends one DOM node per child; a fragment inlines its children,
 * and a MathML node joins runs of text children into one text node (KaTeX #3995).
 */
function childrenMap(live: Node, a: readonly TexNode[], b: readonly TexNode[]): boolean {
  if (a.length !== b.length || live.childNodes.length !== a.length) return false;
  for (const list of [a, b])
    for (let i = 0; i < list.length; i++) {
      const n = list[i]!;
      if (n.children && !n.attributes) return false; // a fragment
      if (i > 0 && isText(n) && isText(list[i - 1]!)) return false;
    }
  return true;
}

/**
 * The text node `live` holds `was`'s text in, when `now` differs from `was` in its text alone and
 * builds the same shape: a MathML text node (a DOM text node), or a symbol (a text node, alone
 * or in a span whose look comes from fields that did not change).
 */
function textOnlyChange(live: Node, was: TexNode, now: TexNode): Text | null {
  if (typeof now.text !== 'string' || !sameExcept(was, now, 'text')) return null;
  if (isText(was) && isTextNode(live)) return live;
  if (was.constructor !== __domTree.SymbolNode) return null;
  if (isTextNode(live)) return live;
  const only = live.firstChild;
  return only && only === live.lastChild && isTextNode(only) ? only : null;
}

function isTextNode(n: Node): n is Text {
  return n.nodeType === 3;
}

/** A MathML text node: text, no children, no classes (a symbol node has classes). */
function isText(n: TexNode): boolean {
  return typeof n.text === 'string' && !n.children && !('classes' in n);
}

/** Same kind of node with the same fields, children aside. */
function sameShallow(a: TexNode, b: TexNode): boolean {
  return sameExcept(a, b, 'children');
}

/**
 * Same kind of node with the same fields, `skip` aside. Counts fields with `for…in` rather than
 * comparing Object.keys lists: the patch compares every node of every changed formula, and those
 * lists were a sixth of all the memory an input allocated (a heap profile), which the scavenger
 * then had to sweep during later inputs. KaTeX's nodes are class instances with no enumerable
 * inherited fields, so `for…in` sees exactly their own fields.
 */
function sameExcept(a: TexNode, b: TexNode, skip: string): boolean {
  if (a.constructor !== b.constructor) return false;
  let fields = 0;
  for (const k in a) {
    fields++;
    if (k !== skip && (!(k in b) || !sameValue(a[k], b[k]))) return false;
  }
  return fields === countFields(b);
}

function countFields(x: object): number {
  let n = 0;
  for (const _ in x) n++;
  return n;
}

function sameDeep(a: readonly TexNode[], b: readonly TexNode[]): boolean {
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) {
    const x = a[i]!;
    const y = b[i]!;
    if (!sameShallow(x, y) || !sameDeep(x.children ?? [], y.children ?? [])) return false;
  }
  return true;
}

/** Field values: primitives, arrays of them (classes) and flat records (style, attributes). */
function sameValue(x: unknown, y: unknown): boolean {
  if (x === y) return true;
  if (typeof x !== 'object' || typeof y !== 'object' || x === null || y === null) return false;
  if (Array.isArray(x) || Array.isArray(y)) {
    if (!Array.isArray(x) || !Array.isArray(y) || x.length !== y.length) return false;
    for (let i = 0; i < x.length; i++) if (x[i] !== y[i]) return false;
    return true;
  }
  const rx = x as Record<string, unknown>;
  const ry = y as Record<string, unknown>;
  // One level deep only: anything nested counts as different (rebuilt, never wrongly kept).
  let fields = 0;
  for (const k in rx) {
    fields++;
    if (rx[k] !== ry[k] || !(k in ry)) return false;
  }
  return fields === countFields(ry);
}
