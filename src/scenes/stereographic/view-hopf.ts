/**
 * Step 5's figure: the projected S³ (src/render/s3-frame, from −1, as in the double-cover scene)
 * with the fibres of the chosen base points, each coloured by its base point, and beside it the
 * small S² of base points (click it to add one). Preallocated for MAX_BASE fibres.
 */
import * as THREE from 'three';
import { fibrePoint, hopfLift, type MutQuat, type Vec3 } from '../../math';
import { COLORS } from '../../render/colors';
import { setLabelColor, type LabelLayer } from '../../render/labels';
import { createS3Frame, type S3Frame } from '../../render/s3-frame';
import { disposeObject } from '../../render/dispose';
import { createBrokenCurve, type BrokenCurve } from './view-curves';

export const MAX_BASE = 16;
export const S3_BOUND = 2.4;
const FIBRE_SAMPLES = 193;
/** Where the small S² of base points sits, and its radius. */
export const BASE_CENTRE = new THREE.Vector3(3.7, 0, 1.3);
export const BASE_RADIUS = 0.75;

/** The colour of a base point: hue from its longitude, lightness from its height. */
export function baseColor(b: Vec3, out: THREE.Color): THREE.Color {
  const hue = (Math.atan2(b[1], b[0]) / (2 * Math.PI) + 1) % 1;
  return out.setHSL(hue, 0.85, 0.42 + 0.16 * b[2]);
}

export interface HopfFigure {
  readonly group: THREE.Group;
  readonly baseSphere: THREE.Mesh;
  setBase(base: readonly Vec3[]): void;
  setWidth(px: number): void;
  setNeutral(color: string): void;
  setInfinityText(text: string): void;
  dispose(): void;
}

const _q0: MutQuat = [1, 0, 0, 0];
const _q: MutQuat = [1, 0, 0, 0];
const _v = new THREE.Vector3();
const _c = new THREE.Color();

export function createHopfFigure(
  layer: LabelLayer,
  text: { base: string; infinity: string },
  widthPx: number,
): HopfFigure {
  const group = new THREE.Group();
  const frame: S3Frame = createS3Frame({
    bound: S3_BOUND,
    labels: layer,
    lineWidthPx: widthPx,
    infinityText: text.infinity,
    sphereOpacity: 0.06,
  });
  group.add(frame.group);
  const fibres: BrokenCurve[] = [];
  for (let i = 0; i < MAX_BASE; i++) {
    const c = createBrokenCurve({ maxPoints: FIBRE_SAMPLES, color: COLORS.body, widthPx: widthPx + 1 });
    fibres.push(c);
    frame.group.add(c.group);
  }
  const xyz = new Float64Array(3 * FIBRE_SAMPLES);
  const ok = new Uint8Array(FIBRE_SAMPLES);

  const baseSphere = new THREE.Mesh(
    new THREE.SphereGeometry(BASE_RADIUS, 40, 28),
    new THREE.MeshPhongMaterial({ color: COLORS.body, transparent: true, opacity: 0.35, depthWrite: false }),
  );
  baseSphere.position.copy(BASE_CENTRE);
  group.add(baseSphere);
  const dot = new THREE.SphereGeometry(0.07, 16, 12);
  const dots: THREE.Mesh[] = [];
  for (let i = 0; i < MAX_BASE; i++) {
    const m = new THREE.Mesh(dot, new THREE.MeshBasicMaterial({ color: COLORS.body }));
    m.visible = false;
    dots.push(m);
    group.add(m);
  }
  const baseLabel = layer.add(
    group,
    text.base,
    undefined,
    new THREE.Vector3(BASE_CENTRE.x, 0, BASE_CENTRE.z + BASE_RADIUS + 0.3),
  );

  return {
    group,
    baseSphere,
    setBase(base) {
      for (let f = 0; f < MAX_BASE; f++) {
        const show = f < base.length;
        fibres[f].group.visible = show;
        dots[f].visible = show;
        if (!show) continue;
        const b = base[f];
        baseColor(b, _c);
        fibres[f].setColor(_c);
        (dots[f].material as THREE.MeshBasicMaterial).color.copy(_c);
        dots[f].position.set(
          BASE_CENTRE.x + BASE_RADIUS * b[0],
          BASE_CENTRE.y + BASE_RADIUS * b[1],
          BASE_CENTRE.z + BASE_RADIUS * b[2],
        );
        hopfLift(b, _q0);
        for (let i = 0; i < FIBRE_SAMPLES; i++) {
          fibrePoint(_q0, (2 * Math.PI * i) / (FIBRE_SAMPLES - 1), _q);
          const status = frame.project(_q, _v);
          ok[i] = status === 'finite' ? 1 : 0;
          xyz[3 * i] = _v.x;
          xyz[3 * i + 1] = _v.y;
          xyz[3 * i + 2] = _v.z;
        }
        fibres[f].set(xyz, ok, FIBRE_SAMPLES, S3_BOUND);
      }
    },
    setWidth(px) {
      frame.setLineWidth(px);
      for (const f of fibres) f.setWidth(px + 1);
    },
    setNeutral(color) {
      frame.setNeutralColor(color);
      setLabelColor(baseLabel, color);
    },
    setInfinityText(t) {
      frame.setInfinityText(t);
    },
    dispose() {
      for (const f of fibres) f.dispose();
      frame.dispose();
      baseLabel.removeFromParent();
      baseLabel.element.remove();
      group.removeFromParent();
      disposeObject(group);
    },
  };
}
