/**
 * The algebra view's meshes (three.js core only, so that the first scene's chunk carries no line
 * shader): a thick arrow, an arc with an arrowhead that can be drawn in part, and a thin rod.
 * Nothing here allocates once built, except `Arc.set` when the angle or the thickness changes.
 */
import * as THREE from 'three';
import { vec3Cross, vec3Length } from '../../math';
import type { MutVec3, Vec3 } from '../../math/types';
import type { CSS2DObject } from 'three/examples/jsm/renderers/CSS2DRenderer.js';
import { cssColor } from '../../render/colors';
import { setLabelColor } from '../../render/labels';

const _up = new THREE.Vector3(0, 1, 0);
const _dir = new THREE.Vector3();
const _ex = new THREE.Vector3();
const _ey = new THREE.Vector3();
const _ez = new THREE.Vector3();
const _m4 = new THREE.Matrix4();
const _e: MutVec3 = [0, 0, 0];

/** An arrow made of meshes (a cylinder and a cone), so that it can be thick. */
export class MeshArrow {
  readonly group = new THREE.Group();
  private readonly shaft: THREE.Mesh;
  private readonly head: THREE.Mesh;
  private readonly material: THREE.MeshStandardMaterial;
  readonly label: CSS2DObject;

  constructor(
    shaftGeo: THREE.BufferGeometry,
    headGeo: THREE.BufferGeometry,
    color: string,
    label: (parent: THREE.Object3D) => CSS2DObject,
    opacity = 1,
  ) {
    this.material = new THREE.MeshStandardMaterial({
      color,
      roughness: 0.5,
      transparent: opacity < 1,
      opacity,
      depthWrite: opacity >= 1,
    });
    this.shaft = new THREE.Mesh(shaftGeo, this.material);
    this.head = new THREE.Mesh(headGeo, this.material);
    this.group.add(this.shaft, this.head);
    this.label = label(this.group);
  }

  /** Points the arrow from the origin along v (shown only if `on`); hides it when v is (nearly) zero. */
  set(v: Vec3, radius: number, on = true): void {
    const len = vec3Length(v);
    if (!on || !(len > 1e-6)) {
      this.group.visible = false;
      return;
    }
    this.group.visible = true;
    _dir.set(v[0] / len, v[1] / len, v[2] / len);
    this.group.quaternion.setFromUnitVectors(_up, _dir);
    const headLen = Math.min(0.28, len * 0.45);
    const shaftLen = Math.max(len - headLen, 1e-4);
    this.shaft.scale.set(radius, shaftLen, radius);
    this.shaft.position.set(0, shaftLen / 2, 0);
    this.head.scale.set(radius * 2.6, headLen, radius * 2.6);
    this.head.position.set(0, len - headLen / 2, 0);
    this.label.position.set(0, len + 0.22, 0);
  }

  paint(color: string): void {
    this.material.color.set(color);
    setLabelColor(this.label, cssColor(color));
  }
}

/** Segments along an arc and around its tube. */
const ARC_SEGMENTS = 64;
const TUBE_SEGMENTS = 8;

/**
 * An arc with an arrowhead: a partial torus (three.js core: no line shader in the first scene's
 * chunk), turned so that it starts along `start` and winds by the right-hand rule about `axis`.
 * The whole arc is drawn; `reveal(t)` moves the arrowhead along it as the body turns (no
 * allocation); the tube is rebuilt only when the angle (to 0.1°) or the thickness changes, never
 * during an animation.
 */
export class Arc {
  readonly group = new THREE.Group();
  private readonly material: THREE.MeshStandardMaterial;
  private readonly tube: THREE.Mesh;
  private readonly head: THREE.Mesh;
  private keyAngle = NaN;
  private keyThickness = NaN;
  private radius = 1;
  private thickness = 0.02;

  constructor(color: string, headGeo: THREE.BufferGeometry) {
    this.material = new THREE.MeshStandardMaterial({ color, roughness: 0.5 });
    this.tube = new THREE.Mesh(new THREE.BufferGeometry(), this.material);
    this.head = new THREE.Mesh(headGeo, this.material);
    this.group.add(this.tube, this.head);
  }

  /** The arc of `radius` from `start` (unit) by angleRad about the unit `axis`, lifted along it. */
  set(axis: Vec3, start: Vec3, radius: number, angleRad: number, lift: number, thickness: number): void {
    const a = Math.round(angleRad * 573) / 573;
    if (a !== this.keyAngle || thickness !== this.keyThickness || radius !== this.radius) {
      this.keyAngle = a;
      this.keyThickness = thickness;
      this.radius = radius;
      this.thickness = thickness;
      this.tube.geometry.dispose();
      this.tube.geometry = new THREE.TorusGeometry(
        radius,
        thickness,
        TUBE_SEGMENTS,
        ARC_SEGMENTS,
        Math.max(a, 1e-3),
      );
    }
    // Frame: x along start, z along the axis, y = z × x; the torus winds from x towards y.
    _ex.set(start[0], start[1], start[2]);
    _ez.set(axis[0], axis[1], axis[2]);
    _ey.crossVectors(_ez, _ex);
    _m4.makeBasis(_ex, _ey, _ez);
    this.group.quaternion.setFromRotationMatrix(_m4);
    this.group.position.set(axis[0] * lift, axis[1] * lift, axis[2] * lift);
    this.reveal(1);
  }

  /** Puts the arrowhead at the share t of the arc (where the body's turn has reached). */
  reveal(t: number): void {
    const k = Math.max(1, Math.round(Math.min(1, Math.max(0, t)) * ARC_SEGMENTS));
    const phi = (this.keyAngle * k) / ARC_SEGMENTS;
    this.head.position.set(this.radius * Math.cos(phi), this.radius * Math.sin(phi), 0);
    this.head.rotation.set(0, 0, phi);
    this.head.scale.set(this.thickness * 3, this.thickness * 8, this.thickness * 3);
  }

  dispose(): void {
    this.tube.geometry.dispose();
    this.material.dispose();
  }
}

/** A thin rod between two points (the edges of the sum's parallelogram). */
export class Rod {
  readonly mesh: THREE.Mesh;
  private readonly material: THREE.MeshStandardMaterial;

  constructor(geo: THREE.BufferGeometry, color: string) {
    this.material = new THREE.MeshStandardMaterial({
      color,
      transparent: true,
      opacity: 0.55,
      depthWrite: false,
    });
    this.mesh = new THREE.Mesh(geo, this.material);
  }

  set(a: Vec3, b: Vec3, radius: number): void {
    _dir.set(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
    const len = _dir.length();
    this.mesh.visible = len > 1e-6;
    if (!this.mesh.visible) return;
    this.mesh.quaternion.setFromUnitVectors(_up, _dir.divideScalar(len));
    this.mesh.scale.set(radius, len, radius);
    this.mesh.position.set((a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2);
  }

  paint(color: string): void {
    this.material.color.set(color);
  }
}

/** A unit vector perpendicular to the unit vector n (for the start of an arc about n). */
export function perpendicular(n: Vec3, out: MutVec3): MutVec3 {
  const ax = Math.abs(n[0]);
  const ay = Math.abs(n[1]);
  const az = Math.abs(n[2]);
  _e[0] = ax <= ay && ax <= az ? 1 : 0;
  _e[1] = _e[0] === 0 && ay <= az ? 1 : 0;
  _e[2] = _e[0] === 0 && _e[1] === 0 ? 1 : 0;
  vec3Cross(n, _e, out);
  const l = vec3Length(out);
  out[0] /= l;
  out[1] /= l;
  out[2] /= l;
  return out;
}
