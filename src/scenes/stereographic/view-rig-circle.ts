/**
 * Step 2's figure on the rig: a circle C of the sphere (the plane n·x = d cuts it), its image p(C)
 * in the plane x₃ = 0 (a circle, or a line when C passes through N, drawn where it lies in the
 * disc), a few rays from N through points of C to their images, and the labels C and p(C). Made
 * once; `set` writes in place.
 */
import type * as THREE from 'three';
import { stereographicFromPole, type MutComplex, type MutVec3, type Quat, type Vec3 } from '../../math';
import { COLORS } from '../../render/colors';
import { LABEL_PRIORITY, type LabelLayer } from '../../render/labels';
import { createPolyline, type Polyline } from '../../render/polyline';
import { createBrokenCurve } from './view-curves';

/** Radius of the drawn part of the rig's plane (the picture and the image are clipped there). */
export const PLANE_R = 2.4;
const CIRCLE_SAMPLES = 181;
const RAYS = 10;
const ID: Quat = [1, 0, 0, 0];

export interface CircleFigure {
  /** The circle n·x = d (in the rig's own frame, pole N) and its image; null hides them. */
  set(normal: Vec3 | null, offset: number): void;
  setWidth(px: number): void;
  dispose(): void;
}

const _z: MutComplex = [0, 0];
const _x: MutVec3 = [0, 0, 0];

export function createCircleFigure(
  group: THREE.Group,
  layer: LabelLayer,
  text: { c: string; pc: string },
): CircleFigure {
  const circle = createPolyline({ color: COLORS.circle, maxPoints: CIRCLE_SAMPLES, widthPx: 3 });
  const image = createBrokenCurve({ maxPoints: CIRCLE_SAMPLES, color: COLORS.circle, widthPx: 3 });
  const rays: Polyline[] = [];
  for (let i = 0; i < RAYS; i++) {
    const r = createPolyline({ color: COLORS.circle, maxPoints: 2, widthPx: 1, opacity: 0.6 });
    rays.push(r);
    group.add(r.object);
  }
  group.add(circle.object, image.group);
  const cLabel = layer.add(group, text.c, COLORS.circle, undefined, { priority: LABEL_PRIORITY.key });
  const pcLabel = layer.add(group, text.pc, COLORS.circle, undefined, { priority: LABEL_PRIORITY.key });
  const circleXyz = new Float64Array(3 * CIRCLE_SAMPLES);
  const xyz = new Float64Array(3 * CIRCLE_SAMPLES);
  const ok = new Uint8Array(CIRCLE_SAMPLES);
  const flat = new Float32Array(3 * CIRCLE_SAMPLES);
  const rayXyz = new Float32Array(6);

  function place(label: typeof cLabel, p: Vec3, dx: number, dy: number, dz: number): void {
    label.position.set(p[0] + dx, p[1] + dy, p[2] + dz);
  }

  function set(n: Vec3 | null, d: number): void {
    const show = n !== null;
    circle.object.visible = show;
    image.group.visible = show;
    cLabel.visible = pcLabel.visible = show;
    for (const r of rays) r.object.visible = show;
    if (!n) return;
    // Points of the circle: centre d·n, radius √(1 − d²), in the plane ⊥ n.
    const a: Vec3 = Math.abs(n[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0];
    const b1x = n[1] * a[2] - n[2] * a[1];
    const b1y = n[2] * a[0] - n[0] * a[2];
    const b1z = n[0] * a[1] - n[1] * a[0];
    const bl = Math.hypot(b1x, b1y, b1z);
    const u1: Vec3 = [b1x / bl, b1y / bl, b1z / bl];
    const u2: Vec3 = [n[1] * u1[2] - n[2] * u1[1], n[2] * u1[0] - n[0] * u1[2], n[0] * u1[1] - n[1] * u1[0]];
    const rr = Math.sqrt(Math.max(0, 1 - d * d));
    for (let i = 0; i < CIRCLE_SAMPLES; i++) {
      const t = (2 * Math.PI * i) / (CIRCLE_SAMPLES - 1);
      const c = rr * Math.cos(t);
      const s = rr * Math.sin(t);
      for (let k = 0; k < 3; k++) circleXyz[3 * i + k] = d * n[k] + c * u1[k] + s * u2[k];
      flat[3 * i] = circleXyz[3 * i];
      flat[3 * i + 1] = circleXyz[3 * i + 1];
      flat[3 * i + 2] = circleXyz[3 * i + 2];
      _x[0] = circleXyz[3 * i];
      _x[1] = circleXyz[3 * i + 1];
      _x[2] = circleXyz[3 * i + 2];
      const z = stereographicFromPole(ID, _x, _z);
      const inside = z !== null && z[0] * z[0] + z[1] * z[1] <= PLANE_R * PLANE_R;
      ok[i] = inside ? 1 : 0;
      if (inside) {
        xyz[3 * i] = z[0];
        xyz[3 * i + 1] = z[1];
        xyz[3 * i + 2] = 0;
      }
    }
    circle.setPoints(flat, CIRCLE_SAMPLES);
    image.set(xyz, ok, CIRCLE_SAMPLES, PLANE_R);
    // Rays from N through points of C to their images (or to the plane's edge).
    for (let j = 0; j < RAYS; j++) {
      const i = Math.round((j * (CIRCLE_SAMPLES - 1)) / RAYS);
      rayXyz[0] = 0;
      rayXyz[1] = 0;
      rayXyz[2] = 1;
      let tx = circleXyz[3 * i];
      let ty = circleXyz[3 * i + 1];
      let tz = circleXyz[3 * i + 2];
      if (ok[i]) {
        tx = xyz[3 * i];
        ty = xyz[3 * i + 1];
        tz = 0;
      }
      rayXyz[3] = tx;
      rayXyz[4] = ty;
      rayXyz[5] = tz;
      rays[j].setPoints(rayXyz, 2);
    }
    // Labels: C at its lowest point seen from the front, p(C) at an image point inside the plane.
    let lo = 0;
    for (let i = 1; i < CIRCLE_SAMPLES; i++) if (circleXyz[3 * i + 1] < circleXyz[3 * lo + 1]) lo = i;
    place(cLabel, [circleXyz[3 * lo], circleXyz[3 * lo + 1], circleXyz[3 * lo + 2]], 0, -0.12, 0.14);
    let best = -1;
    for (let i = 0; i < CIRCLE_SAMPLES; i++)
      if (ok[i] && (best < 0 || xyz[3 * i + 1] < xyz[3 * best + 1])) best = i;
    pcLabel.visible = best >= 0;
    if (best >= 0) place(pcLabel, [xyz[3 * best], xyz[3 * best + 1], 0], 0, -0.18, 0.05);
  }

  return {
    set,
    setWidth(px) {
      circle.setWidth(px);
      image.setWidth(px);
    },
    dispose() {
      for (const r of rays) r.dispose();
      circle.dispose();
      image.dispose();
      for (const l of [cLabel, pcLabel]) {
        l.removeFromParent();
        l.element.remove();
      }
    },
  };
}
