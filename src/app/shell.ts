/**
 * The app shell: wires its parts together. The store (store.ts) holds the validated state and the
 * URL; the page chrome (chrome.ts) shows it and sends the reader's changes to the store; the scene
 * lifecycle (lifecycle.ts) loads, mounts, updates and disposes the scene; the embed side (embed.ts)
 * answers the postMessage protocol and pauses or releases the view when it is out of sight. Data
 * flows one way: URL / controls / messages -> store (validated) -> view, derivation and host. Every
 * string reaches the page through `textContent`.
 */
import { applyColorVariables, type ThemeName } from '../render/colors';
import { createChrome, type Chrome } from './chrome';
import { installDebug } from './debug';
import { createEmbed, type Embed } from './embed';
import { browserLang } from './i18n';
import { createLifecycle, type Lifecycle } from './lifecycle';
import { parseQuery } from './params';
import { SCENES } from './registry';
import { installPrint } from './print';
import { createStore, initialState } from './store';

export function startShell(root: HTMLElement): void {
  if (SCENES.length === 0) {
    root.textContent = 'No scene is registered.';
    return;
  }
  const env = {
    defaultLang: browserLang(navigator.languages?.length ? navigator.languages : [navigator.language]),
    defaultTheme: (window.matchMedia('(prefers-color-scheme: dark)').matches ? 'dark' : 'light') as ThemeName,
  };
  const parsed = parseQuery(location.search, SCENES, env);
  applyColorVariables(document.documentElement);

  // The parts are created in order; the store reaches them through these once they exist.
  let chrome: Chrome | null = null;
  let lifecycle: Lifecycle | null = null;
  let embed: Embed | null = null;
  const store = createStore(SCENES, initialState(SCENES, parsed), {
    update(state, change) {
      lifecycle?.update(state, change);
    },
    render(state, change) {
      chrome?.render(state, change);
      lifecycle?.render(state, change);
      embed?.render(state, change);
    },
    notices: (list) => chrome?.addNotices(list),
    writeUrl(query, push) {
      const url = `${location.pathname}${query}${push ? '' : location.hash}`;
      if (push) history.pushState(null, '', url);
      else if (url !== `${location.pathname}${location.search}${location.hash}`)
        history.replaceState(null, '', url);
    },
  });

  chrome = createChrome(root, store, { defaultTheme: env.defaultTheme });
  const ui = chrome;
  const embedSide = createEmbed(store, ui.viewEl);
  embed = embedSide;
  lifecycle = createLifecycle(store, ui, {
    canMount: () => embedSide.canMount(),
    shouldPause: () => embedSide.shouldPause(),
    onLive: (shown) => embedSide.live(shown),
    wheelZoom: () => !store.state.common.embed,
  });
  const lc = lifecycle;
  installDebug(store, lc);
  installPrint(root, store, lc);

  // Back / forward: the entry's URL, validated once, becomes the state.
  window.addEventListener('popstate', () => {
    const { common } = store.state;
    store.restore(
      parseQuery(location.search, SCENES, { defaultLang: common.lang, defaultTheme: common.theme }),
    );
  });

  ui.addNotices(parsed.notices);
  store.touch({ scene: true });
  const ready = lc.shown().then(() => {
    history.replaceState(null, '', `${location.pathname}${store.query()}${location.hash}`);
  });
  embedSide.start(lc, ready);
}
