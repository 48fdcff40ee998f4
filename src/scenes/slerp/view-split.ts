/**
 * The `slerp` view's second panel: a region of the view beside the bodies (to the right on a wide
 * view, below on a tall one), at least 40 % of the view's height, with a frame of its own. At steps 2
 * and 4 it shows the projected S³ (its own three.js scene and camera, drawn into the region with the
 * renderer's scissor after the main render, with its own label layer); at steps 3 and 5 it
 * holds a chart (DOM put there by scene.ts). While a region is shown, the main camera draws the
 * bodies into the rest of the view (a view offset), so nothing of theirs hides behind the region.
 *
 * Per frame it writes numbers into cached objects only (no allocation).
 */
import * as THREE from 'three';
import { THEME_VIEW, type ThemeName } from '../../render/colors';
import { applyThemeShades } from '../../render/theme-shades';
import { updateOnlyWhenMoved } from '../../render/camera-matrices';
import { drawWithoutCulling } from '../../render/culling';
import { fitDistance } from '../../render/framing';
import { createLabelLayer, type LabelLayer } from '../../render/labels';
import type { Viewport } from '../../render/viewport';

export type SplitMode = 'off' | 's3' | 'chart';

/** A rectangle of the view in CSS pixels, from the top left. */
export interface Rect {
  x: number;
  y: number;
  w: number;
  h: number;
}

/** Share of the view the second panel takes: of the width side by side, of the height stacked. */
export const REGION_SHARE = 0.48;

/**
 * Where the bodies and the second panel go in a w × h view: the round S³ beside the bodies when the
 * view is wide (w ≥ 1.2 h), a (wide) chart below them, and anything below them on a tall view. Pure.
 */
export function layoutSplit(w: number, h: number, mode: SplitMode, bodies: Rect, region: Rect): void {
  if (mode === 's3' && w >= 1.2 * h) {
    const rw = Math.round(w * REGION_SHARE);
    Object.assign(bodies, { x: 0, y: 0, w: w - rw, h });
    Object.assign(region, { x: w - rw, y: 0, w: rw, h });
  } else {
    const rh = Math.round(h * REGION_SHARE);
    Object.assign(bodies, { x: 0, y: 0, w, h: h - rh });
    Object.assign(region, { x: 0, y: h - rh, w, h: rh });
  }
}

export interface Split {
  /** The second panel's element (over the view); scene.ts puts a chart into `content`. */
  readonly element: HTMLDivElement;
  readonly content: HTMLDivElement;
  /** The S³ panel's own scene, and a label layer for it (the S³ frame's labels go here). */
  readonly scene: THREE.Scene;
  readonly labels: LabelLayer;
  readonly mode: SplitMode;
  setMode(mode: SplitMode): void;
  setTheme(theme: ThemeName): void;
  /** The part of the view the bodies are drawn into (the whole view when the split is off). */
  readonly bodies: Readonly<Rect>;
  readonly region: Readonly<Rect>;
  dispose(): void;
}

/** Direction the S³ camera looks from (towards the frame's origin): front, right, a little above. */
const S3_VIEW_DIR = new THREE.Vector3(0.42, 1, 0.5).normalize();

export function createSplit(viewport: Viewport, s3Radius: number): Split {
  const host = viewport.host;
  const element = document.createElement('div');
  element.className = 'slerp-region';
  element.hidden = true;
  const content = document.createElement('div');
  content.className = 'slerp-region-content';
  element.append(content);
  host.append(element);

  const scene = new THREE.Scene();
  const camera = updateOnlyWhenMoved(new THREE.PerspectiveCamera(40, 1, 0.05, 100));
  camera.up.set(0, 0, 1);
  const main = viewport.camera;
  const bodies: Rect = { x: 0, y: 0, w: 1, h: 1 };
  const region: Rect = { x: 0, y: 0, w: 1, h: 1 };
  const size = new THREE.Vector2();
  let mode: SplitMode = 'off';
  let lastW = -1;
  let lastH = -1;
  let lastMode: SplitMode | null = null;

  // The view's size, kept by an observer: layout() runs every frame, and reading clientWidth there
  // would force a layout whenever the page changed since the last frame.
  let hostW = host.clientWidth;
  let hostH = host.clientHeight;
  const hostSize = new ResizeObserver(() => {
    hostW = host.clientWidth;
    hostH = host.clientHeight;
    viewport.requestRender();
  });
  hostSize.observe(host);

  /** Lays out the regions for the view's size and mode (only when either changed). */
  function layout(): void {
    const w = Math.max(1, hostW);
    const h = Math.max(1, hostH);
    if (w === lastW && h === lastH && mode === lastMode) return;
    lastW = w;
    lastH = h;
    lastMode = mode;
    scene.visible = mode === 's3';
    if (mode === 'off') {
      Object.assign(bodies, { x: 0, y: 0, w, h });
      main.clearViewOffset();
      element.hidden = true;
      return;
    }
    layoutSplit(w, h, mode, bodies, region);
    element.dataset.layout = region.y > 0 ? 'below' : 'beside';
    // The bodies' centre of view at the centre of their rectangle (same scale as the whole view).
    main.setViewOffset(w, h, w / 2 - (bodies.x + bodies.w / 2), h / 2 - (bodies.y + bodies.h / 2), w, h);
    element.hidden = false;
    element.style.left = `${region.x}px`;
    element.style.top = `${region.y}px`;
    element.style.width = `${region.w}px`;
    element.style.height = `${region.h}px`;
    element.dataset.mode = mode;
    camera.aspect = region.w / region.h;
    camera.updateProjectionMatrix();
    const d = fitDistance(s3Radius, camera.fov, camera.aspect, 0.95);
    camera.position.copy(S3_VIEW_DIR).multiplyScalar(d);
    camera.lookAt(0, 0, 0);
    viewport.requestRender();
  }

  // Before the frame is drawn (first in the frame, via a frame callback) the layout must be right;
  // after it, the S³ panel is drawn into its region.
  let shadeTheme: ThemeName = 'light';
  const stopAfter = viewport.onAfterRender(() => {
    layout();
    if (mode !== 's3') return;
    const r = viewport.renderer;
    r.getSize(size);
    const y = size.y - region.y - region.h; // the renderer counts from the bottom
    r.setScissorTest(true);
    r.setScissor(region.x, y, region.w, region.h);
    r.setViewport(region.x, y, region.w, region.h);
    applyThemeShades(scene, shadeTheme);
    drawWithoutCulling(scene);
    r.render(scene, camera);
    r.setScissorTest(false);
    r.setViewport(0, 0, size.x, size.y);
  });
  // Created after the callback above, so that its labels are placed after the S³ panel is drawn.
  const labels = createLabelLayer(viewport, { host: element, camera });

  return {
    element,
    content,
    scene,
    labels,
    get mode() {
      return mode;
    },
    setMode(next) {
      mode = next;
      layout();
      viewport.requestRender();
    },
    setTheme(theme) {
      shadeTheme = theme;
      scene.background = new THREE.Color(THEME_VIEW[theme].background);
      viewport.requestRender();
    },
    get bodies() {
      layout();
      return bodies;
    },
    get region() {
      layout();
      return region;
    },
    dispose() {
      stopAfter();
      hostSize.disconnect();
      labels.dispose();
      main.clearViewOffset();
      element.remove();
    },
  };
}
