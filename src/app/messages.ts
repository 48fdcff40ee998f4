/**
 * Incoming protocol requests, coalesced: requests are collected and handled at most once
 * per animation frame. The parameters of consecutive
 * `qlab:set-state`s are merged, the latest value of each winning, and applied once; a message that
 * names a `scene` starts a new batch (so that the earlier ones are applied to the scene they were
 * meant for). Then every request is answered with the state after it took effect: each one with an
 * `id` by its own answer (carrying that id), the others with one answer per sender. A burst of
 * thousands of messages costs a few refreshes, not thousands, and the page keeps drawing.
 * No DOM here (the scheduler is injected), so the unit tests run it in Node.
 */
import type { Incoming, RequestId, StateMessage } from './protocol';

export interface Sender {
  /** Where the answer goes (`MessageEvent.source`, or the page itself). */
  readonly target: unknown;
  readonly origin: string;
}

export interface MessageQueueOptions {
  /** Resolves when the page takes messages (its first scene is shown). */
  ready: Promise<void>;
  /** Applies raw values by URL name (validated by the store); resolves when a new scene is shown. */
  apply(raw: ReadonlyMap<string, unknown>): Promise<void> | void;
  /** The state now, as `qlab:state` (built once per flush). */
  state(): StateMessage;
  /** Sends an answer. */
  send(sender: Sender, message: StateMessage): void;
  /** Any other request (`qlab:get-image`), answered in order once the state is applied. */
  other(msg: Incoming, from: Sender): void;
  /** Calls `cb` once, at the next animation frame (or soon, where frames are not drawn). */
  schedule(cb: () => void): void;
}

export interface MessageQueue {
  push(msg: Incoming, from: Sender): void;
  /** Requests waiting for the next flush. */
  readonly pending: number;
}

/** Consecutive `set-state` parameters merged, the latest value of each winning; a new scene starts a new batch. */
export function batchesOf(requests: readonly Incoming[]): Map<string, unknown>[] {
  const batches: Map<string, unknown>[] = [];
  let current: Map<string, unknown> | null = null;
  for (const r of requests) {
    if (r.type !== 'qlab:set-state') continue;
    if (!current || (r.params.has('scene') && current.size > 0)) {
      current = new Map();
      batches.push(current);
    }
    for (const [k, v] of r.params) current.set(k, v);
  }
  return batches;
}

export function createMessageQueue(opts: MessageQueueOptions): MessageQueue {
  let waiting: { msg: Incoming; from: Sender }[] = [];
  let scheduled = false;
  let busy = false;
  let isReady = false;
  void opts.ready.then(() => {
    isReady = true;
    kick();
  });

  function kick(): void {
    if (scheduled || busy || !isReady || waiting.length === 0) return;
    scheduled = true;
    opts.schedule(() => {
      scheduled = false;
      void flush();
    });
  }

  async function flush(): Promise<void> {
    if (busy) return;
    busy = true;
    const taken = waiting;
    waiting = [];
    try {
      for (const raw of batchesOf(taken.map((t) => t.msg))) await opts.apply(raw);
      const state = opts.state();
      const plain = new Map<unknown, Sender>();
      for (const { msg, from } of taken) {
        if (msg.type !== 'qlab:set-state' && msg.type !== 'qlab:get-state') opts.other(msg, from);
        else if (msg.id === undefined) plain.set(from.target, from);
        else opts.send(from, withId(state, msg.id));
      }
      for (const from of plain.values()) opts.send(from, state);
    } catch (err) {
      console.error(err);
    } finally {
      busy = false;
      kick();
    }
  }

  return {
    push(msg, from) {
      waiting.push({ msg, from });
      kick();
    },
    get pending() {
      return waiting.length;
    },
  };
}

function withId(state: StateMessage, id: RequestId): StateMessage {
  return { ...state, id };
}
