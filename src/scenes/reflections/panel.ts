/**
 * The scene's own panel (beside the derivation), DOM only: the classification readout with its
 * notes, the motion's Play and Repeat buttons, at the proof (step 6) a link to the statement of
 * Theorem 2.1, and "a rigid motion into four planes": axis, point, angle and slide typed by the user,
 * handed to scene.ts, which turns them into n1..n4, d1..d4. Text through textContent only; every
 * control labelled and keyboard-operable.
 */
import { fill } from '../../kit/format';
import { h } from '../../kit/dom';
import { tr, type Lang, type Text } from '../../kit/types';
import type { Vec3 } from '../../math';
import { PANEL as P, THEOREM_STATEMENT_STEP, type PanelKey } from './strings';

export interface PanelHandlers {
  play(): void;
  toggleRepeat(): void;
  /** The user asked for this motion as four planes; returns an error text or null. */
  decompose(axis: Vec3, point: Vec3, angleDeg: number, slide: number): Text | null;
}

export interface Panel {
  setLang(lang: Lang): void;
  setReadout(kind: string, detail: string, notes: readonly string[]): void;
  setMotion(canPlay: boolean, playing: boolean, repeating: boolean): void;
  /** Shows the link to Theorem 2.1's statement (at the proof). */
  setProofLink(shown: boolean): void;
  dispose(): void;
}

/** Where the statement of Theorem 2.1 is shown: the double-cover scene's step. */
export const STATEMENT_HREF = `?scene=double-cover&step=${THEOREM_STATEMENT_STEP}`;

export function createPanel(container: HTMLElement, lang: Lang, cb: PanelHandlers): Panel {
  const texts: [HTMLElement, PanelKey][] = [];
  const t = <E extends HTMLElement>(e: E, key: PanelKey): E => {
    texts.push([e, key]);
    return e;
  };

  const kindEl = h('p', { class: 'refl-kind', 'data-testid': 'refl-kind' });
  const detailEl = h('p', { class: 'refl-detail' });
  const notesEl = h('ul', { class: 'refl-notes' });
  const readout = h('div', { class: 'refl-readout', 'aria-live': 'polite' }, kindEl, detailEl, notesEl);

  const playBtn = h('button', { class: 'refl-play', type: 'button' });
  playBtn.addEventListener('click', () => cb.play());
  const repeatBtn = t(
    h('button', { class: 'refl-repeat', type: 'button', 'aria-pressed': 'false' }),
    'repeat',
  );
  repeatBtn.addEventListener('click', () => cb.toggleRepeat());
  const motionRow = h('div', { class: 'refl-row' }, playBtn, repeatBtn);
  const noMotion = t(h('p', { class: 'refl-note' }), 'noMotion');

  const proofLink = h('a', {
    class: 'refl-link',
    href: STATEMENT_HREF,
    'data-testid': 'refl-statement-link',
  });
  const proofRow = h('p', { class: 'refl-link-row' }, proofLink);
  proofRow.hidden = true;

  // The decomposition form, folded by default so that the derivation keeps its room.
  let uid = 0;
  const form = h('form', { class: 'refl-form' });
  const field = (key: PanelKey, values: readonly number[], step: string): HTMLInputElement[] => {
    const legend = t(h('legend', { class: 'refl-legend', id: `refl-legend-${++uid}` }), key);
    const fs = h('fieldset', { class: 'refl-fieldset' }, legend);
    const names = values.length === 3 ? ['x', 'y', 'z'] : [''];
    const inputs = values.map((v, i) => {
      const id = `refl-in-${++uid}`;
      const input = h('input', {
        class: 'refl-input',
        id,
        type: 'number',
        step,
        value: String(v),
        inputmode: 'decimal',
        'aria-labelledby': names[i] === '' ? legend.id : undefined,
      });
      fs.append(h('label', { class: 'refl-label', for: id }, names[i]), input);
      return input;
    });
    fs.dataset.field = inputs[0].id;
    form.append(fs);
    return inputs;
  };
  const axisIn = field('axis', [0, 0, 1], '0.1');
  const pointIn = field('point', [1, 0, 0], '0.1');
  const [angleIn] = field('angle', [120], '5');
  const [slideIn] = field('slide', [1], '0.1');
  const submit = t(h('button', { class: 'refl-decompose', type: 'submit' }), 'decompose');
  const error = h('p', { class: 'refl-error', role: 'alert' });
  error.hidden = true;
  form.append(submit, error);
  const details = h(
    'details',
    { class: 'refl-details' },
    t(h('summary', { class: 'refl-summary', 'data-testid': 'refl-decompose-toggle' }), 'decomposeHeading'),
    t(h('p', { class: 'refl-help' }), 'decomposeHelp'),
    form,
  );

  const root = h(
    'div',
    { class: 'refl-panel' },
    t(h('h3', { class: 'refl-heading' }), 'heading'),
    readout,
    proofRow,
    t(h('h3', { class: 'refl-heading' }), 'motion'),
    motionRow,
    noMotion,
    details,
  );

  let lastError: Text | null = null;
  let currentLang = lang;
  let playingNow = false;

  const read = (inputs: HTMLInputElement[]): number[] => inputs.map((i) => Number(i.value));
  form.addEventListener('submit', (e) => {
    e.preventDefault();
    const [ux, uy, uz] = read(axisIn);
    const [px, py, pz] = read(pointIn);
    lastError = cb.decompose([ux, uy, uz], [px, py, pz], Number(angleIn.value), Number(slideIn.value));
    showError();
  });
  function showError(): void {
    error.hidden = lastError === null;
    error.textContent = lastError ? tr(lastError, currentLang) : '';
  }

  container.appendChild(root);

  function setLang(l: Lang): void {
    currentLang = l;
    for (const [e, key] of texts) e.textContent = tr(P[key], l);
    playBtn.textContent = tr(playingNow ? P.playing : P.play, l);
    proofLink.textContent = fill(tr(P.statementLink, l), { step: THEOREM_STATEMENT_STEP });
    // The same language on the other side of the link (English is the page's default).
    proofLink.setAttribute('href', l === 'en' ? STATEMENT_HREF : `${STATEMENT_HREF}&lang=${l}`);
    showError();
  }
  setLang(lang);

  return {
    setLang,
    setReadout(kind, detail, notes) {
      if (kindEl.textContent !== kind) kindEl.textContent = kind;
      if (detailEl.textContent !== detail) detailEl.textContent = detail;
      const same =
        notesEl.childElementCount === notes.length &&
        notes.every((n, i) => notesEl.children[i].textContent === n);
      if (!same) notesEl.replaceChildren(...notes.map((n) => h('li', {}, n)));
    },
    setMotion(canPlay, playing, repeating) {
      playingNow = playing;
      playBtn.disabled = !canPlay || playing;
      repeatBtn.disabled = !canPlay;
      repeatBtn.setAttribute('aria-pressed', String(repeating));
      noMotion.hidden = canPlay;
      // An odd count has no motion: keep the note, drop the buttons (room for the derivation).
      motionRow.hidden = !canPlay;
      playBtn.textContent = tr(playing ? P.playing : P.play, currentLang);
    },
    setProofLink(shown) {
      proofRow.hidden = !shown;
    },
    dispose() {
      root.remove();
    },
  };
}
