/**
 * Step 1's figure: the circle S¹ in the plane y = 0 (x₁ to the right, x₂ up), the line ℝ (x₂ = 0),
 * the pole N = (0, 1), a point x of the circle, the line from N through x and where it meets ℝ,
 * p(x) = x₁/(1 − x₂). Updates write in place.
 */
import * as THREE from 'three';
import { COLORS } from '../../render/colors';
import { LABEL_PRIORITY, type LabelLayer, setLabelColor } from '../../render/labels';
import { createPolyline } from '../../render/polyline';
import { disposeObject } from '../../render/dispose';

/** How far the line ℝ is drawn each way. */
export const LINE_HALF = 4.5;

export interface S1Figure {
  readonly group: THREE.Group;
  /** The point at angle φ (radians) and its image t (null at N). */
  set(angleRad: number, image: number | null): void;
  setColors(text: string, widthPx: number): void;
  dispose(): void;
}

export function createS1Figure(
  layer: LabelLayer,
  text: { pole: string; x: string; px: string; line: string },
): S1Figure {
  const group = new THREE.Group();
  const circle = createPolyline({ color: COLORS.body, maxPoints: 129, widthPx: 2 });
  const pts = new Float32Array(3 * 129);
  for (let i = 0; i < 129; i++) {
    const t = (2 * Math.PI * i) / 128;
    pts[3 * i] = Math.cos(t);
    pts[3 * i + 2] = Math.sin(t);
  }
  circle.setPoints(pts, 129);
  const line = createPolyline({ color: COLORS.body, maxPoints: 2, widthPx: 2 });
  line.setPoints([-LINE_HALF, 0, 0, LINE_HALF, 0, 0], 2);
  const ray = createPolyline({ color: COLORS.axis, maxPoints: 2, widthPx: 2, dashed: true, dashSize: 0.08 });
  const rayPts = new Float32Array(6);
  const ticks = createPolyline({ color: COLORS.body, maxPoints: 2 * 9 * 2, widthPx: 1 });
  const tickPts: number[] = [];
  for (let k = -4; k <= 4; k++) tickPts.push(k, 0, 0, k, 0, 0.09, k, 0, 0);
  ticks.setPoints(tickPts, tickPts.length / 3);
  group.add(circle.object, line.object, ray.object, ticks.object);

  const dot = new THREE.SphereGeometry(0.06, 16, 12);
  const poleDot = new THREE.Mesh(dot, new THREE.MeshBasicMaterial({ color: COLORS.k }));
  poleDot.position.set(0, 0, 1);
  const xDot = new THREE.Mesh(dot, new THREE.MeshBasicMaterial({ color: COLORS.bodyAccent }));
  const pDot = new THREE.Mesh(dot, new THREE.MeshBasicMaterial({ color: COLORS.bodyAccent }));
  group.add(poleDot, xDot, pDot);
  const poleLabel = layer.add(group, text.pole, COLORS.k, new THREE.Vector3(0.1, 0, 1.25));
  const xLabel = layer.add(group, text.x, COLORS.bodyAccent);
  const pLabel = layer.add(group, text.px, COLORS.bodyAccent);
  const lineLabel = layer.add(group, text.line, undefined, new THREE.Vector3(LINE_HALF - 0.2, 0, 0.22), {
    priority: LABEL_PRIORITY.axis,
  });
  const labels = [poleLabel, xLabel, pLabel, lineLabel];

  return {
    group,
    set(angleRad, image) {
      const x = Math.cos(angleRad);
      const z = Math.sin(angleRad);
      xDot.position.set(x, 0, z);
      // The label sits outside the circle, beside the point.
      xLabel.position.set(1.28 * x, 0, 1.28 * z);
      rayPts[0] = 0;
      rayPts[1] = 0;
      rayPts[2] = 1;
      const inside = image !== null && Math.abs(image) <= LINE_HALF;
      pDot.visible = inside;
      pLabel.visible = inside;
      if (inside) {
        rayPts[3] = image;
        rayPts[5] = 0;
        pDot.position.set(image, 0, 0);
        pLabel.position.set(image, 0, -0.3);
      } else {
        // Off the drawn line (or at N): the ray runs to the edge of the picture.
        const dx = x;
        const dz = z - 1;
        const l = Math.hypot(dx, dz) || 1;
        const k = LINE_HALF / l;
        rayPts[3] = dx * k;
        rayPts[5] = 1 + dz * k;
      }
      rayPts[4] = 0;
      ray.setPoints(rayPts, 2);
    },
    setColors(textColor, w) {
      circle.setWidth(w);
      line.setWidth(w);
      ray.setWidth(w);
      setLabelColor(lineLabel, textColor);
    },
    dispose() {
      for (const l of labels) {
        l.removeFromParent();
        l.element.remove();
      }
      circle.dispose();
      line.dispose();
      ray.dispose();
      ticks.dispose();
      group.removeFromParent();
      disposeObject(group);
    },
  };
}
