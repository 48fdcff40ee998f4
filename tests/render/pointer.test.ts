import { describe, expect, it, vi } from 'vitest';
import { capturePointers } from '../../src/render/pointer';

function fakeViewport() {
  const host = new EventTarget();
  const add = vi.spyOn(host, 'addEventListener');
  const remove = vi.spyOn(host, 'removeEventListener');
  return { viewport: { host, controls: { enabled: true } }, add, remove };
}

const fire = (t: EventTarget, type: string) => t.dispatchEvent(new Event(type));

describe('capturePointers: a scene’s pointer handlers on the viewport host', () => {
  it('puts each given handler on its event in the capture phase, and no other', () => {
    const { viewport, add } = fakeViewport();
    const down = vi.fn();
    const up = vi.fn();
    capturePointers(viewport, { down, up });
    expect(add.mock.calls.map((c) => [c[0], c[2]])).toEqual([
      ['pointerdown', { capture: true }],
      ['pointerup', { capture: true }],
    ]);
    fire(viewport.host, 'pointerdown');
    fire(viewport.host, 'pointerup');
    fire(viewport.host, 'pointermove');
    fire(viewport.host, 'pointercancel');
    expect(down).toHaveBeenCalledTimes(1);
    expect(up).toHaveBeenCalledTimes(1);
  });

  it('routes down, move, up and cancel to their own handlers (one handler may serve two events)', () => {
    const { viewport } = fakeViewport();
    const calls: string[] = [];
    const up = (e: Event) => calls.push(`up:${e.type}`);
    capturePointers(viewport, {
      down: (e) => calls.push(`down:${e.type}`),
      move: (e) => calls.push(`move:${e.type}`),
      up,
      cancel: up,
    });
    for (const t of ['pointermove', 'pointerdown', 'pointercancel', 'pointerup']) fire(viewport.host, t);
    expect(calls).toEqual(['move:pointermove', 'down:pointerdown', 'up:pointercancel', 'up:pointerup']);
  });

  it('release takes every listener off (same capture flag) and gives the orbit controls back', () => {
    const { viewport, add, remove } = fakeViewport();
    const move = vi.fn();
    const release = capturePointers(viewport, { down: vi.fn(), move, up: vi.fn(), cancel: vi.fn() });
    viewport.controls.enabled = false; // a drag was under way
    release();
    expect(remove.mock.calls).toEqual(add.mock.calls);
    expect(viewport.controls.enabled).toBe(true);
    fire(viewport.host, 'pointermove');
    expect(move).not.toHaveBeenCalled();
    remove.mockClear();
    release(); // a second release has nothing left to take off
    expect(remove).not.toHaveBeenCalled();
    expect(viewport.controls.enabled).toBe(true);
  });
});
