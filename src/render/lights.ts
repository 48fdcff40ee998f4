/**
 * The lights of every view, as data: a hemisphere light (white sky above +y, a dark grey ground)
 * and two white directional lights, a sun from above and a weaker fill from the other side. The
 * viewport adds them to its scene (`addViewLights`).
 *
 * What they give a matt face with normal n: three.js's physically based lights draw a Lambertian
 * surface of linear colour c at most at c·E(n)/π, with E(n) = I_h·mix(ground, sky, (n·up + 1)/2) +
 * Σ I·max(0, n·l) over the directional lights l (less where the specular layer takes its share).
 * E(n)/π stays below 0.95 for every n: a lit face is never drawn lighter than its own colour
 * (tests/render/body-contrast.test.ts).
 */
import * as THREE from 'three';
import { LIGHT_COLORS } from './colors';

export const VIEW_LIGHTS = {
  hemisphere: { sky: LIGHT_COLORS.sky, ground: LIGHT_COLORS.ground, intensity: 1.6, up: [0, 1, 0] },
  sun: { color: LIGHT_COLORS.sun, intensity: 2.2, position: [3, -2, 6] },
  fill: { color: LIGHT_COLORS.fill, intensity: 0.6, position: [-4, 3, -2] },
} as const;

/** Adds the view's lights (VIEW_LIGHTS) to `scene`. */
export function addViewLights(scene: THREE.Scene): void {
  const { hemisphere, sun, fill } = VIEW_LIGHTS;
  const sky = new THREE.HemisphereLight(hemisphere.sky, hemisphere.ground, hemisphere.intensity);
  sky.position.set(hemisphere.up[0], hemisphere.up[1], hemisphere.up[2]);
  scene.add(sky);
  for (const light of [sun, fill]) {
    const l = new THREE.DirectionalLight(light.color, light.intensity);
    l.position.set(light.position[0], light.position[1], light.position[2]);
    scene.add(l);
  }
}
