/**
 * Protocol requests coalesced (src/app/messages.ts): handled at most once per frame, the latest
 * value of each parameter wins, a new scene starts a new batch, every request with an id gets its
 * own answer with the state after it took effect, the others one answer per sender.
 */
import { describe, expect, it } from 'vitest';
import { batchesOf, createMessageQueue, type Sender } from '../../src/app/messages';
import { readIncoming, type Incoming, type StateMessage } from '../../src/app/protocol';

const set = (params: Record<string, unknown>, id?: string): Incoming =>
  readIncoming({ type: 'qlab:set-state', params, id })!;
const get = (id?: string): Incoming => readIncoming({ type: 'qlab:get-state', id })!;

function harness() {
  let state: Record<string, unknown> = { q: [1, 0, 0, 0], step: 1 };
  const applied: ReadonlyMap<string, unknown>[] = [];
  const sent: { to: unknown; msg: StateMessage }[] = [];
  const frames: (() => void)[] = [];
  let ready!: () => void;
  const queue = createMessageQueue({
    ready: new Promise<void>((r) => (ready = r)),
    apply(raw) {
      applied.push(raw);
      state = { ...state, ...Object.fromEntries(raw) };
    },
    state: () => ({
      type: 'qlab:state',
      scene: 'demo',
      steps: 4,
      params: { ...state } as never,
      derived: {},
    }),
    send: (from, msg) => sent.push({ to: from.target, msg }),
    other: () => undefined,
    schedule: (cb) => frames.push(cb),
  });
  const frame = async (): Promise<void> => {
    const cbs = frames.splice(0);
    for (const cb of cbs) cb();
    await new Promise((r) => setTimeout(r, 0));
  };
  return { queue, applied, sent, frames, frame, ready: () => ready() };
}

describe('batches', () => {
  it('merge consecutive set-states, the latest value of each parameter winning', () => {
    const b = batchesOf([set({ q: '0,1,0,0', step: 2 }), get(), set({ q: [0, 0, 1, 0] }), set({ t: 1 })]);
    expect(b).toHaveLength(1);
    expect(Object.fromEntries(b[0])).toEqual({ q: [0, 0, 1, 0], step: 2, t: 1 });
  });
  it('start again at a message that names a scene', () => {
    const b = batchesOf([set({ q: '0,1,0,0' }), set({ scene: 'gimbal', yaw: 3 }), set({ yaw: 4 })]);
    expect(b.map((m) => Object.fromEntries(m))).toEqual([{ q: '0,1,0,0' }, { scene: 'gimbal', yaw: 4 }]);
  });
});

describe('the queue', () => {
  it('waits for the page, then applies a burst once per frame and answers every id', async () => {
    const h = harness();
    const host: Sender = { target: 'host', origin: '*' };
    for (let i = 0; i < 2000; i++) h.queue.push(set({ q: [1, i, 0, 0] }, `id-${i}`), host);
    h.queue.push(get(), host);
    h.queue.push(get(), host);
    expect(h.frames).toHaveLength(0); // not ready yet
    h.ready();
    await new Promise((r) => setTimeout(r, 0));
    expect(h.frames).toHaveLength(1);
    await h.frame();
    expect(h.applied).toHaveLength(1);
    expect(h.applied[0].get('q')).toEqual([1, 1999, 0, 0]);
    const ids = h.sent.filter((s) => s.msg.id !== undefined);
    expect(ids).toHaveLength(2000);
    expect(new Set(ids.map((s) => s.msg.id)).size).toBe(2000);
    for (const s of ids) expect(s.msg.params.q).toEqual([1, 1999, 0, 0]);
    // The two requests without an id get one answer (same sender).
    expect(h.sent.filter((s) => s.msg.id === undefined)).toHaveLength(1);
    expect(h.frames).toHaveLength(0);
  });
  it('a request that arrives during a flush waits for the next frame', async () => {
    const h = harness();
    h.ready();
    await new Promise((r) => setTimeout(r, 0));
    h.queue.push(set({ step: 2 }, 'a'), { target: 'x', origin: '*' });
    expect(h.queue.pending).toBe(1);
    await h.frame();
    h.queue.push(set({ step: 3 }, 'b'), { target: 'x', origin: '*' });
    h.queue.push(set({ step: 4 }, 'c'), { target: 'y', origin: '*' });
    expect(h.applied).toHaveLength(1);
    await h.frame();
    expect(h.applied).toHaveLength(2);
    expect(h.sent.map((s) => [s.msg.id, s.msg.params.step, s.to])).toEqual([
      ['a', 2, 'x'],
      ['b', 4, 'x'],
      ['c', 4, 'y'],
    ]);
  });
});
