/**
 * A scene's own pointer handling on the view: its handlers go on the viewport's host element in the
 * capture phase, so they run before the orbit controls' listeners on the canvas (a handler that takes
 * a pointer stops it there, and turns the controls off while it drags). `release` takes them off
 * again and gives the controls back, also when the scene is disposed in the middle of a drag.
 */

/** The events a scene may take; `cancel` is the browser's pointercancel (a lost touch). */
export interface PointerHandlers {
  readonly down?: (e: PointerEvent) => void;
  readonly move?: (e: PointerEvent) => void;
  readonly up?: (e: PointerEvent) => void;
  readonly cancel?: (e: PointerEvent) => void;
}

/** What it needs of the viewport: the element the canvas lives in and the orbit controls. */
export interface PointerTarget {
  readonly host: EventTarget;
  readonly controls: { enabled: boolean };
}

const EVENTS = {
  down: 'pointerdown',
  move: 'pointermove',
  up: 'pointerup',
  cancel: 'pointercancel',
} as const;
const CAPTURE: AddEventListenerOptions = { capture: true };

/** Puts `handlers` on the host (capture phase); the returned function takes them off and re-enables the controls. */
export function capturePointers(viewport: PointerTarget, handlers: PointerHandlers): () => void {
  const added: [string, EventListener][] = [];
  for (const key of Object.keys(EVENTS) as (keyof typeof EVENTS)[]) {
    const fn = handlers[key];
    if (!fn) continue;
    const listener = fn as EventListener;
    viewport.host.addEventListener(EVENTS[key], listener, CAPTURE);
    added.push([EVENTS[key], listener]);
  }
  return () => {
    for (const [type, listener] of added.splice(0))
      viewport.host.removeEventListener(type, listener, CAPTURE);
    viewport.controls.enabled = true;
  };
}
