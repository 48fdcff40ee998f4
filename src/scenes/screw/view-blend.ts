/**
 * The `screw` view's step 6, three.js only: the bar blended by linear blending of matrices (above) and
 * by dual quaternions (below), each a mesh whose positions are the model's (model-blend.ts) and whose
 * four dark stripes show the twist, with its two bones drawn through it. `setFrame` copies the
 * model's buffers into the meshes and recomputes their normals in place: no allocation.
 */
import * as THREE from 'three';
import { COLORS, type ColorToken } from '../../render/colors';
import { disposeObject } from '../../render/dispose';
import { LABEL_PRIORITY, type LabelLayer } from '../../render/labels';
import { createPolyline } from '../../render/polyline';
import type { Lang } from '../../kit/types';
import { BAR_HALF, BAR_RADIUS, BEND_DEG, JOINT, RIG, type BlendFrame } from './model-blend';
import { VIEW } from './strings';

/** Where the two bars stand (world z of each bar's root) and how far left they are moved. */
const LBS_Z = 0.9;
const DQS_Z = -1.1;
const SHIFT_X = -1.45;

/** Area-weighted vertex normals of an indexed mesh, into `out` (allocation-free). */
function writeNormals(pos: ArrayLike<number>, index: Uint16Array, out: Float32Array): void {
  out.fill(0);
  for (let k = 0; k < index.length; k += 3) {
    const a = 3 * index[k];
    const b = 3 * index[k + 1];
    const c = 3 * index[k + 2];
    const ux = pos[b] - pos[a];
    const uy = pos[b + 1] - pos[a + 1];
    const uz = pos[b + 2] - pos[a + 2];
    const vx = pos[c] - pos[a];
    const vy = pos[c + 1] - pos[a + 1];
    const vz = pos[c + 2] - pos[a + 2];
    const nx = uy * vz - uz * vy;
    const ny = uz * vx - ux * vz;
    const nz = ux * vy - uy * vx;
    out[a] += nx;
    out[a + 1] += ny;
    out[a + 2] += nz;
    out[b] += nx;
    out[b + 1] += ny;
    out[b + 2] += nz;
    out[c] += nx;
    out[c + 1] += ny;
    out[c + 2] += nz;
  }
  for (let v = 0; v < out.length; v += 3) {
    const l = Math.hypot(out[v], out[v + 1], out[v + 2]);
    if (l > 0) {
      out[v] /= l;
      out[v + 1] /= l;
      out[v + 2] /= l;
    }
  }
}

interface Bar {
  readonly group: THREE.Group;
  readonly mesh: THREE.Mesh;
  set(xyz: Float32Array): void;
}

function createBar(color: ColorToken, z: number): Bar {
  const geometry = new THREE.BufferGeometry();
  const position = new THREE.BufferAttribute(new Float32Array(3 * RIG.vertexCount), 3);
  const normal = new THREE.BufferAttribute(new Float32Array(3 * RIG.vertexCount), 3);
  position.setUsage(THREE.DynamicDrawUsage);
  normal.setUsage(THREE.DynamicDrawUsage);
  geometry.setAttribute('position', position);
  geometry.setAttribute('normal', normal);
  geometry.setIndex(new THREE.BufferAttribute(RIG.index, 1));
  geometry.addGroup(0, RIG.stripeStart, 0);
  geometry.addGroup(RIG.stripeStart, RIG.index.length - RIG.stripeStart, 1);
  geometry.boundingSphere = new THREE.Sphere(new THREE.Vector3(BAR_HALF, 0, 0), 2 * BAR_HALF);
  const materials = [
    new THREE.MeshStandardMaterial({ color: COLORS[color], roughness: 0.5, side: THREE.DoubleSide }),
    new THREE.MeshStandardMaterial({ color: COLORS.bodyAccent, roughness: 0.5, side: THREE.DoubleSide }),
  ];
  const mesh = new THREE.Mesh(geometry, materials);
  const group = new THREE.Group();
  group.position.set(SHIFT_X, 0, z);
  group.add(mesh);
  return {
    group,
    mesh,
    set(xyz) {
      (position.array as Float32Array).set(xyz);
      writeNormals(xyz, RIG.index, normal.array as Float32Array);
      position.needsUpdate = true;
      normal.needsUpdate = true;
    },
  };
}

