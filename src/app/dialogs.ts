/**
 * The three dialogs (presenter keys, conventions, share / embed), loaded on first use so that their
 * code and prose stay out of the first load. Text only (`textContent`); the share fields are form
 * values, never HTML. The text itself is in dialogs.json (the translators' file).
 */
import type { ColorToken } from '../render/colors';
import { h } from '../kit/dom';
import strings from './dialogs.json' with { type: 'json' };
import type { Lang, Texts } from '../kit/types';

/** The dialogs' strings in both languages (a unit test checks every entry). */
export const DIALOG_TEXT: Texts<keyof typeof strings.DIALOG_TEXT> = strings.DIALOG_TEXT;

type Key = keyof typeof DIALOG_TEXT;

/**
 * The colour legend of the Conventions dialog: what each token means, in the legend's order (every
 * token but `bodyAccent`, a shade of the body; a unit test checks the list is complete). Here, in the
 * dialogs' chunk, not in colors.ts, so the first load does not carry it.
 */
export const COLOR_LEGEND: Texts<Exclude<ColorToken, 'bodyAccent'>> = strings.COLOR_LEGEND;
export type DialogKind = 'help' | 'conventions' | 'share';

export interface ShareInfo {
  url: string;
  iframe: string;
}

export interface Dialogs {
  toggle(kind: DialogKind, share?: ShareInfo): void;
  setLang(lang: Lang): void;
}

const KEYS: [string, Key][] = [
  ['→  PageDown  Space', 'keyNext'],
  ['←  PageUp', 'keyPrev'],
  ['Home  End', 'keyFirstLast'],
  ['F', 'keyFullscreen'],
  ['V', 'keyStage'],
  ['B', 'keyBlank'],
  ['P', 'keyProjector'],
  ['?', 'keyHelp'],
  ['1 – 9', 'keyScene'],
  ['Esc', 'keyEscape'],
];

const CONVENTIONS: Key[] = [
  'convOrder',
  'convHamilton',
  'convActive',
  'convRightHand',
  'convMatrices',
  'convEuler',
  'convReflections',
  'convColors',
];

export function createDialogs(root: HTMLElement, initialLang: Lang): Dialogs {
  let lang = initialLang;
  const nodes: { el: HTMLElement; key: Key; attr?: string }[] = [];
  const tx = <E extends HTMLElement>(el: E, key: Key, attr?: string): E => {
    nodes.push({ el, key, attr });
    return el;
  };

  function makeDialog(cls: string, titleKey: Key): { dialog: HTMLDialogElement; body: HTMLElement } {
    const titleId = `${cls}-title`;
    const close = h('button', { type: 'button', class: 'dialog-close' }, '×');
    tx(close, 'close', 'aria-label');
    tx(close, 'close', 'title');
    const body = h('div', { class: 'dialog-body' });
    const dialog = h(
      'dialog',
      { class: `dialog ${cls}`, 'aria-labelledby': titleId },
      h('div', { class: 'dialog-head' }, tx(h('h2', { id: titleId }), titleKey), close),
      body,
    );
    close.addEventListener('click', () => dialog.close());
    dialog.addEventListener('click', (e) => {
      if (e.target === dialog) dialog.close();
    });
    root.appendChild(dialog);
    return { dialog, body };
  }

  const help = makeDialog('help-dialog', 'helpTitle');
  const keyList = h('dl', { class: 'key-list' });
  for (const [k, key] of KEYS) keyList.append(h('dt', {}, h('kbd', {}, k)), tx(h('dd', {}), key));
  help.body.append(keyList, tx(h('p', { class: 'dialog-note' }), 'keysNote'));

  const conv = makeDialog('conventions-dialog', 'convTitle');
  const convList = h('ul', { class: 'conv-list' });
  for (const key of CONVENTIONS) convList.append(tx(h('li', {}), key));
  // The colour legend: a list of the meanings (text in the panel's ink, so it reads on the dialog's
  // ground in every theme), each after a swatch of the token's line colour (aria-hidden: the text
  // says it all). The swatches are var(--c-<token>-line), so they follow the theme.
  const legend = tx(h('ul', { class: 'color-legend' }), 'legendLabel', 'aria-label');
  const legendItems = (Object.keys(COLOR_LEGEND) as (keyof typeof COLOR_LEGEND)[]).map((token) => {
    const swatch = h('span', { class: 'color-swatch', 'aria-hidden': 'true' });
    swatch.style.setProperty('--swatch', `var(--c-${token}-line)`);
    const name = h('span', { class: 'color-name' });
    legend.append(h('li', { 'data-token': token }, swatch, name));
    return { role: COLOR_LEGEND[token], name };
  });
  conv.body.append(convList, legend);

  const share = makeDialog('share-dialog', 'shareTitle');
  const shareUrl = h('input', {
    type: 'text',
    readonly: true,
    class: 'share-field',
    id: 'share-url',
    spellcheck: 'false',
  });
  const shareIframe = h('textarea', {
    readonly: true,
    class: 'share-field',
    id: 'share-iframe',
    rows: '4',
    spellcheck: 'false',
  });
  const copyUrl = tx(h('button', { type: 'button', class: 'tool-button', 'data-copy': 'url' }), 'copy');
  const copyIframe = tx(h('button', { type: 'button', class: 'tool-button', 'data-copy': 'iframe' }), 'copy');
  const copyStatus = h('p', { class: 'dialog-note', 'aria-live': 'polite' });
  share.body.append(
    h('label', { for: 'share-url', class: 'share-label' }, tx(h('span', {}), 'shareUrl')),
    h('div', { class: 'share-row' }, shareUrl, copyUrl),
    h('label', { for: 'share-iframe', class: 'share-label' }, tx(h('span', {}), 'shareIframe')),
    h('div', { class: 'share-row' }, shareIframe, copyIframe),
    copyStatus,
  );
  const copy = async (field: HTMLInputElement | HTMLTextAreaElement): Promise<void> => {
    try {
      await navigator.clipboard.writeText(field.value);
      copyStatus.textContent = DIALOG_TEXT.copied[lang];
    } catch {
      field.select();
      copyStatus.textContent = DIALOG_TEXT.copyFailed[lang];
    }
  };
  copyUrl.addEventListener('click', () => void copy(shareUrl));
  copyIframe.addEventListener('click', () => void copy(shareIframe));

  const all = { help: help.dialog, conventions: conv.dialog, share: share.dialog };

  function setLang(l: Lang): void {
    lang = l;
    for (const { role, name } of legendItems) name.textContent = role[l];
    for (const { el, key, attr } of nodes) {
      const text = DIALOG_TEXT[key][lang];
      if (attr) el.setAttribute(attr, text);
      else el.textContent = text;
    }
  }
  setLang(lang);

  return {
    toggle(kind, info) {
      const d = all[kind];
      if (d.open) {
        d.close();
        return;
      }
      for (const other of Object.values(all)) if (other.open) other.close();
      if (kind === 'share' && info) {
        shareUrl.value = info.url;
        shareIframe.value = info.iframe;
        copyStatus.textContent = '';
      }
      d.showModal();
    },
    setLang,
  };
}
