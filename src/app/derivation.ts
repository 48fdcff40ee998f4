/**
 * The derivation panel: each `DerivationLine` as a KaTeX formula with its title, note and erratum.
 * KaTeX runs with `trust: false` and `throwOnError: false` (a bad template shows as `.katex-error`,
 * which the browser tests look for, instead of breaking the page); its CSS and fonts are bundled by
 * Vite from the katex package, so they come from the build, never from a CDN. Prose is plain text
 * (`textContent`). A line whose TeX did not change is not typeset again, so dragging a slider costs
 * only the lines whose numbers moved; during an animation (`live`) a line whose numbers alone moved
 * gets its new digits written in place (tex-live.ts), in its HTML, its MathML and its TeX annotation.
 * During an animation only the lines in view are brought up to date: a line's `tex` may be a getter
 * (the scenes' are), which the panel then does not call for a line out of the panel's view (but for
 * the step's highlighted lines, which the stage caption copies); a line that comes into view
 * mid-animation is brought up to date at the next live tick, and the animation's end (or printing
 * the page mid-animation) renders every line.
 */
import 'katex/dist/katex.min.css';
import { h, setAttr, setHidden, setText } from '../kit/dom';
import { t } from './i18n';
import type { NumberSlots } from './tex-live';
import { tr, type DerivationLine, type Lang } from '../kit/types';

const KATEX_OPTIONS = {
  displayMode: true,
  throwOnError: false,
  trust: false,
  strict: 'ignore',
  output: 'htmlAndMathml',
  maxSize: 50,
  maxExpand: 1000,
} as const;
const KATEX_DISPLAY = KATEX_OPTIONS;
const KATEX_INLINE = { ...KATEX_OPTIONS, displayMode: false } as const;

type Katex = typeof import('katex').default;
let katex: Katex | null = null;
/**
 * KaTeX is its own chunk, fetched in parallel with the scene's (it is not needed for the first 3D
 * frame); the panel typesets as soon as it arrives. Started when this module loads.
 */
export const katexReady: Promise<Katex> = import('katex').then((m) => (katex = m.default));

/**
 * Typesets TeX into an element (the only place the shell calls KaTeX); false until KaTeX is in.
 * KaTeX writes its markup as a string and the browser parses it: building the same tree node by node
 * from script (`katex.render`) makes a JS wrapper for every span, about four times the garbage per
 * formula, which during an animation's live numbers is most of what a frame allocates. The markup
 * is KaTeX's own, from our templates, with `trust: false` (no \href, no \htmlData, no raw HTML).
 */
export function renderTex(el: HTMLElement, tex: string, displayMode = true): boolean {
  if (!katex) return false;
  el.innerHTML = katex.renderToString(tex, displayMode ? KATEX_DISPLAY : KATEX_INLINE);
  return true;
}

const typesetInto = (el: HTMLElement, tex: string): void => void renderTex(el, tex);

type TexLive = typeof import('./tex-live');
/** How long after the first frame `warmUp` fetches tex-live.ts. */
const WARM_UP_DELAY_MS = 1000;
let texLive: TexLive | null = null;
let texLiveLoading: Promise<TexLive> | null = null;
/**
 * Writing an animation's numbers in place (tex-live.ts) is a chunk of its own: the first frame does
 * not need it. Fetched once the first scene is on screen (`warmUp`) or at an animation's first frame;
 * until it is in, a live line is typeset again, as any other.
 */
function loadTexLive(): Promise<TexLive> {
  texLiveLoading ??= import('./tex-live').then((m) => (texLive = m));
  return texLiveLoading;
}

interface LineView {
  root: HTMLElement;
  title: HTMLElement;
  math: HTMLElement;
  note: HTMLElement;
  erratum: HTMLElement;
  erratumText: HTMLElement;
  erratumLabel: HTMLElement;
  tex: string | null;
  /** Where the typeset `tex` shows its numbers (found on the first live frame; null: cannot patch). */
  slots: NumberSlots | null | undefined;
  /** Whether any of it is in view (an IntersectionObserver says; true until it has). */
  inView: boolean;
}

