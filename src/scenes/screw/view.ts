/**
 * The three.js side of the `screw` scene (no DOM panel): the poses and the motion from A to B
 * (view-poses.ts) at steps 1–5, the two blended bars (view-blend.ts) at step 6, and at the speed step
 * a region below the bodies for the chart (view-region.ts). The camera frames the step's objects
 * (the model's box for the step) when the step or the poses change, gliding on a step change unless
 * motion is reduced; the reader's orbit is kept otherwise.
 *
 * `setFrame` and `setBlend` are the frame loop's hot paths: they write preallocated objects only.
 */
import { THEME_VIEW, type ThemeName } from '../../render/colors';
import { createLabelLayer } from '../../render/labels';
import type { Viewport } from '../../render/viewport';
import { extentOf, viewDirectionOf, type ScrewSnapshot } from './model';
import type { BlendFrame } from './model-blend';
import type { Sample } from './model-path';
import { BLEND_STEP, SPEED_STEP } from './params';
import { createBlendFigure } from './view-blend';
import { createPoseFigure } from './view-poses';
import { createRegion, REGION_SHARE, type Region } from './view-region';

/** The direction the camera looks from at the bars (the poses': the model's `viewDirectionOf`). */
const BLEND_DIR = [0.12, -1, 0.22] as const;
/** Share of the bodies' part of the view the framed box's sphere fills. */
const FILL = 0.9;
const GLIDE_MS = 700;

export interface View {
  update(snap: ScrewSnapshot): void;
  /** The motion at one t. Allocation-free. */
  setFrame(sample: Sample, t: number): void;
  /** The bars at one twist. Allocation-free. */
  setBlend(frame: BlendFrame): void;
  /** The region below the bodies (scene.ts puts the speed chart there). */
  readonly region: Region;
  dispose(): void;
}

export function createView(viewport: Viewport): View {
  const savedView = viewport.getView();
  const labels = createLabelLayer(viewport);
  const region = createRegion(viewport);
  const poses = createPoseFigure(labels);
  const blend = createBlendFigure(labels);
  viewport.scene.add(poses.root, blend.root);
  labels.avoid([...poses.bodies, ...blend.bodies]);

  let lastStep = -1;
  let lastKey = '';
  let lastTheme = '';
  let lastW = -1;
  let lastH = -1;
  let snap: ScrewSnapshot | null = null;

  /** Frames the step's box in the bodies' part of the view. */
  function frame(animate: boolean, canonical: boolean): void {
    if (!snap) return;
    const step = snap.step;
    const box = step === BLEND_STEP ? blend.box : extentOf(snap.model, step);
    const w = Math.max(1, viewport.host.clientWidth);
    const h = Math.max(1, viewport.host.clientHeight);
    // The bodies' part of the view: all of it, or what the region leaves above itself.
    const bh = region.shown ? h - Math.round(h * REGION_SHARE) : h;
    const fill = Math.min(1, (FILL * Math.min(w, Math.max(1, bh))) / Math.min(w, h));
    viewport.frameBox(box, {
      fill,
      animate,
      durationMs: GLIDE_MS,
      direction: canonical
        ? step === BLEND_STEP
          ? BLEND_DIR
          : viewDirectionOf(snap.model, step)
        : undefined,
    });
    lastW = w;
    lastH = h;
  }
  // A resize changes the space: frame again, from where the reader looks.
  const stopResize = viewport.onAfterRender(() => {
    const w = viewport.host.clientWidth;
    const h = viewport.host.clientHeight;
    if ((w !== lastW || h !== lastH) && lastW > 0) frame(false, false);
  });

  function setTheme(th: ThemeName): void {
    const px = THEME_VIEW[th].lineWidthPx;
    poses.setLineWidth(px);
    blend.setLineWidth(px);
  }

  return {
    region,
    update(next) {
      snap = next;
      const { step, lang, theme, model: m } = next;
      if (theme !== lastTheme) {
        lastTheme = theme;
        setTheme(theme);
      }
      poses.root.visible = step !== BLEND_STEP;
      blend.root.visible = step === BLEND_STEP;
      poses.update(m, step, lang);
      blend.update(lang);
      region.show(step === SPEED_STEP);
      const key = step === BLEND_STEP ? 'blend' : m.path.key;
      if (step !== lastStep || key !== lastKey) {
        const stepChanged = step !== lastStep;
        frame(stepChanged && lastStep !== -1 && !next.reducedMotion, stepChanged);
        lastStep = step;
        lastKey = key;
      }
      viewport.requestRender();
    },
    setFrame(sample, t) {
      poses.setFrame(sample, t);
      viewport.requestRender();
    },
    setBlend(f) {
      blend.setFrame(f);
      viewport.requestRender();
    },
    dispose() {
      stopResize();
      poses.dispose();
      blend.dispose();
      region.dispose();
      labels.dispose();
      viewport.setView(savedView);
    },
  };
}
