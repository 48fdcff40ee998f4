/** A tiny element builder: attributes and text only (no HTML strings anywhere in the shell). */
export function h<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  attrs: Readonly<Record<string, string | boolean | undefined>> = {},
  ...children: (Node | string | null | undefined)[]
): HTMLElementTagNameMap[K] {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === false) continue;
    if (k === 'class') el.className = String(v);
    else el.setAttribute(k, v === true ? '' : v);
  }
  for (const c of children) if (c !== null && c !== undefined) el.append(c);
  return el;
}

const SVG_NS = 'http://www.w3.org/2000/svg';

/** The SVG twin of `h`: an element in the SVG namespace, attributes (numbers allowed) and children. */
export function svg<K extends keyof SVGElementTagNameMap>(
  tag: K,
  attrs: Readonly<Record<string, string | number | boolean | undefined>> = {},
  ...children: (Node | string | null | undefined)[]
): SVGElementTagNameMap[K] {
  const el = document.createElementNS(SVG_NS, tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === false) continue;
    el.setAttribute(k, v === true ? '' : String(v));
  }
  for (const c of children) if (c !== null && c !== undefined) el.append(c);
  return el;
}

// ---------- Writes that skip what is already there ----------
// A panel updated at the live rate (10 Hz while something moves) writes mostly what it wrote last
// time. Writing a text again replaces its node, and the browser lays out and repaints the element
// as if it had changed; on a classroom PC or a phone that repaint is a large part of a frame. These
// write only a difference.

/** What `setText` last wrote to each node (reading `textContent` back would make a new string). */
const textWritten = new WeakMap<Node, string>();

/**
 * Sets `el`'s text when it differs from what `setText` last wrote there. Write the element's text
 * only through this function, or the remembered text goes stale.
 */
export function setText(el: Node, text: string): void {
  if (textWritten.get(el) === text) return;
  el.textContent = text;
  textWritten.set(el, text);
}

/** Sets (a string) or removes (null) an attribute when that changes it. */
export function setAttr(el: Element, name: string, value: string | null): void {
  if (el.getAttribute(name) === value) return;
  if (value === null) el.removeAttribute(name);
  else el.setAttribute(name, value);
}

/** Shows or hides an element (its `hidden` attribute) when that changes it. */
export function setHidden(el: HTMLElement, hidden: boolean): void {
  if (el.hidden !== hidden) el.hidden = hidden;
}

/** Enables or disables a control when that changes it. */
export function setDisabled(
  el: HTMLButtonElement | HTMLInputElement | HTMLSelectElement,
  disabled: boolean,
): void {
  if (el.disabled !== disabled) el.disabled = disabled;
}

/** Whether an element is in view, as `watchInView` keeps it. */
export interface InView {
  readonly inView: boolean;
  dispose(): void;
}

/**
 * Keeps whether `element` is in view (an IntersectionObserver says; true until it has, and always
 * where the browser has none), and calls `onEnter` each time it comes into view. What waits while
 * it is out of sight (a live update during an animation) catches up in `onEnter`.
 */
export function watchInView(element: Element, onEnter: () => void): InView {
  let inView = true;
  const seen =
    typeof IntersectionObserver === 'function'
      ? new IntersectionObserver((entries) => {
          inView = entries[entries.length - 1].isIntersecting;
          if (inView) onEnter();
        })
      : null;
  seen?.observe(element);
  return {
    get inView() {
      return inView;
    },
    dispose: () => seen?.disconnect(),
  };
}
