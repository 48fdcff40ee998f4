/**
 * The three.js view of `reflections`: up to four plane gizmos with their normals' names, the bodies
 * (view-bodies.ts: the chiral body, its images and the body moving along the motion) and the guides
 * (view-guides.ts: the axis, the arcs φ and of the turn played, the translation arrow and the trace
 * that a point of the body follows). Everything is drawn from the model: where things stand comes
 * from its layout (model-layout.ts); the body is placed by the composed matrix itself (or the screw
 * at time t), never by an axis recomputed here, so nearly parallel planes keep the view steady
 * (docs/lecture-notes.md §4.8).
 *
 * `setTime` runs every animation frame and allocates nothing.
 */
import * as THREE from 'three';
import { createAxes } from '../../render/axes';
import { COLORS, type ThemeName } from '../../render/colors';
import { disposeObject } from '../../render/dispose';
import { createLabelLayer } from '../../render/labels';
import { createPlaneGizmo, type PlaneGizmo } from '../../render/plane-gizmo';
import type { Viewport } from '../../render/viewport';
import type { Lang } from '../../kit/types';
import { FRAME_SHARE } from './model-layout';
import { PLANE_COUNT } from './params';
import type { Model } from './model';
import { createBodies, tag, type Label } from './view-bodies';
import { createGuides } from './view-guides';

const PLANE_COLORS = [COLORS.plane1, COLORS.plane2, COLORS.plane3, COLORS.plane4];
const SUB = '₀₁₂₃₄';

export interface View {
  readonly root: THREE.Group;
  /** The four plane gizmos (the first `count` act and are shown). */
  readonly gizmos: readonly PlaneGizmo[];
  /** The meshes a pointer can grab (the acting planes' handles). */
  handles(): THREE.Object3D[];
  setTheme(theme: ThemeName): void;
  /** Frames the step's objects (the body, its images, the discs' centres): glides unless `animate` is false. */
  frame(m: Model, animate: boolean): void;
  /** Draws the model (everything but the moving body's time). */
  setModel(c: Model, lang: Lang): void;
  /**
   * Places the moving body at time t of the motion (t = 1: the composed matrix itself) and grows the
   * trace and the turn's arc with it. Runs every frame: no allocation. Outside an animation the
   * caller asks for a frame (`viewport.requestRender()`).
   */
  setTime(t: number): void;
  dispose(): void;
}

export function createView(viewport: Viewport, theme: ThemeName): View {
  const root = new THREE.Group();
  const bodies = createBodies();
  root.name = 'reflections';
  viewport.scene.add(root);
  const labels = createLabelLayer(viewport);
  root.add(createAxes(1.6));
  bodies.addTo(root);
  const gizmos: PlaneGizmo[] = [];
  const planeLabels: Label[] = [];
  for (let i = 0; i < PLANE_COUNT; i++) {
    const g = createPlaneGizmo({
      color: PLANE_COLORS[i],
      name: `plane-${i + 1}`,
      radius: 1.8,
      opacity: 0.14,
    });
    g.group.userData.planeIndex = i;
    gizmos.push(g);
    root.add(g.group);
    // Beyond the normal's tip, clear of the tilt handle: "n₁" names the arrow as the derivation does.
    planeLabels.push(tag(labels, g.group, PLANE_COLORS[i], new THREE.Vector3(0, 0, g.arrowLength + 0.5)));
  }
  const guides = createGuides(root, theme);
  bodies.label(labels, root);
  guides.label(labels, root);
  let model: Model | null = null;

  function setTheme(next: ThemeName): void {
    guides.setTheme(next);
    for (const g of gizmos) g.setBold(next === 'projector');
  }
  setTheme(theme);

  return {
    root,
    gizmos,
    handles() {
      const list: THREE.Object3D[] = [];
      for (const g of gizmos) if (g.group.visible) list.push(...g.handles);
      return list;
    },
    setTheme,
    frame(m, animate) {
      viewport.frameBox(m.layout.box, { animate, fill: FRAME_SHARE });
    },
    setModel(c, lang) {
      model = c;
      const L = c.layout;
      for (let i = 0; i < PLANE_COUNT; i++) {
        const g = gizmos[i];
        const active = i < c.count;
        g.group.visible = active;
        const p = c.allPlanes[i];
        if (active) {
          g.set(p.normal, p.offset, L.discCentres[i]);
          g.setRadius(L.discRadii[i]);
        }
        labels.setText(planeLabels[i], active ? `n${SUB[i + 1]}` : '');
      }
      bodies.set(c, lang);
      guides.set(c, lang);
    },
    setTime(t) {
      const c = model;
      if (!c || !c.screw) return;
      bodies.setTime(c, t);
      guides.setTime(t);
    },
    dispose() {
      for (const g of gizmos) g.dispose();
      guides.dispose();
      labels.dispose();
      root.removeFromParent();
      disposeObject(root);
    },
  };
}
