/**
 * Talking to the host: the postMessage protocol's answers (shapes in protocol.ts; README,
 * "Embedding"), change notifications to the host (throttled, only when something changed) and an
 * animation's live values. Its own chunk: an embedded page loads it at once, a full page only when a
 * message comes (a console, the browser tests posting to the page itself).
 */
import type { Lifecycle } from './lifecycle';
import { createMessageQueue } from './messages';
import { paramsForMessage } from './params';
import { post, type Incoming, type StateMessage } from './protocol';
import type { Sender } from './messages';
import { throttle } from '../kit/throttle';
import type { Store } from './store';
import type { Snapshot } from '../kit/types';

/** `qlab:state` notifications to the host while something changes. */
const STATE_THROTTLE_MS = 150;

export interface Host {
  /** A request, answered once the page takes messages (`ready`). */
  push(msg: Incoming, from: Sender): void;
  /** Something changed: tell the host (throttled, only when the state differs from the last told). */
  notify(): void;
  /** An animation's live values (already throttled by the lifecycle). */
  live(shown: Snapshot): void;
  /** The host has just been told the current state (`qlab:ready`): no notification of it. */
  told(): void;
}

export function createHost(
  store: Store,
  lifecycle: Lifecycle,
  opts: { embedded: boolean; ready: Promise<void> },
): Host {
  const { embedded } = opts;
  function stateMessage(snap?: Snapshot): StateMessage {
    const { def, common } = store.state;
    const shown = snap ?? lifecycle.displayed();
    return {
      type: 'qlab:state',
      scene: def.id,
      params: {
        ...paramsForMessage(shown.params),
        step: common.step,
        lang: common.lang,
        theme: common.theme,
      },
      steps: def.steps.length,
      derived: lifecycle.derive(shown),
    };
  }

  /** The last state told to the host: a change notification is sent only when something changed. */
  let lastNotified = '';
  let ready = false;
  void opts.ready.then(() => (ready = true));
  const key = (): string => `${store.state.def.id}${store.query()}`;
  const notify = throttle(() => {
    if (!embedded || !ready) return;
    const k = key();
    if (k === lastNotified) return;
    lastNotified = k;
    post(window.parent, stateMessage(), '*');
  }, STATE_THROTTLE_MS);

  // Requests are coalesced: handled at most once per animation frame (messages.ts).
  const requests = createMessageQueue({
    ready: opts.ready,
    async apply(raw) {
      store.applyRaw(raw);
      await lifecycle.shown();
    },
    state: () => stateMessage(),
    send(from, reply) {
      post(from.target as Window, reply, from.origin);
      // The host has just been told this state: no second, throttled notification of it.
      if (embedded && from.target === window.parent) lastNotified = key();
    },
    other(msg, from) {
      if (msg.type !== 'qlab:get-image') return;
      const image = { type: 'qlab:image', dataUrl: lifecycle.viewport?.snapshot() ?? null };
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

  return {
    push: (msg, from) => requests.push(msg, from),
    notify,
    live(shown) {
      if (embedded && ready) post(window.parent, stateMessage(shown), '*');
    },
    told() {
      lastNotified = key();
    },
  };
}
