/**
 * The body the gimbal carries: a small aircraft from three.js primitives, with a clear nose and top.
 * Its nose points along +x, its wings along ±y (the +y wing tip in the accent colour), its tail fin
 * and canopy up along +z, so the rotation about x is the aircraft's roll (aerospace usage; the lecture calls it
 * yaw, docs/lecture-notes.md W6), about y its pitch and about z its yaw.
 *
 * On the projector's black the scene's light leaves the aircraft's shaded side dark grey, below 3:1
 * against the view: there each material also gives off a light of its own, of its theme shade, just
 * enough that even an unlit pixel reaches 3:1 (`setAircraftTheme`). In the other themes it gives off
 * none.
 */
import * as THREE from 'three';
import { COLORS, colorFor, MATERIAL_COLORS, type ThemeName } from '../../render/colors';
import { mergeChildrenByMaterial } from '../../render/merge';
import { tokenOfColor } from '../../render/theme-shades';

/**
 * The luminance (linear, relative) each aircraft material gives off on the projector: above 0.1, so
 * that a pixel lit by nothing else stands (0.11 + 0.05) / 0.05 = 3.2 : 1 against the black view.
 */
export const PROJECTOR_GLOW_LUMINANCE = 0.11;

/** Relative luminance of a (linear) three.js colour. */
export function linearLuminance(c: THREE.Color): number {
  return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
}

export interface AircraftOptions {
  color?: THREE.ColorRepresentation;
  accent?: THREE.ColorRepresentation;
  opacity?: number;
  /** Overall length along x. Default 1.5. */
  length?: number;
}

export function createAircraft(options: AircraftOptions = {}): THREE.Group {
  const L = options.length ?? 1.5;
  const opacity = options.opacity ?? 1;
  const transparent = opacity < 1;
  const common = { transparent, opacity, depthWrite: !transparent };
  // Marks the materials that give off a light of their own on the projector (setAircraftTheme).
  const glowing = (): { userData: { glows: true } } => ({ userData: { glows: true } });
  const hull = new THREE.MeshStandardMaterial({
    color: options.color ?? COLORS.body,
    roughness: 0.5,
    metalness: 0.15,
    ...common,
    ...glowing(),
  });
  const accent = new THREE.MeshStandardMaterial({
    color: options.accent ?? COLORS.bodyAccent,
    roughness: 0.4,
    ...common,
    ...glowing(),
  });
  const glass = new THREE.MeshStandardMaterial({
    color: MATERIAL_COLORS.glass,
    roughness: 0.15,
    metalness: 0.4,
    ...common,
    ...glowing(),
  });
  const group = new THREE.Group();
  group.name = 'aircraft';
  const r = 0.075 * L;

  // Fuselage along x (CylinderGeometry's axis is y: turn it onto x).
  const fuselage = new THREE.Mesh(new THREE.CylinderGeometry(r, r * 0.7, 0.62 * L, 24), hull);
  fuselage.rotation.z = -Math.PI / 2;
  fuselage.position.x = 0.02 * L;
  group.add(fuselage);
  // Nose cone at +x, in the accent colour.
  const nose = new THREE.Mesh(new THREE.ConeGeometry(r, 0.22 * L, 24), accent);
  nose.rotation.z = -Math.PI / 2;
  nose.position.x = 0.33 * L + 0.11 * L;
  group.add(nose);
  // Tail cone at −x.
  const tail = new THREE.Mesh(new THREE.ConeGeometry(r * 0.7, 0.16 * L, 24), hull);
  tail.rotation.z = Math.PI / 2;
  tail.position.x = -0.29 * L - 0.08 * L;
  group.add(tail);
  // Canopy on top (+z), near the nose.
  const canopy = new THREE.Mesh(new THREE.SphereGeometry(r * 0.8, 20, 12), glass);
  canopy.scale.set(1.8, 0.9, 0.8);
  canopy.position.set(0.17 * L, 0, r * 0.75);
  group.add(canopy);
  // Wings along ±y, swept slightly.
  const wing = new THREE.Mesh(new THREE.BoxGeometry(0.2 * L, 0.95 * L, 0.025 * L), hull);
  wing.position.set(0.0, 0, -0.01 * L);
  group.add(wing);
  // Wing tips in the accent colour on the +y (left) wing only: left and right are told apart.
  const tip = new THREE.Mesh(new THREE.BoxGeometry(0.2 * L, 0.06 * L, 0.03 * L), accent);
  tip.position.set(0, 0.475 * L, -0.01 * L);
  group.add(tip);
  // Tail plane and the fin, which points up (+z) in the accent colour: the top is clear.
  const stab = new THREE.Mesh(new THREE.BoxGeometry(0.1 * L, 0.36 * L, 0.02 * L), hull);
  stab.position.set(-0.3 * L, 0, 0);
  group.add(stab);
  const fin = new THREE.Mesh(new THREE.BoxGeometry(0.13 * L, 0.02 * L, 0.2 * L), accent);
  fin.position.set(-0.3 * L, 0, 0.1 * L + r * 0.5);
  group.add(fin);
  // Eight pieces in three materials: drawn as three meshes (src/render/merge.ts).
  return mergeChildrenByMaterial(group);
}

/**
 * Gives the aircraft's materials their own light for `theme`: on the projector, of the colour the
 * material shows there and of luminance PROJECTOR_GLOW_LUMINANCE (divided by the opacity, so that a
 * ghost reaches it after blending on black too); elsewhere none.
 */
export function setAircraftTheme(aircraft: THREE.Object3D, theme: ThemeName): void {
  aircraft.traverse((o) => {
    const m = (o as THREE.Mesh).material as THREE.MeshStandardMaterial | undefined;
    if (!m || !m.userData.glows) return;
    if (theme !== 'projector') {
      m.emissiveIntensity = 0;
      return;
    }
    const token = tokenOfColor(m.color);
    if (token) m.emissive.set(colorFor(token, theme));
    else m.emissive.copy(m.color);
    m.emissiveIntensity = PROJECTOR_GLOW_LUMINANCE / m.opacity / linearLuminance(m.emissive);
  });
}
