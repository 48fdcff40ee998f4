/**
 * The quaternion twin of the gimbal view (three.js only): beside the rig, the same aircraft turned by
 * the quaternion alone (no rings), and q's four components as bars standing on a base, each named at
 * its foot on the side the bar does not grow to. `pose(q)` allocates nothing.
 */
import * as THREE from 'three';
import { toThreeQuaternion } from '../../render/adapters';
import { COLORS } from '../../render/colors';
import { LABEL_PRIORITY, type LabelLayer } from '../../render/labels';
import type { Quat } from '../../math';
import type { CSS2DObject } from 'three/examples/jsm/renderers/CSS2DRenderer.js';
import { createAircraft } from './view-aircraft';

/** Where the quaternion twin sits, beside the rig. */
const TWIN_POS = new THREE.Vector3(0.4, 4.0, 0.3);
/** The bars' base (twin frame, z) and how far from it a component's name sits. */
const BAR_BASE_Z = -1.2;
const BAR_LABEL_BELOW = BAR_BASE_Z - 0.22;
const BAR_LABEL_ABOVE = BAR_BASE_Z + 0.22;

export interface Twin {
  /** The label over the twin ("q: no rings, no lock"). */
  readonly label: CSS2DObject;
  /** The twin aircraft. */
  readonly body: THREE.Group;
  /** The base the bars stand on. */
  readonly base: THREE.Mesh;
  /** Turns the twin to `q` and sets the bars to its components. */
  pose(q: Quat): void;
}

export function createTwin(world: THREE.Group, labels: LabelLayer): Twin {
  const group = new THREE.Group();
  group.position.copy(TWIN_POS);
  world.add(group);
  const twin = createAircraft({ length: 1.7 });
  group.add(twin);
  const label = labels.add(group, '', COLORS.q, new THREE.Vector3(0, 0, 1.2), {
    priority: LABEL_PRIORITY.key,
  });
  const barColors = [COLORS.q, COLORS.i, COLORS.j, COLORS.k];
  const barGeom = new THREE.BoxGeometry(0.22, 0.22, 1);
  const bars = barColors.map((c, k) => {
    const mesh = new THREE.Mesh(barGeom, new THREE.MeshStandardMaterial({ color: c, roughness: 0.5 }));
    mesh.position.set(0, -0.84 + k * 0.56, -1.2);
    group.add(mesh);
    return mesh;
  });
  const barLabels = barColors.map((c, k) =>
    labels.add(group, `a_${k}`, c, new THREE.Vector3(0, -0.84 + k * 0.56, BAR_LABEL_BELOW)),
  );
  const barBase = new THREE.Mesh(
    new THREE.BoxGeometry(0.5, 2.2, 0.02),
    new THREE.MeshStandardMaterial({ color: COLORS.body, transparent: true, opacity: 0.5 }),
  );
  barBase.position.set(0, 0, -1.2);
  group.add(barBase);

  return {
    label,
    body: twin,
    base: barBase,
    pose(q) {
      toThreeQuaternion(q, twin.quaternion);
      for (let k = 0; k < 4; k++) {
        const c = q[k];
        bars[k].scale.z = Math.max(Math.abs(c), 0.004);
        bars[k].position.z = BAR_BASE_Z + c / 2;
        barLabels[k].position.z = c >= 0 ? BAR_LABEL_BELOW : BAR_LABEL_ABOVE;
      }
    },
  };
}