export interface BlendFigure {
  readonly root: THREE.Group;
  readonly bodies: readonly THREE.Object3D[];
  /** The box the camera frames (world). */
  readonly box: { readonly min: [number, number, number]; readonly max: [number, number, number] };
  update(lang: Lang): void;
  /** Both bars at this frame. Allocation-free. */
  setFrame(frame: BlendFrame): void;
  setLineWidth(px: number): void;
  dispose(): void;
}

export function createBlendFigure(labels: LabelLayer): BlendFigure {
  const root = new THREE.Group();
  root.name = 'screw-blend';
  const lbs = createBar('euler', LBS_Z);
  const dqs = createBar('slerp', DQS_Z);
  root.add(lbs.group, dqs.group);
  // The bones: root → joint → tip (bone 2 bent by BEND_DEG, up), drawn through the bar.
  const bend = (BEND_DEG * Math.PI) / 180;
  const tip = [JOINT[0] + BAR_HALF * Math.cos(bend), 0, BAR_HALF * Math.sin(bend)];
  const bonePoints = new Float64Array([0, 0, 0, JOINT[0], JOINT[1], JOINT[2], tip[0], tip[1], tip[2]]);
  const bones = [lbs, dqs].map((bar) => {
    const line = createPolyline({ color: COLORS.axis, maxPoints: 3, widthPx: 2 });
    line.setPoints(bonePoints, 3);
    const mat = line.object.material as THREE.Material;
    mat.depthTest = false;
    line.object.renderOrder = 2;
    bar.group.add(line.object);
    return line;
  });
  const jointDots = [lbs, dqs].map((bar) => {
    const dot = new THREE.Mesh(
      new THREE.SphereGeometry(0.06, 12, 8),
      new THREE.MeshBasicMaterial({ color: COLORS.axis, depthTest: false }),
    );
    dot.renderOrder = 3;
    dot.position.set(JOINT[0], JOINT[1], JOINT[2]);
    bar.group.add(dot);
    return dot;
  });
  // The names above the LBS bar and below the DQS bar (free space), "joint" between the two.
  const tagLbs = labels.add(lbs.group, '', COLORS.euler, new THREE.Vector3(0.6, 0, BAR_RADIUS + 0.3), {
    priority: LABEL_PRIORITY.key,
  });
  const tagDqs = labels.add(dqs.group, '', COLORS.slerp, new THREE.Vector3(0.6, 0, -BAR_RADIUS - 0.3), {
    priority: LABEL_PRIORITY.key,
  });
  const tagJoint = labels.add(jointDots[0], '', COLORS.axis, new THREE.Vector3(0, 0, -BAR_RADIUS - 0.3));
  let lastLang = '';
  // The cube round the sphere that holds both bars and their labels (frameBox fits a box's sphere).
  const r = BAR_RADIUS + 0.3;
  const lo = [SHIFT_X - r, DQS_Z - r];
  const hi = [SHIFT_X + tip[0] + r, LBS_Z + tip[2] + r];
  const half = Math.hypot(hi[0] - lo[0], hi[1] - lo[1]) / 2 / Math.sqrt(3);
  const cx = (lo[0] + hi[0]) / 2;
  const cz = (lo[1] + hi[1]) / 2;
  const box = {
    min: [cx - half, -half, cz - half] as [number, number, number],
    max: [cx + half, half, cz + half] as [number, number, number],
  };

  return {
    root,
    bodies: [lbs.mesh, dqs.mesh],
    box,
    update(lang) {
      if (lang === lastLang) return;
      lastLang = lang;
      labels.setText(tagLbs, VIEW.lbs[lang]);
      labels.setText(tagDqs, VIEW.dqs[lang]);
      labels.setText(tagJoint, VIEW.joint[lang]);
    },
    setFrame(frame) {
      lbs.set(frame.lbs);
      dqs.set(frame.dqs);
    },
    setLineWidth(px) {
      for (const b of bones) b.setWidth(Math.max(2, px - 1));
    },
    dispose() {
      for (const b of bones) b.dispose();
      root.removeFromParent();
      disposeObject(root);
    },
  };
}
