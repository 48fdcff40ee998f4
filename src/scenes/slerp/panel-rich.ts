/** Text with real subscripts in the scene's own DOM (HTML): `q_s` becomes q<sub>s</sub>. */
import { h } from '../../kit/dom';
import { richParts } from './strings';

/** The nodes of `text`, `x_y` set as x<sub>y</sub>. */
export function richNodes(text: string): (string | HTMLElement)[] {
  return richParts(text).map((p) => (typeof p === 'string' ? p : h('sub', {}, p.sub)));
}

/** Replaces an element's content with `text`, subscripts as <sub> (skipped when unchanged). */
export function setRich(el: HTMLElement, text: string): void {
  if (el.dataset.text === text) return;
  el.dataset.text = text;
  el.replaceChildren(...richNodes(text));
}
