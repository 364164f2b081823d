// Makes a live DOM subtree equal to a freshly built one by changing only what differs. A new
// number in a formula changes a few glyphs: replacing the whole KaTeX tree made the browser
// restyle and lay out every node of it (hundreds per formula, on every input); patched, only
// the changed text and its boxes are redone.

const TEXT = 3;
const COMMENT = 8;

/** Makes `target`'s children equal to `fresh`'s, moving nodes out of `fresh` where needed. */
export function patchChildren(target: Node, fresh: Node): void {
  let old = target.firstChild;
  let next = fresh.firstChild;
  while (old && next) {
    // Read the siblings first: patching may move `next` into `target` in place of `old`.
    const oldAfter: ChildNode | null = old.nextSibling;
    const nextAfter: ChildNode | null = next.nextSibling;
    patchNode(target, old, next);
    old = oldAfter;
    next = nextAfter;
  }
  while (old) {
    const after: ChildNode | null = old.nextSibling;
    target.removeChild(old);
    old = after;
  }
  while (next) {
    const after: ChildNode | null = next.nextSibling;
    target.appendChild(next);
    next = after;
  }
}

function patchNode(parent: Node, old: Node, next: Node): void {
  if (old.isEqualNode(next)) return;
  const same =
    old.nodeType === next.nodeType &&
    old.nodeName === next.nodeName &&
    (old as Element).namespaceURI === (next as Element).namespaceURI;
  if (!same) {
    parent.replaceChild(next, old);
    return;
  }
  if (old.nodeType === TEXT || old.nodeType === COMMENT) {
    old.nodeValue = next.nodeValue;
    return;
  }
  if (!isElement(old) || !isElement(next)) {
    parent.replaceChild(next, old);
    return;
  }
  patchAttributes(old, next);
  patchChildren(old, next);
}

function isElement(n: Node): n is Element {
  return n.nodeType === 1;
}

function patchAttributes(old: Element, next: Element): void {
  const had = old.attributes;
  for (let i = had.length - 1; i >= 0; i--) {
    const name = had[i]!.name;
    if (!next.hasAttribute(name)) old.removeAttribute(name);
  }
  const has = next.attributes;
  for (let i = 0; i < has.length; i++) {
    const { name, value } = has[i]!;
    if (old.getAttribute(name) === value) continue;
    // Through the CSSOM: the page's CSP forbids inline style set as an attribute.
    if (name === 'style') styleOf(old).cssText = styleOf(next).cssText;
    else old.setAttribute(name, value);
  }
}

function styleOf(el: Element): CSSStyleDeclaration {
  return (el as HTMLElement).style;
}