export interface DerivationPanel {
  readonly element: HTMLElement;
  /**
   * Shows the lines; only those whose TeX changed are typeset again. `live` (an animation's frame
   * values): the highlighted line is not scrolled into view (that reads layout, at the live rate).
   */
  render(lines: readonly DerivationLine[], lang: Lang, live?: boolean): void;
  clear(): void;
  /** The first scene is on screen: fetch what animations need (tex-live.ts), off the first load. */
  warmUp(): void;
}

export function createDerivationPanel(list: HTMLOListElement): DerivationPanel {
  const views: LineView[] = [];
  /** Lines rendered before KaTeX arrived: typeset them when it does. */
  let pending: { lines: readonly DerivationLine[]; lang: Lang } | null = null;
  void katexReady.then(() => {
    if (pending) panel.render(pending.lines, pending.lang);
  });
  /** The last live render's lines: printing mid-animation brings the lines out of view up to date. */
  let lastLive: readonly DerivationLine[] | null = null;
  /** Printing mid-animation: the formulas a live render passed by (the rest of each line is current). */
  const printAll = (): void => {
    const lines = lastLive;
    if (!lines) return;
    try {
      for (let i = 0; i < lines.length && i < views.length; i++) setFormula(views[i], lines[i].tex, true);
    } catch (err) {
      console.error(err); // a scene's TeX getter, run here outside the shell's render
    }
  };
  if (typeof window !== 'undefined') {
    window.addEventListener('beforeprint', printAll);
    // A PDF export switches to print media without beforeprint (see print.ts).
    window.matchMedia?.('print').addEventListener?.('change', (e) => e.matches && printAll());
  }
  const anchor = createAnchor(list);
  const byRoot = new WeakMap<Element, LineView>();
  const seen =
    typeof IntersectionObserver === 'function'
      ? new IntersectionObserver((entries) => {
          for (const e of entries) {
            const v = byRoot.get(e.target);
            if (v) v.inView = e.isIntersecting;
          }
        })
      : null;

  function makeLine(): LineView {
    const title = h('h3', { class: 'deriv-title' });
    const math = h('div', { class: 'deriv-math' });
    const note = h('p', { class: 'deriv-note' });
    const erratumLabel = h('strong');
    const erratumText = h('span');
    const erratum = h('p', { class: 'deriv-erratum' }, erratumLabel, ' ', erratumText);
    const root = h('li', { class: 'deriv-line' }, title, math, note, erratum);
    list.appendChild(root);
    const v: LineView = {
      root,
      title,
      math,
      note,
      erratum,
      erratumText,
      erratumLabel,
      tex: null,
      slots: undefined,
      inView: true,
    };
    byRoot.set(root, v);
    seen?.observe(root);
    return v;
  }

  /**
   * Shows `tex` in a line: typeset, or in an animation its digits written in place. False: KaTeX is
   * not in yet.
   */
  function setFormula(v: LineView, tex: string, live: boolean): boolean {
    if (v.tex === tex) return true;
    // An animation's frame: write the new digits into the typeset line if only numbers moved.
    if (live && v.tex !== null && !texLive) void loadTexLive();
    if (live && v.tex !== null && texLive) {
      if (v.slots === undefined) v.slots = texLive.numberSlots(v.math, v.tex, typesetInto);
      if (v.slots && texLive.patchNumbers(v.slots, tex)) {
        v.tex = tex;
        return true;
      }
    }
    if (!renderTex(v.math, tex)) return false;
    v.tex = tex;
    // New nodes: find them again on the next live frame (a line whose numbers could not be told
    // apart is not tried again until the motion ends).
    if (v.slots !== null || !live) v.slots = undefined;
    return true;
  }

  /** A line's part: its text, hidden when it has none (each written only when it changes). */
  function setPart(el: HTMLElement, text: string | undefined): void {
    setHidden(el, !text);
    setText(el, text ?? '');
  }

  const panel: DerivationPanel = {
    element: list,
    render(lines, lang, live = false) {
      pending = null;
      lastLive = live ? lines : null;
      while (views.length < lines.length) views.push(makeLine());
      while (views.length > lines.length) {
        const gone = views.pop()!;
        seen?.unobserve(gone.root);
        gone.root.remove();
      }
      let current: HTMLElement | null = null;
      lines.forEach((line, i) => {
        const v = views[i];
        setPart(v.title, line.title ? tr(line.title, lang) : undefined);
        // Out of view in an animation: its TeX is not even built (a getter), until it comes into view.
        // The step's own lines are always kept up to date: the stage caption shows a copy of one.
        const skip = live && !v.inView && !line.highlight && v.tex !== null;
        if (!skip && !setFormula(v, line.tex, live)) pending = { lines, lang };
        setPart(v.note, line.note ? tr(line.note, lang) : undefined);
        if (line.erratum) {
          setHidden(v.erratum, false);
          setPart(v.erratumLabel, `${t('erratum', lang)}:`);
          setPart(v.erratumText, tr(line.erratum, lang));
        } else setHidden(v.erratum, true);
        // Written only when they change: this runs at the live rate while something moves.
        v.root.classList.toggle('is-current', !!line.highlight);
        setAttr(v.root, 'aria-current', line.highlight ? 'step' : null);
        if (line.highlight) current ??= v.root;
      });
      if (!live) anchor.reveal(current);
    },
    clear() {
      pending = null;
      seen?.disconnect();
      for (const v of views) v.root.remove();
      views.length = 0;
    },
    warmUp() {
      // Once the page is idle after its first frame: the first load stays what the first frame needs.
      setTimeout(() => void loadTexLive(), WARM_UP_DELAY_MS);
    },
  };
  return panel;
}

