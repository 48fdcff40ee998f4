/** What the browser tests read: `window.__qlab` (frames drawn, the scene, wheel zoom, mounted). */
import type { Lifecycle } from './lifecycle';
import type { Store } from './store';

interface QlabDebug {
  readonly frames: number;
  readonly scene: string;
  /** Whether the wheel zooms the view now (embeds: only after a click into the view). */
  readonly wheelZoom: boolean;
  /** Whether the scene's view is mounted (an off-screen embed gives its WebGL context back). */
  readonly mounted: boolean;
}

declare global {
  interface Window {
    __qlab?: QlabDebug;
  }
}

export function installDebug(store: Store, lifecycle: Lifecycle): void {
  Object.defineProperty(window, '__qlab', {
    configurable: true,
    value: {
      get frames() {
        return lifecycle.viewport?.frameCount ?? 0;
      },
      get scene() {
        return store.state.def.id;
      },
      get wheelZoom() {
        return lifecycle.viewport?.controls.enableZoom ?? false;
      },
      get mounted() {
        return lifecycle.mounted;
      },
    } satisfies QlabDebug,
  });
}
