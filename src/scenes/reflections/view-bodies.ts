/**
 * The bodies of the reflections view (three.js only): the chiral body F, its first mirror image
 * S₁(F), the image of the composite (a ghost where the body moves there, the mirror image where it
 * cannot), the body moving along the motion, and their labels. Each is placed by a matrix of the
 * model (the composed matrix, or the screw at time t), never by an axis recomputed here.
 */
import * as THREE from 'three';
import type { CSS2DObject } from 'three/examples/jsm/renderers/CSS2DRenderer.js';
import { lectureMat4ToThree } from '../../render/adapters';
import { createChiralBody } from '../../render/chiral-body';
import { COLORS, cssColor } from '../../render/colors';
import type { LabelLayer } from '../../render/labels';
import { tr, type Lang } from '../../kit/types';
import { reflectionMatrix } from '../../math';
import { BODY_RADIUS, BODY_SCALE } from './model-layout';
import { motionMatrix, type Model } from './model';
import { VIEW } from './strings';

export type Label = CSS2DObject;

/** Labels of the copies stand this far above their centres. */
export const LABEL_LIFT = BODY_RADIUS + 0.3;
const SUB = '₀₁₂₃₄';

const _m = new Float64Array(16);
const _m4 = new THREE.Matrix4();

/** A label in the theme's text colour, marked with its object's colour (readable on any ground). */
export function tag(labels: LabelLayer, parent: THREE.Object3D, color: string, at?: THREE.Vector3): Label {
  const l = labels.add(parent, '', undefined, at);
  l.element.classList.add('refl-tag');
  l.element.style.borderLeftColor = cssColor(color, 'line');
  return l;
}

/** "S₂∘S₁(F)" for `count` planes. */
function composedName(count: number): string {
  const parts: string[] = [];
  for (let i = count; i >= 1; i--) parts.push(`S${SUB[i]}`);
  return `${parts.join('∘')}(F)`;
}

function bodyRoot(opts: Parameters<typeof createChiralBody>[0]): THREE.Group {
  const root = new THREE.Group();
  root.matrixAutoUpdate = false;
  root.add(createChiralBody({ scale: BODY_SCALE, ...opts }));
  return root;
}

function setLectureMatrix(obj: THREE.Object3D, m: ArrayLike<number>): void {
  lectureMat4ToThree(m, obj.matrix);
  obj.matrixWorldNeedsUpdate = true;
}

export interface Bodies {
  /** Adds the bodies to the view's root (ghosts drawn after the translucent discs). */
  addTo(root: THREE.Group): void;
  /** Makes the bodies' labels (after the planes' and before the guides', the order they are placed in). */
  label(labels: LabelLayer, root: THREE.Group): void;
  /** Places the bodies and their labels for the model. */
  set(c: Model, lang: Lang): void;
  /** Places the moving body at time t of the motion (t = 1: the composed matrix). No allocation. */
  setTime(c: Model, t: number): void;
}

/** The six bodies (made first: the view's objects are drawn in the order they were made, on ties). */
export function createBodies(): Bodies {
  const startSolid = bodyRoot({});
  const startGhost = bodyRoot({ opacity: 0.4 });
  const moving = bodyRoot({});
  const mirrorImage = bodyRoot({ color: COLORS.mirrored, accent: COLORS.body });
  const s1Ghost = bodyRoot({ color: COLORS.mirrored, opacity: 0.35 });
  const endGhost = bodyRoot({ opacity: 0.2 });
  const all = [startSolid, startGhost, moving, mirrorImage, s1Ghost, endGhost];
  let startLabel: Label | null = null;
  let mirrorLabel: Label | null = null;
  let s1Label: Label | null = null;
  let imageLabel: Label | null = null;
  let layer: LabelLayer | null = null;

  function set(c: Model, lang: Lang): void {
    const L = c.layout;
    const odd = c.determinant === -1;
    for (const b of all) b.children[0].position.set(L.body[0], L.body[1], L.body[2]);
    startSolid.visible = odd;
    startGhost.visible = !odd;
    moving.visible = !odd;
    mirrorImage.visible = odd;
    if (odd) setLectureMatrix(mirrorImage, c.matrix);
    // S₁(F): the first mirror image, so that two mirror images are seen to make one motion.
    const showS1 = !odd && c.count >= 2;
    s1Ghost.visible = showS1;
    if (showS1) setLectureMatrix(s1Ghost, reflectionMatrix(c.planes[0]));
    const moves = !odd && c.info.type !== 'identity';
    endGhost.visible = moves;
    setLectureMatrix(endGhost, c.matrix);
    if (!layer) return;
    const lift = (l: Label, x: readonly number[]): void => {
      l.position.set(x[0], x[1], x[2] + LABEL_LIFT);
    };
    lift(startLabel!, L.body);
    layer.setText(startLabel!, tr(VIEW.start, lang));
    layer.setText(mirrorLabel!, odd ? `${composedName(c.count)}: ${tr(VIEW.mirror, lang)}` : '');
    lift(mirrorLabel!, L.image);
    layer.setText(s1Label!, showS1 ? 'S₁(F)' : '');
    lift(s1Label!, L.s1);
    layer.setText(imageLabel!, moves ? composedName(c.count) : '');
    lift(imageLabel!, L.image);
  }

  return {
    addTo(root) {
      for (const b of all) root.add(b);
      for (const b of [startGhost, s1Ghost, endGhost]) b.traverse((o) => (o.renderOrder = 2));
    },
    label(labels, root) {
      layer = labels;
      startLabel = tag(labels, root, COLORS.body);
      mirrorLabel = tag(labels, root, COLORS.mirrored);
      s1Label = tag(labels, root, COLORS.mirrored);
      imageLabel = tag(labels, root, COLORS.body);
    },
    set,
    setTime(c, t) {
      if (!c.screw) return;
      if (t >= 1) {
        for (let i = 0; i < 16; i++) _m[i] = c.matrix[i];
      } else motionMatrix(c.screw, t, _m);
      lectureMat4ToThree(_m, _m4);
      moving.matrix.copy(_m4);
      moving.matrixWorldNeedsUpdate = true;
      endGhost.visible = t < 0.995 && c.info.type !== 'identity';
    },
  };
}