/** Room between the side panel's sticky head and a line scrolled to, in CSS px. */
const REVEAL_GAP_PX = 8;

/**
 * Brings the step's highlighted line into the side panel's view (the panel scrolls as a whole; its
 * sticky head covers the top), without scrolling the page itself. A line scrolled to stays where it
 * landed while what is above it settles (KaTeX's fonts arriving, a formula above starting to scroll
 * sideways and taking a scrollbar's height: about 40 px off, else), until the reader scrolls.
 */
function createAnchor(list: HTMLElement): { reveal(line: HTMLElement | null): void } {
  let pinned: { line: HTMLElement; scroller: HTMLElement } | null = null;
  const headOf = (scroller: HTMLElement): number =>
    scroller.querySelector<HTMLElement>('.side-head')?.offsetHeight ?? 0;
  /** How far the line's top is below where a line scrolled to lands. */
  const offset = (line: HTMLElement, scroller: HTMLElement): number =>
    line.getBoundingClientRect().top -
    scroller.getBoundingClientRect().top -
    headOf(scroller) -
    REVEAL_GAP_PX;
  const settle = (): void => {
    if (!pinned) return;
    const { line, scroller } = pinned;
    if (!line.isConnected || !line.classList.contains('is-current')) pinned = null;
    else {
      const d = offset(line, scroller);
      if (Math.abs(d) >= 1) scroller.scrollTop += d;
    }
  };
  const sizes = typeof ResizeObserver === 'function' ? new ResizeObserver(settle) : null;
  sizes?.observe(list);
  const unpin = (): void => {
    pinned = null;
  };
  let watched: HTMLElement | null = null;
  return {
    reveal(line) {
      const scroller = list.closest<HTMLElement>('.side');
      // The same line rendered again (its numbers, KaTeX arriving) stays pinned where it landed.
      if (pinned && (pinned.line !== line || pinned.scroller !== scroller)) pinned = null;
      if (!line || !scroller || scroller.scrollHeight <= scroller.clientHeight) return;
      if (watched !== scroller) {
        watched = scroller;
        for (const type of ['wheel', 'touchstart', 'pointerdown', 'keydown'])
          scroller.addEventListener(type, unpin, { passive: true });
        const head = scroller.querySelector('.side-head');
        if (head) sizes?.observe(head);
      }
      const box = line.getBoundingClientRect();
      const view = scroller.getBoundingClientRect();
      if (pinned) settle();
      else if (box.top < view.top + headOf(scroller) || box.bottom > view.bottom) {
        scroller.scrollTop += offset(line, scroller);
        pinned = { line, scroller };
      }
    },
  };
}
