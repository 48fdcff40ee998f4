/**
 * The `screw` view's lower region: at the speed step a part of the view below the bodies, with a
 * frame of its own, holds the speed chart (DOM that scene.ts moves there from the panel), so that the
 * chart is on screen beside the motion in every layout, stage mode included. While it is shown, the
 * main camera draws the bodies into the rest of the view (a view offset): nothing of theirs hides
 * behind it. It lays itself out when the view's size changes (an observer) or it is shown or hidden, never per frame.
 */
import type { Viewport } from '../../render/viewport';

/** Share of the view's height the region takes. */
export const REGION_SHARE = 0.42;

export interface Region {
  /** The region's element (over the view); scene.ts puts the chart into `content`. */
  readonly element: HTMLDivElement;
  readonly content: HTMLDivElement;
  readonly shown: boolean;
  show(on: boolean): void;
  dispose(): void;
}

export function createRegion(viewport: Viewport): Region {
  const host = viewport.host;
  const doc = host.ownerDocument;
  const element = doc.createElement('div');
  element.className = 'screw-region';
  element.hidden = true;
  const content = doc.createElement('div');
  content.className = 'screw-region-content';
  element.append(content);
  host.append(element);
  const main = viewport.camera;
  let shown = false;
  let lastW = -1;
  let lastH = -1;
  let lastShown: boolean | null = null;
  let hostW = host.clientWidth;
  let hostH = host.clientHeight;
  const hostSize = new ResizeObserver(() => {
    hostW = host.clientWidth;
    hostH = host.clientHeight;
    layout();
    viewport.requestRender();
  });

  function layout(): void {
    const w = Math.max(1, hostW);
    const h = Math.max(1, hostH);
    if (w === lastW && h === lastH && shown === lastShown) return;
    lastW = w;
    lastH = h;
    lastShown = shown;
    if (!shown) {
      main.clearViewOffset();
      element.hidden = true;
      return;
    }
    const rh = Math.round(h * REGION_SHARE);
    // The bodies' centre of view at the centre of the part above the region (the same scale).
    main.setViewOffset(w, h, 0, rh / 2, w, h);
    element.hidden = false;
    element.style.top = `${h - rh}px`;
    element.style.height = `${rh}px`;
    viewport.requestRender();
  }
  hostSize.observe(host);

  return {
    element,
    content,
    get shown() {
      return shown;
    },
    show(on) {
      shown = on;
      layout();
      viewport.requestRender();
    },
    dispose() {
      hostSize.disconnect();
      main.clearViewOffset();
      element.remove();
    },
  };
}
