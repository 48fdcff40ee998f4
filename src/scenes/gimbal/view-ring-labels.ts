/**
 * The gimbal's three ring labels ("ψ (z) outer", "φ (y) middle", "θ (x) inner"), coloured by their
 * axes. Where the view has room each stands in a column just left of the rig, outer above, inner
 * below, its right edge a few pixels from the sphere that holds the rings: never on a ring, a pivot
 * or another label, and still while the rings turn (at the lock the top of the rig belongs to the
 * aligned axes and the bottom to the lost one). A label with no room there (a narrow view, a long
 * word) stands just outside its own ring, at the ring's point furthest to the left, and the label
 * layer moves it aside if need be. Which of the two is decided when a state is shown or the view
 * is resized (`arrange`, which reads the labels' widths and the view's size from the page); an
 * animation's frames (`follow`) only move labels that stand on their rings, and allocate nothing.
 */
import * as THREE from 'three';
import type { CSS2DObject } from 'three/examples/jsm/renderers/CSS2DRenderer.js';
import { fill } from '../../kit/format';
import { tr, type Snapshot } from '../../kit/types';
import { cssColor } from '../../render/colors';
import { setLabelColor, type LabelLayer } from '../../render/labels';
import type { GimbalRing } from '../../render/ring-gizmo';
import type { Viewport } from '../../render/viewport';
import { ANGLE_SYMBOLS, AXIS_NAMES, type GimbalModel } from './model';
import type { Params } from './params';
import { AXIS_COLORS, R_OUTER, type Rig } from './view-rig';
import { VIEW, VIEW_RINGS } from './strings';

/**
 * Heights (world z) of the column's three labels, outer to inner: clear of z = 0, where the middle
 * ring's axis often runs out to the left.
 */
const COLUMN_Z = [1.3, 0.55, -0.4] as const;
/** Gap (px) between a label's right edge and the outer ring, and the least margin to the view's edge. */
const GAP_PX = 8;
const EDGE_PX = 4;
/** In a narrow view, a label sits this far outside its own ring. */
const RING_LABEL_OUT = 0.42;
/** How far past its radius the outer ring reaches (its tube and collars). */
const RIG_EDGE = 0.12;

export interface RingLabels {
  /** Makes the labels for a new rig (its order changed). */
  build(rig: Rig): void;
  /** Places the labels for the state shown, the camera and the view now (`left`: the screen's left). */
  arrange(left: THREE.Vector3): void;
  /** Follows the rings' angles in an animation's frame (labels on their rings only). */
  follow(left: THREE.Vector3): void;
  setTexts(snap: Snapshot<Params, GimbalModel>): void;
  dispose(): void;
}

export function createRingLabels(viewport: Viewport, labels: LabelLayer, world: THREE.Group): RingLabels {
  let list: CSS2DObject[] = [];
  let rig: Rig | null = null;
  /** The rig's rings, outer to inner (made once per rig: a frame allocates nothing). */
  let rings: readonly GimbalRing[] = [];
  /** The order the labels were coloured for (their colours follow the axes, so the order). */
  let coloredFor: string | null = null;
  /** Which labels stand in the column (the others on their rings). */
  const inColumn = [false, false, false];
  /** The screen's left the labels were last arranged for. */
  let lastLeft: THREE.Vector3 | null = null;
  // The view's size changes after the first layout (and with the window): arrange again then.
  const resized = new ResizeObserver(() => {
    if (!lastLeft) return;
    arrange(lastLeft);
    viewport.requestRender();
  });
  resized.observe(viewport.host);
  // Scratch.
  const q = new THREE.Quaternion();
  const n = new THREE.Vector3();
  const d = new THREE.Vector3();
  const toRig = new THREE.Vector3();
  const forward = new THREE.Vector3();
  const right = new THREE.Vector3();

  /** Puts in the column every label that has room there; says which did. */
  function column(left: THREE.Vector3): void {
    inColumn.fill(false);
    const camera = viewport.camera;
    const w = viewport.host.clientWidth;
    const h = viewport.host.clientHeight;
    // Where the rig's centre is on the screen, from the camera's place and aim (its matrices may
    // not be up to date before the first frame): depth and sideways offset in the camera's frame.
    forward.subVectors(viewport.controls.target, camera.position).normalize();
    right.crossVectors(forward, camera.up).normalize();
    toRig.copy(camera.position).negate();
    const depth = toRig.dot(forward);
    const pxPerUnit = h / (2 * depth * Math.tan(THREE.MathUtils.degToRad(camera.fov) / 2));
    if (!(w > 0 && pxPerUnit > 0)) return;
    const centrePx = w / 2 + toRig.dot(right) * pxPerUnit;
    const sphere = R_OUTER + RIG_EDGE;
    for (let k = 0; k < 3; k++) {
      const wPx = list[k].element.offsetWidth;
      // The rings lie inside a sphere: at this height it reaches this far to the left.
      const reach = Math.sqrt(sphere * sphere - COLUMN_Z[k] * COLUMN_Z[k]);
      if (!(wPx > 0) || centrePx - reach * pxPerUnit - GAP_PX - wPx < EDGE_PX) continue;
      list[k].position.copy(left).multiplyScalar(reach + (GAP_PX + wPx / 2) / pxPerUnit);
      list[k].position.z = COLUMN_Z[k];
      inColumn[k] = true;
    }
  }

  /** The labels not in the column just outside their own rings, at the point furthest to `left`. */
  function onRings(left: THREE.Vector3): void {
    const r = rig!;
    q.identity();
    for (let k = 0; k < 3; k++) {
      // The rings nest: each one's world turn is its parent's times its own.
      q.multiply(rings[k].object.quaternion);
      if (inColumn[k]) continue;
      n.copy(r.ringNormals[k]).applyQuaternion(q);
      d.copy(left);
      d.z += COLUMN_Z[k];
      d.addScaledVector(n, -d.dot(n));
      // A ring seen edge-on from the left keeps its last spot.
      if (d.lengthSq() < 1e-6) continue;
      list[k].position.copy(d).setLength(r.ringRadii[k] + RING_LABEL_OUT);
    }
  }

  function arrange(left: THREE.Vector3): void {
    if (!rig) return;
    lastLeft = left;
    column(left);
    onRings(left);
  }

  return {
    build(next) {
      rig = next;
      rings = [next.outer, next.middle, next.inner];
      for (const l of list) {
        l.removeFromParent();
        l.element.remove();
      }
      list = [0, 1, 2].map(() => labels.add(world, '', undefined, undefined, { priority: 1 }));
      labels.avoid([next.body]);
      coloredFor = null;
      inColumn.fill(false);
    },
    arrange,
    follow(left) {
      if (rig && !inColumn.every(Boolean)) onRings(left);
    },
    setTexts({ lang, model: m }) {
      const recolor = coloredFor !== m.order;
      coloredFor = m.order;
      [m.seq.outer, m.seq.middle, m.seq.inner].forEach((g, k) => {
        const l = list[k];
        labels.setText(
          l,
          fill(tr(VIEW.ring, lang), {
            sym: ANGLE_SYMBOLS[g.angleIndex],
            axis: AXIS_NAMES[g.axis],
            ring: tr(VIEW_RINGS[k], lang),
          }),
        );
        if (recolor) {
          setLabelColor(l, cssColor(AXIS_COLORS[g.axis]));
          l.element.style.fontWeight = '700';
        }
      });
    },
    dispose() {
      resized.disconnect();
      for (const l of list) l.removeFromParent();
    },
  };
}
