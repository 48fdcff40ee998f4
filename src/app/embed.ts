/**
 * The embed side: the view's visibility (rendering pauses while the page is hidden or an embed is
 * off-screen, and an embed that stays off-screen gives its WebGL context back, mounting again when it
 * returns), wheel zoom in an embed, `qlab:ready` and `qlab:resize`, and the protocol's messages
 * (README, "Embedding"), which embed-host.ts answers: its own chunk, loaded at once in a frame and on
 * the first message elsewhere (the protocol also works when a page posts to itself: a console, the
 * browser tests).
 */
import type { Host } from './embed-host';
import type { Lifecycle } from './lifecycle';
import { post, readIncoming, type Incoming } from './protocol';
import type { Sender } from './messages';
import type { Store, StoreState, Change } from './store';
import type { Snapshot } from '../kit/types';

/** How long an embed may stay off-screen before it gives its WebGL context back. */
const RELEASE_AFTER_MS = 1500;

export interface Embed {
  /** Whether the view may be mounted now (an off-screen embed waits until it is scrolled back). */
  canMount(): boolean;
  shouldPause(): boolean;
  /** Store phase 2: tell the host (throttled). */
  render(state: StoreState, change: Change): void;
  /** An animation's live values (already throttled by the lifecycle). */
  live(shown: Snapshot): void;
  /** Connects the lifecycle and starts answering messages once `ready` resolves. */
  start(lifecycle: Lifecycle, ready: Promise<void>): void;
}

export function createEmbed(store: Store, viewEl: HTMLElement): Embed {
  const embedded = window.parent !== window;
  let lifecycle: Lifecycle | null = null;
  const visibility = watchVisibility(store, viewEl, () => lifecycle);

  // The protocol's answers: loaded with the lifecycle in a frame, on the first request elsewhere;
  // requests that come before are kept, in order.
  let host: Host | null = null;
  let loading: Promise<Host> | null = null;
  const early: [Incoming, Sender][] = [];
  let markReady: () => void = () => undefined;
  const whenReady = new Promise<void>((resolve) => (markReady = resolve));
  function loadHost(): void {
    if (loading || !lifecycle) return;
    const lc = lifecycle;
    loading = import('./embed-host').then((m) => {
      host = m.createHost(store, lc, { embedded, ready: whenReady });
      for (const [msg, from] of early.splice(0)) host.push(msg, from);
      return host;
    });
  }
  window.addEventListener('message', (e: MessageEvent) => {
    // Our own outgoing messages (a page posting to itself) and foreign shapes are ignored.
    const msg = readIncoming(e.data);
    if (!msg) return;
    const target = e.source ?? (e.origin === location.origin ? window : null);
    const origin = e.origin && e.origin !== 'null' ? e.origin : '*';
    if (host) host.push(msg, { target, origin });
    else {
      early.push([msg, { target, origin }]);
      loadHost();
    }
  });

  let lastHeight = -1;
  const postResize = (): void => {
    if (!embedded) return;
    const height = Math.ceil(document.documentElement.scrollHeight);
    if (height === lastHeight) return;
    lastHeight = height;
    post(window.parent, { type: 'qlab:resize', height }, '*');
  };
  new ResizeObserver(postResize).observe(document.body);

  return {
    canMount: visibility.canMount,
    shouldPause: visibility.shouldPause,
    render(_state, change) {
      if (change.embed) {
        document.documentElement.classList.toggle('is-embed', store.state.common.embed);
        lifecycle?.viewport?.setWheelZoom(!store.state.common.embed);
      }
      host?.notify();
    },
    live(shown) {
      host?.live(shown);
    },
    start(lc, shown) {
      lifecycle = lc;
      if (embedded) loadHost();
      // A frame says it is ready once it can answer (a failed chunk load: it answers nothing, but says so).
      void Promise.all([shown, loading?.catch(() => null)]).then(() => {
        const readyMsg = { type: 'qlab:ready', scene: store.state.def.id };
        if (embedded) post(window.parent, readyMsg, '*');
        // To this page itself (a console, the tests); a file:// page has the opaque origin 'null'.
        post(window, readyMsg, location.origin === 'null' ? '*' : location.origin);
        host?.told();
        postResize();
        markReady();
        if (early.length > 0) loadHost();
      });
    },
  };
}

/**
 * Pauses the view while the page is hidden or an embed is off-screen; an embed off-screen for
 * RELEASE_AFTER_MS unmounts its view (its WebGL context goes back) and mounts it again when it comes
 * back. The wheel zooms an embed only after a click into the view, until the pointer leaves it.
 */
function watchVisibility(
  store: Store,
  viewEl: HTMLElement,
  lifecycle: () => Lifecycle | null,
): { canMount(): boolean; shouldPause(): boolean } {
  let onScreen = true;
  let releaseTimer: ReturnType<typeof setTimeout> | null = null;
  const isEmbed = (): boolean => store.state.common.embed;
  // A full page keeps drawing a view scrolled out of sight, so that a scene switched to while the
  // view is scrolled away still draws its first frame.
  const shouldPause = (): boolean => document.hidden || (isEmbed() && !onScreen);
  function update(): void {
    const lc = lifecycle();
    lc?.viewport?.setPaused(shouldPause());
    if (!isEmbed() || !lc) return;
    if (!onScreen || document.hidden) {
      if (releaseTimer === null && lc.mounted) {
        releaseTimer = setTimeout(() => {
          releaseTimer = null;
          if (!onScreen || document.hidden) lc.unmountView();
        }, RELEASE_AFTER_MS);
      }
    } else {
      if (releaseTimer !== null) clearTimeout(releaseTimer);
      releaseTimer = null;
      if (!lc.mounted) lc.mountView();
    }
  }
  new IntersectionObserver((entries) => {
    onScreen = entries[entries.length - 1].isIntersecting;
    update();
  }).observe(viewEl);
  document.addEventListener('visibilitychange', update);
  viewEl.addEventListener('pointerdown', () => {
    if (isEmbed()) lifecycle()?.viewport?.setWheelZoom(true);
  });
  viewEl.addEventListener('pointerleave', () => {
    if (isEmbed()) lifecycle()?.viewport?.setWheelZoom(false);
  });
  return { canMount: () => !(isEmbed() && !onScreen), shouldPause };
}
