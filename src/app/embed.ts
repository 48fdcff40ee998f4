/**
 * The embed side: the postMessage protocol (README, "Embedding"; shapes in protocol.ts), change
 * notifications to the host (throttled, only when something changed), `qlab:ready`, `qlab:resize`,
 * and the view's visibility: rendering pauses while the page is hidden or an embed is off-screen,
 * and an embed that stays off-screen gives its WebGL context back, mounting again when it returns.
 * The protocol also works when a page posts to itself (a console, the browser tests).
 */
import type { Lifecycle } from './lifecycle';
import { paramsForMessage } from './params';
import { createMessageQueue } from './messages';
import { readIncoming, type StateMessage } from './protocol';
import { throttle } from '../kit/throttle';
import type { Store, StoreState, Change } from './store';
import type { Snapshot } from '../kit/types';

/** How long an embed may stay off-screen before it gives its WebGL context back. */
const RELEASE_AFTER_MS = 1500;
/** `qlab:state` notifications to the host while something changes. */
const STATE_THROTTLE_MS = 150;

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

function post(target: MessageEventSource | Window | null, msg: unknown, origin: string): void {
  if (!target) return;
  try {
    (target as Window).postMessage(msg, origin);
  } catch {
    // A value that cannot be cloned (a scene bug): send its JSON copy instead.
    try {
      (target as Window).postMessage(JSON.parse(JSON.stringify(msg)), origin);
    } catch {
      /* the host went away */
    }
  }
}

export function createEmbed(store: Store, viewEl: HTMLElement): Embed {
  const embedded = window.parent !== window;
  let lifecycle: Lifecycle | null = null;
  let ready = false;
  let onScreen = true;
  let releaseTimer: ReturnType<typeof setTimeout> | null = null;
  const isEmbed = (): boolean => store.state.common.embed;

  function stateMessage(snap?: Snapshot): StateMessage {
    const { def, common } = store.state;
    const lc = lifecycle;
    const shown = snap ?? lc?.displayed();
    return {
      type: 'qlab:state',
      scene: def.id,
      params: {
        ...paramsForMessage(shown?.params ?? store.state.params),
        step: common.step,
        lang: common.lang,
        theme: common.theme,
      },
      steps: def.steps.length,
      derived: lc ? lc.derive(shown) : {},
    };
  }

  /** The last state told to the host: a change notification is sent only when something changed. */
  let lastNotified = '';
  const key = (): string => `${store.state.def.id}${store.query()}`;
  const notifyHost = throttle(() => {
    if (!embedded || !ready) return;
    const k = key();
    if (k === lastNotified) return;
    lastNotified = k;
    post(window.parent, stateMessage(), '*');
  }, STATE_THROTTLE_MS);

  // ---------- Visibility ----------
  function shouldPause(): boolean {
    // A full page keeps drawing a view scrolled out of sight, so that a scene switched to while
    // the view is scrolled away still draws its first frame.
    return document.hidden || (isEmbed() && !onScreen);
  }
  function updatePaused(): void {
    lifecycle?.viewport?.setPaused(shouldPause());
    if (!isEmbed() || !lifecycle) return;
    const lc = lifecycle;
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
  const io = new IntersectionObserver((entries) => {
    onScreen = entries[entries.length - 1].isIntersecting;
    updatePaused();
  });
  io.observe(viewEl);
  document.addEventListener('visibilitychange', updatePaused);

  // The wheel zooms an embed only after a click into the view, until the pointer leaves it.
  viewEl.addEventListener('pointerdown', () => {
    if (isEmbed()) lifecycle?.viewport?.setWheelZoom(true);
  });
  viewEl.addEventListener('pointerleave', () => {
    if (isEmbed()) lifecycle?.viewport?.setWheelZoom(false);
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

  // ---------- Messages ----------
  let startQueue: () => void = () => undefined;
  // Requests are coalesced: handled at most once per animation frame (messages.ts).
  const requests = createMessageQueue({
    ready: new Promise<void>((resolve) => (startQueue = resolve)),
    async apply(raw) {
      store.applyRaw(raw);
      await lifecycle?.shown();
    },
    state: () => stateMessage(),
    send(from, reply) {
      post(from.target as Window, reply, from.origin);
      // The host has just been told this state: no second, throttled notification of it.
      if (embedded && from.target === window.parent) lastNotified = key();
    },
    other(msg, from) {
      if (msg.type !== 'qlab:get-image') return;
      const image = { type: 'qlab:image', dataUrl: lifecycle?.viewport?.snapshot() ?? null };
      post(from.target as Window, msg.id !== undefined ? { ...image, id: msg.id } : image, from.origin);
    },
    schedule(cb) {
      // At the next frame; where no frame comes (a hidden page), soon anyway.
      let done = false;
      const run = (): void => {
        if (done) return;
        done = true;
        cancelAnimationFrame(raf);
        clearTimeout(timer);
        cb();
      };
      const raf = requestAnimationFrame(run);
      const timer = setTimeout(run, 100);
    },
  });
  window.addEventListener('message', (e: MessageEvent) => {
    // Our own outgoing messages (a page posting to itself) and foreign shapes are ignored.
    const msg = readIncoming(e.data);
    if (!msg) return;
    const target = e.source ?? (e.origin === location.origin ? window : null);
    const origin = e.origin && e.origin !== 'null' ? e.origin : '*';
    requests.push(msg, { target, origin });
  });

  return {
    canMount: () => !(isEmbed() && !onScreen),
    shouldPause,
    render(_state, change) {
      if (change.embed) {
        document.documentElement.classList.toggle('is-embed', isEmbed());
        lifecycle?.viewport?.setWheelZoom(!isEmbed());
      }
      notifyHost();
    },
    live(shown) {
      if (!embedded || !ready) return;
      post(window.parent, stateMessage(shown), '*');
    },
    start(lc, whenReady) {
      lifecycle = lc;
      void whenReady.then(() => {
        ready = true;
        const readyMsg = { type: 'qlab:ready', scene: store.state.def.id };
        if (embedded) post(window.parent, readyMsg, '*');
        // To this page itself (a console, the tests); a file:// page has the opaque origin 'null'.
        post(window, readyMsg, location.origin === 'null' ? '*' : location.origin);
        lastNotified = key();
        postResize();
        startQueue();
      });
    },
  };
}
