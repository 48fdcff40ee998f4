/**
 * Presenter keys: what a key means, as a pure function of the key event (the unit tests call it).
 * A presentation clicker sends PageDown / PageUp (some send arrows or Space).
 */
export type KeyAction =
  | { type: 'next' }
  | { type: 'prev' }
  | { type: 'first' }
  | { type: 'last' }
  | { type: 'fullscreen' }
  | { type: 'blank' }
  | { type: 'projector' }
  | { type: 'help' }
  | { type: 'stage' }
  | { type: 'scene'; index: number };

export interface KeyLike {
  key: string;
  ctrlKey?: boolean;
  metaKey?: boolean;
  altKey?: boolean;
}

/** The action for a key, or null. Modified keys (Ctrl, Cmd, Alt) belong to the browser. */
export function keyAction(e: KeyLike): KeyAction | null {
  if (e.ctrlKey || e.metaKey || e.altKey) return null;
  switch (e.key) {
    case 'ArrowRight':
    case 'PageDown':
    case ' ':
    case 'Spacebar':
      return { type: 'next' };
    case 'ArrowLeft':
    case 'PageUp':
      return { type: 'prev' };
    case 'Home':
      return { type: 'first' };
    case 'End':
      return { type: 'last' };
    case 'f':
    case 'F':
      return { type: 'fullscreen' };
    case 'b':
    case 'B':
    case '.': // many clickers' "blank" button
      return { type: 'blank' };
    case 'p':
    case 'P':
      return { type: 'projector' };
    case '?':
      return { type: 'help' };
    case 'v':
    case 'V':
      return { type: 'stage' };
  }
  if (/^[1-9]$/.test(e.key)) return { type: 'scene', index: Number(e.key) - 1 };
  return null;
}

/** True when a key should go to the focused element instead (a text field, a slider, a select). */
export function isEditingTarget(target: EventTarget | null, key: string): boolean {
  if (!(target instanceof Element)) return false;
  if (target.closest('[contenteditable=""], [contenteditable="true"]')) return true;
  const tag = target.tagName;
  if (tag === 'TEXTAREA' || tag === 'SELECT') return true;
  if (tag === 'INPUT') {
    const type = (target as HTMLInputElement).type;
    // A checkbox only takes Space; every other input (text, number, range) takes the arrows too.
    if (type === 'checkbox' || type === 'radio') return key === ' ';
    return true;
  }
  // A button or link activates on Space / Enter; let it.
  if ((tag === 'BUTTON' || tag === 'A' || tag === 'SUMMARY') && key === ' ') return true;
  // Inside an open dialog the keys belong to the dialog.
  if (target.closest('dialog[open]')) return true;
  return false;
}

/** What the presenter keys act on. */
export interface PresenterTargets {
  /** The blank screen (B, `.`; any of B, `.`, Esc brings the page back). */
  readonly blank: HTMLElement;
  step(n: number): void;
  currentStep(): number;
  stepCount(): number;
  projector(): void;
  help(): void;
  scene(index: number): void;
  /** V: stage mode on / off (the view on the whole screen, the key formula as its caption). */
  stage?(): void;
  /** What F puts in fullscreen: the view (default: the whole page). */
  fullscreenTarget?(): Element;
}

/** Listens for the presenter keys on the document (README, "Presenter keys"). */
export function installPresenterKeys(to: PresenterTargets): void {
  const { blank } = to;
  document.addEventListener('keydown', (e) => {
    if (e.defaultPrevented) return;
    if (!blank.hidden && (e.key === 'b' || e.key === 'B' || e.key === '.' || e.key === 'Escape')) {
      blank.hidden = true;
      e.preventDefault();
      return;
    }
    if (isEditingTarget(e.target, e.key)) return;
    const action = keyAction(e);
    if (!action) return;
    e.preventDefault();
    switch (action.type) {
      case 'next':
        to.step(to.currentStep() + 1);
        break;
      case 'prev':
        to.step(to.currentStep() - 1);
        break;
      case 'first':
        to.step(1);
        break;
      case 'last':
        to.step(to.stepCount());
        break;
      case 'fullscreen':
        if (document.fullscreenElement) void document.exitFullscreen().catch(() => undefined);
        else
          void (to.fullscreenTarget?.() ?? document.documentElement)
            .requestFullscreen?.()
            .catch(() => undefined);
        break;
      case 'blank':
        blank.hidden = !blank.hidden;
        break;
      case 'projector':
        to.projector();
        break;
      case 'help':
        to.help();
        break;
      case 'stage':
        to.stage?.();
        break;
      case 'scene':
        to.scene(action.index);
        break;
    }
  });
}
