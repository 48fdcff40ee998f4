/**
 * The page's header: the lab's name, the scene menu (the 1–9 keys' order), and the tools (language,
 * theme, Conventions, Share / embed, Keys). On a narrow screen the less-used tools (theme and the three
 * dialogs) fold into a menu behind one button, so that the header keeps to one row: a disclosure
 * (`aria-expanded`), Escape or a click elsewhere closes it and focus goes back to its button. Wide
 * screens show every tool in the row (header.css); the elements are the same ones.
 */
import type { ThemeName } from '../render/colors';
import { h } from '../kit/dom';
import { tr, type Lang, type SceneDefinition } from '../kit/types';
import type { DialogKind } from './dialogs';
import type { TextBinder, UiKey } from './i18n';
import { LANGS, THEMES } from './params';
import { SCENES } from './registry';
import type { StoreState } from './store';

export interface HeaderActions {
  lang(lang: Lang): void;
  theme(theme: ThemeName): void;
  scene(def: SceneDefinition): void;
  dialog(kind: DialogKind): void;
}

export interface Header {
  readonly element: HTMLElement;
  /** The scene menu (stage mode puts the step's name before it). */
  readonly menu: HTMLElement;
  /** The row of tools (stage mode puts its drawer button first). */
  readonly tools: HTMLElement;
  /** Shows the state's language, theme and scene. */
  render(state: StoreState): void;
}

const THEME_KEYS: Record<ThemeName, UiKey> = {
  light: 'themeLight',
  dark: 'themeDark',
  projector: 'themeProjector',
};

export function createHeader(tx: TextBinder, actions: HeaderActions): Header {
  const menuList = h('ol', { class: 'scene-menu-list' });
  const menu = tx(h('nav', { class: 'scene-menu chrome' }, menuList), 'scenes', 'aria-label');
  const langSelect = h('select', { class: 'tool-select', 'data-tool': 'lang' });
  for (const l of LANGS)
    langSelect.append(h('option', { value: l, title: l === 'en' ? 'English' : 'Español' }, l.toUpperCase()));
  const themeSelect = h('select', { class: 'tool-select', 'data-tool': 'theme' });
  for (const th of THEMES) themeSelect.append(tx(h('option', { value: th }), THEME_KEYS[th]));
  const dialogButton = (kind: DialogKind, key: UiKey, symbol?: string): HTMLButtonElement => {
    const b = h('button', { type: 'button', class: 'tool-button', 'data-tool': kind });
    if (symbol === undefined) tx(b, key);
    else {
      // A symbol in the row; in the narrow screen's menu its name is shown beside it.
      b.append(symbol, tx(h('span', { class: 'menu-only', 'aria-hidden': 'true' }), key));
      tx(b, key, 'aria-label');
      tx(b, key, 'title');
    }
    b.addEventListener('click', () => {
      more.close(true);
      actions.dialog(kind);
    });
    return b;
  };
  const hidden = (key: UiKey): HTMLElement => tx(h('span', { class: 'visually-hidden' }), key);
  const more = createToolsMenu(tx, [
    h('label', { class: 'tool-label' }, hidden('theme'), themeSelect),
    dialogButton('conventions', 'conventions'),
    dialogButton('share', 'share'),
    dialogButton('help', 'help', '?'),
  ]);
  const tools = h(
    'div',
    { class: 'tools' },
    h('label', { class: 'tool-label' }, hidden('language'), langSelect),
    more.button,
    more.panel,
  );
  const element = h(
    'header',
    { class: 'app-header chrome' },
    h(
      'div',
      { class: 'brand' },
      tx(h('h1', { class: 'brand-title' }), 'appTitle'),
      tx(h('p', { class: 'brand-tagline' }), 'appTagline'),
    ),
    menu,
    tools,
  );
  langSelect.addEventListener('change', () => actions.lang(langSelect.value as Lang));
  themeSelect.addEventListener('change', () => actions.theme(themeSelect.value as ThemeName));

  function renderMenu(def: SceneDefinition, l: Lang): void {
    menuList.replaceChildren();
    SCENES.forEach((s, i) => {
      const a = h('a', { href: `?scene=${s.id}`, 'data-scene': s.id, class: 'scene-link' });
      a.append(h('span', { class: 'scene-key', 'aria-hidden': 'true' }, String(i + 1)), ` ${tr(s.title, l)}`);
      a.title = tr(s.summary, l);
      if (s.id === def.id) a.setAttribute('aria-current', 'page');
      a.addEventListener('click', (e) => {
        if (e.ctrlKey || e.metaKey || e.shiftKey || e.button !== 0) return;
        e.preventDefault();
        actions.scene(s);
      });
      menuList.append(h('li', {}, a));
    });
  }

  return {
    element,
    menu,
    tools,
    render(state) {
      langSelect.value = state.common.lang;
      themeSelect.value = state.common.theme;
      renderMenu(state.def, state.common.lang);
    },
  };
}

interface ToolsMenu {
  readonly button: HTMLButtonElement;
  readonly panel: HTMLElement;
  /** Closes the menu; `refocus`: focus goes back to its button (the item that had it is hidden). */
  close(refocus: boolean): void;
}

/** The button that opens the less-used tools on a narrow screen, and the panel that holds them. */
function createToolsMenu(tx: TextBinder, items: HTMLElement[]): ToolsMenu {
  const panel = h('div', { class: 'tools-more', id: 'qlab-tools-more' }, ...items);
  const button = h(
    'button',
    {
      type: 'button',
      class: 'tool-button tools-toggle',
      'data-tool': 'more',
      'aria-expanded': 'false',
      'aria-controls': 'qlab-tools-more',
    },
    h('span', { 'aria-hidden': 'true' }, '⋯'),
  );
  tx(button, 'moreTools', 'aria-label');
  tx(button, 'moreTools', 'title');
  const isOpen = (): boolean => button.getAttribute('aria-expanded') === 'true';
  function setOpen(open: boolean): void {
    button.setAttribute('aria-expanded', String(open));
    panel.classList.toggle('is-open', open);
  }
  function close(refocus: boolean): void {
    if (!isOpen()) return;
    const inside = panel.contains(document.activeElement);
    setOpen(false);
    if (refocus || inside) button.focus();
  }
  button.addEventListener('click', () => {
    if (isOpen()) close(false);
    else {
      setOpen(true);
      panel.querySelector<HTMLElement>('select, button')?.focus();
    }
  });
  // Escape closes it (before stage mode's Escape, which closes the drawer); so does a click or a
  // focus move anywhere else.
  document.addEventListener('keydown', (e) => {
    if (e.key !== 'Escape' || !isOpen() || e.defaultPrevented) return;
    e.preventDefault();
    close(true);
  });
  document.addEventListener('pointerdown', (e) => {
    if (isOpen() && !panel.contains(e.target as Node) && !button.contains(e.target as Node)) close(false);
  });
  panel.addEventListener('focusout', (e) => {
    const to = e.relatedTarget as Node | null;
    if (to && !panel.contains(to) && to !== button) close(false);
  });
  return { button, panel, close };
}
