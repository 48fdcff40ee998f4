/**
 * The reveal.js plugin, built to `dist/reveal-qlab.js` (it includes the embed kit, so a deck needs
 * this one script): `Reveal.initialize({ plugins: [RevealQlab] })`.
 *
 * On a slide that holds an embedded scene (`<div data-qlab="scene=slerp&step=1">`), the clicker's
 * next and previous first walk the scene's steps, then move to the next or previous slide, as
 * fragments do: the plugin gives the slide one invisible fragment per step after the first and keeps
 * the scene's step equal to 1 + the number of those fragments shown. Leaving the slide keeps the
 * frame and its state; coming back from the following slide arrives at the scene's last step, as
 * reveal.js does with fragments. In the overview and in the print view (PDF export) each scene is
 * shown as a still image of its view (asked from the frame with `qlab:get-image`). A scene on a slide
 * not shown yet loads but draws only when its slide is shown: its step fragments are added then
 * (at once when the author gives `data-qlab-steps`).
 */
import { optionsFromElement, QuaternionLab, type Lab, type LabState } from './kit';

interface RevealEvent {
  readonly currentSlide?: HTMLElement;
  readonly fragment?: HTMLElement;
}

/** The part of reveal.js's API the plugin uses. */
interface RevealDeck {
  on(type: string, fn: (e: RevealEvent) => void): void;
  getCurrentSlide(): HTMLElement | undefined;
  syncFragments(slide: HTMLElement): HTMLElement[];
  /** reveal.js 6 (older versions: isPrintingPDF). */
  isPrintView?(): boolean;
  isPrintingPDF?(): boolean;
  isOverview(): boolean;
}

interface SlideLab {
  readonly slide: HTMLElement;
  readonly host: HTMLElement;
  readonly lab: Lab;
  steps: number;
  shown: number;
  still: HTMLImageElement | null;
}

const FRAGMENT_CLASS = 'qlab-step';

/** The scene's step count: `data-qlab-steps` if the author limits it, else what the frame says. */
function stepsOf(host: HTMLElement, state: LabState): number {
  const declared = Number(host.dataset.qlabSteps);
  if (Number.isInteger(declared) && declared >= 1) return Math.min(declared, state.steps);
  return Math.max(1, state.steps);
}

function addFragments(deck: RevealDeck, entry: SlideLab): void {
  for (const f of entry.slide.querySelectorAll(`.${FRAGMENT_CLASS}`)) f.remove();
  for (let k = 2; k <= entry.steps; k++) {
    const f = document.createElement('span');
    f.className = `fragment ${FRAGMENT_CLASS}`;
    f.dataset.qlabStep = String(k);
    f.setAttribute('aria-hidden', 'true');
    entry.slide.append(f);
  }
  deck.syncFragments(entry.slide);
}

/** The scene's step for the fragments shown on its slide. */
function targetStep(entry: SlideLab): number {
  return 1 + entry.slide.querySelectorAll(`.${FRAGMENT_CLASS}.visible`).length;
}

async function showStill(entry: SlideLab): Promise<void> {
  const frame = entry.lab.iframe;
  if (!frame?.contentWindow) return;
  const origin = new URL(frame.src).origin;
  const url = await new Promise<string | null>((resolve) => {
    const id = `qlab-still-${Math.random().toString(36).slice(2)}`;
    const timer = window.setTimeout(() => finish(null), 5000);
    function finish(v: string | null): void {
      clearTimeout(timer);
      window.removeEventListener('message', onMessage);
      resolve(v);
    }
    function onMessage(e: MessageEvent): void {
      const d = e.data as { type?: string; id?: string; dataUrl?: unknown } | null;
      if (e.source !== frame?.contentWindow || d?.type !== 'qlab:image' || d.id !== id) return;
      finish(typeof d.dataUrl === 'string' && d.dataUrl.startsWith('data:image/') ? d.dataUrl : null);
    }
    window.addEventListener('message', onMessage);
    frame.contentWindow?.postMessage({ type: 'qlab:get-image', id }, origin);
  });
  if (!url) return;
  const img = entry.still ?? document.createElement('img');
  img.src = url;
  img.alt = frame.title;
  img.className = 'qlab-still';
  img.style.width = '100%';
  img.style.display = 'block';
  entry.still = img;
  if (!img.isConnected) entry.host.prepend(img);
  frame.style.display = 'none';
}

function hideStill(entry: SlideLab): void {
  entry.still?.remove();
  const frame = entry.lab.iframe;
  if (frame) frame.style.display = 'block';
}

export const RevealQlab = {
  id: 'qlab',
  async init(deck: RevealDeck): Promise<void> {
    const entries: SlideLab[] = [];
    const hosts = document.querySelectorAll<HTMLElement>('.reveal .slides section [data-qlab]');
    for (const host of hosts) {
      const slide = host.closest('section');
      if (!slide) continue;
      // The kit may already have made this div an embed (it scans the page when it loads): reuse it.
      const lab = await QuaternionLab.embed(host, { ...optionsFromElement(host), lazy: false });
      entries.push({ slide, host, lab, steps: 1, shown: 1, still: null });
    }

    async function sync(entry: SlideLab): Promise<void> {
      const step = targetStep(entry);
      if (step === entry.shown) return;
      entry.shown = step;
      await entry.lab.step(step);
    }
    function syncSlide(slide: HTMLElement | undefined): void {
      for (const e of entries) if (e.slide === slide) void sync(e).catch((err) => console.error(err));
    }

    deck.on('fragmentshown', (e) => syncSlide(e.fragment?.closest('section') ?? deck.getCurrentSlide()));
    deck.on('fragmenthidden', (e) => syncSlide(e.fragment?.closest('section') ?? deck.getCurrentSlide()));
    deck.on('slidechanged', (e) => syncSlide(e.currentSlide));
    deck.on('overviewshown', () => {
      for (const e of entries) void showStill(e);
    });
    deck.on('overviewhidden', () => {
      for (const e of entries) hideStill(e);
    });

    // Each scene's step count: from `data-qlab-steps` at once, else from the frame once it is ready
    // (a frame on a slide not shown yet loads but draws nothing until its slide is shown). The deck
    // does not wait for the frames.
    for (const entry of entries) {
      const declared = Number(entry.host.dataset.qlabSteps);
      if (Number.isInteger(declared) && declared >= 1) {
        entry.steps = declared;
        addFragments(deck, entry);
      }
      void entry.lab.ready
        .then(() => entry.lab.get())
        .then(async (state) => {
          const steps = stepsOf(entry.host, state);
          entry.shown = Number(state.params.step) || 1;
          if (steps !== entry.steps || !entry.slide.querySelector(`.${FRAGMENT_CLASS}`)) {
            entry.steps = steps;
            addFragments(deck, entry);
          }
          if (deck.isPrintView?.() ?? deck.isPrintingPDF?.()) await showStill(entry);
          syncSlide(deck.getCurrentSlide());
        })
        .catch((err) => console.error(err));
    }
  },
};

declare global {
  interface Window {
    RevealQlab?: typeof RevealQlab;
  }
}

if (typeof window !== 'undefined') window.RevealQlab = RevealQlab;
