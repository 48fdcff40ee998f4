/**
 * Notices: small dismissible messages that say which input was ignored. Text only (`textContent`);
 * the notice carries a parameter's name, shortened, never its value. Its own chunk: loaded only when
 * there is something to say. The text itself is in notices.json (the translators' file).
 */
import { h } from '../kit/dom';
import { fill } from '../kit/format';
import strings from './notices.json' with { type: 'json' };
import type { Lang, Texts } from '../kit/types';

/** The notices' strings in both languages; `{name}` and the reason's slots are filled as text. */
export const NOTICE_TEXT: Texts<keyof typeof strings.NOTICE_TEXT> = strings.NOTICE_TEXT;

export type NoticeKey = keyof typeof NOTICE_TEXT;

/** A notice about an ignored input, language-independent until the page renders it. */
export interface Notice {
  readonly key: NoticeKey;
  readonly vars: Readonly<Record<string, string | number>>;
}

/** A notice as a sentence in a language. Pure: the unit tests call it. */
export function noticeText(n: Notice, lang: Lang): string {
  const vars: Record<string, string | number> = {};
  const whyVars: Record<string, string | number> = {};
  for (const [k, v] of Object.entries(n.vars)) {
    if (k.startsWith('why.')) whyVars[k.slice(4)] = v;
    else vars[k] = v;
  }
  if (typeof vars.why === 'string' && vars.why in NOTICE_TEXT)
    vars.why = fill(NOTICE_TEXT[vars.why as NoticeKey][lang], whyVars);
  return fill(NOTICE_TEXT[n.key][lang], vars);
}

/** At most this many notices are listed at once (the rest are summarised by the first ones). */
const MAX_SHOWN = 6;

export interface NoticeArea {
  add(notices: readonly Notice[]): void;
  setLang(lang: Lang): void;
  clear(): void;
}

export function createNoticeArea(el: HTMLElement, initialLang: Lang): NoticeArea {
  let lang = initialLang;
  const shown: { notice: Notice; text: HTMLElement; button: HTMLButtonElement }[] = [];

  function render(item: (typeof shown)[number]): void {
    item.text.textContent = noticeText(item.notice, lang);
    item.button.setAttribute('aria-label', NOTICE_TEXT.dismiss[lang]);
    item.button.title = NOTICE_TEXT.dismiss[lang];
  }

  return {
    add(notices) {
      for (const notice of notices) {
        const text = noticeText(notice, 'en');
        if (shown.some((s) => noticeText(s.notice, 'en') === text)) continue;
        if (shown.length >= MAX_SHOWN) break;
        const span = h('span');
        const button = h('button', { type: 'button', class: 'notice-dismiss' }, '×');
        const box = h('div', { class: 'notice', role: 'status' }, span, button);
        const item = { notice, text: span, button };
        button.addEventListener('click', () => {
          box.remove();
          shown.splice(shown.indexOf(item), 1);
          el.hidden = shown.length === 0;
        });
        shown.push(item);
        render(item);
        el.appendChild(box);
      }
      el.hidden = shown.length === 0;
    },
    setLang(l) {
      lang = l;
      for (const s of shown) render(s);
    },
    clear() {
      el.replaceChildren();
      shown.length = 0;
      el.hidden = true;
    },
  };
}
