/**
 * The scene's view, mounted and unmounted: the viewport (src/render/viewport.ts), the view's motion
 * clock, the scene's handle, and what the handle was given last (`SceneChange` is measured from it).
 * Unmounting keeps the camera, so that a view mounted again (an embed scrolled back into sight, a lost
 * WebGL context) looks as it did. `ready` fires once the first frame is drawn.
 */
import { createViewport, type Viewport, type ViewState } from '../render/viewport';
import { createMotionClock, type MotionClock } from '../kit/motion';
import type { AnyParams, SceneContext, SceneHandle, SceneModule, Snapshot } from '../kit/types';
import type { Chrome } from './chrome';
import { sceneChange } from './scene-change';
import type { LiveValues } from './live';
import type { Store } from './store';

export interface ViewMount {
  readonly viewport: Viewport | null;
  readonly mounted: boolean;
  /** Mounts `module`'s view (once); `firstFrame` runs when it has drawn. False: it failed. */
  mount(module: SceneModule, firstFrame: () => void): boolean;
  unmount(): void;
  /** Forgets the camera (a new scene starts from its own framing). */
  forgetView(): void;
  /** Gives the mounted scene a snapshot, with what changed since the one it had. */
  deliver(next: Snapshot): void;
}

export interface ViewMountOptions {
  readonly store: Store;
  readonly chrome: Chrome;
  readonly live: LiveValues;
  readonly ctx: SceneContext;
  snapshot(): Snapshot;
  reducedMotion(): boolean;
  shouldPause(): boolean;
  wheelZoom(): boolean;
  canvasLabel(): string;
}

export function createViewMount(o: ViewMountOptions): ViewMount {
  let viewport: Viewport | null = null;
  let handle: SceneHandle | null = null;
  let motion: (MotionClock<AnyParams, Snapshot> & { dispose(): void }) | null = null;
  let delivered: Snapshot | null = null;
  let savedView: ViewState | null = null;

  function deliver(next: Snapshot): void {
    if (!handle) return;
    const change = sceneChange(delivered, next);
    delivered = next;
    handle.update(next, change);
  }

  function newViewport(): Viewport {
    const vp = createViewport(o.chrome.viewEl, {
      theme: o.store.state.common.theme,
      wheelZoom: o.wheelZoom(),
    });
    vp.canvas.setAttribute('aria-label', o.canvasLabel());
    vp.canvas.addEventListener('webglcontextlost', () => {
      if (viewport === vp) o.chrome.showMessage('contextLost');
    });
    vp.canvas.addEventListener('webglcontextrestored', () => {
      if (viewport !== vp) return;
      o.chrome.showMessage(null);
      deliver(o.snapshot());
      vp.requestRender();
    });
    if (savedView) vp.setView(savedView);
    return vp;
  }

  function mount(m: SceneModule, firstFrame: () => void): boolean {
    if (handle) return true;
    try {
      const vp = newViewport();
      viewport = vp;
      motion = createMotionClock<AnyParams, Snapshot>({
        animate: (cb) => vp.animate(cb),
        reducedMotion: o.reducedMotion,
        live: (patch) => o.live.tick(patch),
        commit(patch) {
          o.store.setParams(patch, true);
          // A commit that changed nothing (the motion ended where the state is) delivers no update:
          // the live values give way here.
          if (o.live.shown !== null) o.live.tick(null);
        },
      });
      const first = o.snapshot();
      delivered = first;
      handle = m.mount({ viewport: vp, panel: o.chrome.scenePanel, motion }, first, o.ctx);
      vp.setPaused(o.shouldPause());
      vp.requestRender();
    } catch (err) {
      console.error(err);
      o.chrome.showMessage('loadFailed');
      return false;
    }
    const vp = viewport;
    const wait = (): void => {
      if (viewport !== vp) return;
      if (vp.frameCount > 0) firstFrame();
      else requestAnimationFrame(wait);
    };
    wait();
    return true;
  }

  function unmount(): void {
    if (viewport) savedView = viewport.getView();
    motion?.dispose();
    motion = null;
    delivered = null;
    try {
      handle?.dispose();
    } catch (err) {
      console.error(err);
    }
    handle = null;
    // Forget the viewport before disposing it: its forced context loss is not a lost context.
    const vp = viewport;
    viewport = null;
    vp?.dispose();
    o.chrome.scenePanel.replaceChildren();
  }

  return {
    get viewport() {
      return viewport;
    },
    get mounted() {
      return handle !== null;
    },
    mount,
    unmount,
    forgetView() {
      savedView = null;
    },
    deliver,
  };
}
