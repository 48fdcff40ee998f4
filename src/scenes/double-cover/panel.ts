/**
 * The double-cover scene's own panel (DOM only): the loop and belt buttons with the live angle, the
 * "use q / use −q" buttons, the table of the two points over the rotation, the link to Theorem 2.1's
 * proof, and a collapsed "How this is computed" aside. Text only through `textContent`.
 */
import { h } from '../../kit/dom';
import { fmt } from '../../kit/format';
import type { Lang } from '../../kit/types';
import { READOUT_KEYS, readout, sciText, type ReadoutKey } from './describe';
import type { DoubleCoverModel, DoubleCoverSnapshot } from './model';
import { ptext, type PanelKey } from './strings';

/** What the animation is doing, for the buttons' labels. */
export interface AnimationShown {
  readonly kind: 'loop' | 'untwist' | 'attempt' | null;
  readonly angleDeg: number;
  readonly tau: number;
}

export interface PanelHandlers {
  play(): void;
  untwist(): void;
  useQ(): void;
  useMinusQ(): void;
}

export interface Panel {
  /** Everything from a (stored) state: labels, table, notice, aside. */
  update(snap: DoubleCoverSnapshot, anim: AnimationShown): void;
  /** The animation's frame: the live angle and the table, from that frame's model. */
  showLive(m: DoubleCoverModel, angleDeg: number): void;
  /** The buttons' labels and pressed states. */
  showAnimation(anim: AnimationShown): void;
  dispose(): void;
}

export function createPanel(host: HTMLElement, initial: DoubleCoverSnapshot, on: PanelHandlers): Panel {
  let lang: Lang = initial.lang;
  const t = (key: PanelKey, slots?: Readonly<Record<string, string>>): string => ptext(key, lang, slots);

  const animHeading = h('h3', { class: 'dc-heading' });
  const playButton = h('button', { type: 'button', class: 'dc-play', 'aria-pressed': 'false' });
  const untwistButton = h('button', { type: 'button', class: 'dc-untwist', 'aria-pressed': 'false' });
  const animGroup = h('div', { class: 'dc-buttons', role: 'group' }, playButton, untwistButton);
  const live = h('p', { class: 'dc-live' });

  const pickHeading = h('h3', { class: 'dc-heading' });
  const useQText = h('span');
  const useMinusQText = h('span');
  const useQ = h(
    'button',
    { type: 'button', class: 'dc-use-q' },
    h('span', { class: 'dc-swatch dc-swatch-q', 'aria-hidden': 'true' }),
    useQText,
  );
  const useMinusQ = h(
    'button',
    { type: 'button', class: 'dc-use-minus-q' },
    h('span', { class: 'dc-swatch dc-swatch-mq', 'aria-hidden': 'true' }),
    useMinusQText,
  );
  const pickGroup = h('div', { class: 'dc-buttons', role: 'group' }, useQ, useMinusQ);
  const pickHint = h('p', { class: 'dc-hint' });

  const caption = h('caption');
  const tbody = h('tbody');
  const rows = {} as Record<ReadoutKey, { th: HTMLElement; td: HTMLElement }>;
  for (const key of READOUT_KEYS) {
    const th = h('th', { scope: 'row' });
    const td = h('td');
    tbody.append(h('tr', { class: `dc-${key}` }, th, td));
    rows[key] = { th, td };
  }
  const table = h('table', { class: 'dc-table' }, caption, tbody);
  const notice = h('p', { class: 'dc-notice', role: 'status' });

  const proof = h('a', { class: 'dc-proof' });
  const proofLine = h('p', { class: 'dc-hint' }, proof);
  const howSummary = h('summary');
  const howExact = h('p');
  const howProjection = h('p');
  const howMatrices = h('p');
  const how = h('details', { class: 'dc-how' }, howSummary, howExact, howProjection, howMatrices);

  const root = h(
    'section',
    { class: 'dc-panel' },
    animHeading,
    animGroup,
    live,
    pickHeading,
    pickGroup,
    pickHint,
    table,
    notice,
    proofLine,
    how,
  );
  host.append(root);

  playButton.addEventListener('click', on.play);
  untwistButton.addEventListener('click', on.untwist);
  useQ.addEventListener('click', on.useQ);
  useMinusQ.addEventListener('click', on.useMinusQ);

  let liveText = '';
  function showAngle(angleDeg: number): void {
    const s = t('angleNow', { angle: fmt(angleDeg, 1) });
    if (s !== liveText) live.textContent = liveText = s;
  }

  function showTable(m: DoubleCoverModel): void {
    for (const key of READOUT_KEYS) {
      const s = readout(key, m, lang);
      if (rows[key].td.textContent !== s) rows[key].td.textContent = s;
    }
  }

  function showAnimation(anim: AnimationShown): void {
    playButton.textContent =
      anim.kind === 'loop' ? t('pause') : anim.angleDeg >= 720 ? t('playFromZero') : t('play');
    playButton.setAttribute('aria-pressed', anim.kind === 'loop' ? 'true' : 'false');
    const beltBusy = anim.kind === 'untwist' || anim.kind === 'attempt';
    untwistButton.textContent = beltBusy
      ? t('pause')
      : anim.tau >= 1 && anim.angleDeg === 720
        ? t('retwist')
        : anim.angleDeg === 360
          ? t('untwistTry')
          : t('untwist');
    untwistButton.setAttribute('aria-pressed', beltBusy ? 'true' : 'false');
  }

  function update(snap: DoubleCoverSnapshot, anim: AnimationShown): void {
    lang = snap.lang;
    const m = snap.model;
    animHeading.textContent = t('animation');
    animGroup.setAttribute('aria-label', t('animation'));
    pickHeading.textContent = t('pickGroup');
    pickGroup.setAttribute('aria-label', t('pickGroup'));
    useQText.textContent = t('useQ');
    useMinusQText.textContent = t('useMinusQ');
    pickHint.textContent = t('pickHint');
    caption.textContent = t('tableCaption');
    for (const key of READOUT_KEYS) rows[key].th.textContent = t(key);
    notice.textContent = m.axisFellBack ? t('axisFallback') : '';
    notice.hidden = !m.axisFellBack;
    proof.textContent = t('proofLink');
    proof.setAttribute('href', `?scene=reflections&step=6&lang=${lang}`);
    howSummary.textContent = t('howHeading');
    howExact.textContent = t('howExact');
    howProjection.textContent = t('howProjection', {
      form: m.partsQ.useAccurateForm ? 'x(1 − a₀)/|x|²' : 'x/(1 + a₀)',
    });
    howMatrices.textContent = t('howMatrices', {
      agree: m.matrixDiff === 0 ? t('agreeExactly') : t('agreeTo', { diff: sciText(m.matrixDiff) }),
    });
    showAngle(anim.angleDeg);
    showTable(m);
    showAnimation(anim);
  }

  update(initial, { kind: null, angleDeg: initial.model.angleDeg, tau: initial.model.untwist });

  return {
    update,
    showLive(m, angleDeg) {
      showAngle(angleDeg);
      showTable(m);
    },
    showAnimation,
    dispose() {
      root.remove();
    },
  };
}
