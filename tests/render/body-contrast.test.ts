/**
 * Bodies stand out from the view's background in every theme, on every face, as drawn: a body's
 * face with normal n is drawn between its glow (emissive) and its glow plus its colour times the
 * view's diffuse light E(n)/π (three.js's physically based shading takes a specular share from the
 * diffuse, never adds to it). So a face no light reaches is drawn at the glow, the brightest at most
 * at the sum. Every value in between keeps 3:1 against the background (WCAG, graphics), for a body
 * in any token's hue (the F, its accent and its mirror image, slerp's three bodies), in each of the
 * metalnesses bodies use, after theme-shades.ts has shaded it. The real pixels are checked in the
 * browser (tests/e2e/body-contrast.spec.ts).
 */
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { createChiralBody } from '../../src/render/chiral-body';
import { COLORS, luminance, THEME_VIEW, type ColorToken, type ThemeName } from '../../src/render/colors';
import { VIEW_LIGHTS } from '../../src/render/lights';
import {
  applyThemeShades,
  BODY_CONTRAST,
  BODY_FLOOR,
  BODY_TOKENS,
  bodyGlow,
  markBody,
} from '../../src/render/theme-shades';

const THEMES: ThemeName[] = ['light', 'dark', 'projector'];
const TOKENS = Object.keys(COLORS) as ColorToken[];
/** The metalness of the bodies' materials: the F's accent, the F, the aircraft's hull; and more. */
const METALNESS = [0, 0.05, 0.15, 0.3];

const lin = (c: THREE.Color): number => 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
const contrast = (a: number, b: number): number => (Math.max(a, b) + 0.05) / (Math.min(a, b) + 0.05);

/** 2,000 directions spread evenly over the sphere (a Fibonacci lattice). */
const DIRECTIONS: [number, number, number][] = Array.from({ length: 2000 }, (_, i) => {
  const z = 1 - (2 * i + 1) / 2000;
  const r = Math.sqrt(1 - z * z);
  const phi = i * Math.PI * (3 - Math.sqrt(5));
  return [r * Math.cos(phi), r * Math.sin(phi), z];
});

/** E(n)/π of the view's lights (lights.ts), from VIEW_LIGHTS: white and grey, so one number. */
function diffuseLight(n: readonly number[]): number {
  const { hemisphere, sun, fill } = VIEW_LIGHTS;
  const up = new THREE.Vector3(...hemisphere.up).normalize();
  const nv = new THREE.Vector3(n[0], n[1], n[2]);
  const sky = hemisphere.intensity * new THREE.Color(hemisphere.sky).r;
  const ground = hemisphere.intensity * new THREE.Color(hemisphere.ground).r;
  let e = ground + (sky - ground) * (0.5 * nv.dot(up) + 0.5);
  for (const l of [sun, fill]) {
    const dir = new THREE.Vector3(...l.position).normalize();
    e += l.intensity * new THREE.Color(l.color).r * Math.max(0, nv.dot(dir));
  }
  return e / Math.PI;
}
const LIGHT = DIRECTIONS.map(diffuseLight);
const LIGHT_MAX = Math.max(...LIGHT);

/** A body material of `token`'s colour, shaded for `theme` as the viewport shades it. */
function shadedBody(token: ColorToken, metalness: number, theme: ThemeName): THREE.MeshStandardMaterial {
  const m = markBody(new THREE.MeshStandardMaterial({ color: COLORS[token], metalness }));
  applyThemeShades(new THREE.Mesh(new THREE.BufferGeometry(), m), theme);
  return m;
}

describe('body contrast', () => {
  it('the lights never draw a matt face lighter than its own colour', () => {
    expect(LIGHT_MAX).toBeLessThan(0.95);
    expect(Math.min(...LIGHT)).toBeGreaterThan(0);
  });

  for (const theme of THEMES)
    it(`every face of a body in any token's hue keeps 3:1 against the ${theme} background`, () => {
      const bg = luminance(THEME_VIEW[theme].background);
      for (const token of TOKENS)
        for (const metalness of METALNESS) {
          const m = shadedBody(token, metalness, theme);
          const glow = lin(m.emissive);
          const diffuse = lin(m.color) * (1 - metalness);
          let worst = Infinity;
          for (const e of LIGHT) {
            // The face's darkest and brightest drawn luminance: both on one side of the background.
            const lo = glow;
            const hi = glow + diffuse * e;
            if ((lo - bg) * (hi - bg) <= 0) worst = 1;
            else worst = Math.min(worst, contrast(lo, bg), contrast(hi, bg));
          }
          expect(worst, `${token} metalness ${metalness}`).toBeGreaterThanOrEqual(3);
        }
    });

  it('on a dark theme a face no light reaches is drawn at BODY_CONTRAST; on the light theme no body glows', () => {
    expect(BODY_CONTRAST).toBeGreaterThanOrEqual(3);
    expect(BODY_FLOOR.light).toBe(0);
    for (const theme of ['dark', 'projector'] as const) {
      const bg = luminance(THEME_VIEW[theme].background);
      expect(contrast(BODY_FLOOR[theme], bg)).toBeCloseTo(BODY_CONTRAST, 9);
      for (const token of TOKENS) {
        const glow = bodyGlow(new THREE.Color(COLORS[token]), theme, new THREE.Color());
        expect(lin(glow), token).toBeCloseTo(BODY_FLOOR[theme], 12);
      }
    }
    for (const token of TOKENS) expect(shadedBody(token, 0.05, 'light').emissive.getHex(), token).toBe(0);
  });

  it('a glow follows the theme back and forth, and a see-through body (a ghost) does not glow', () => {
    const solid = markBody(new THREE.MeshStandardMaterial({ color: COLORS.body }));
    const ghost = markBody(
      new THREE.MeshStandardMaterial({ color: COLORS.body, transparent: true, opacity: 0.3 }),
    );
    const root = new THREE.Group();
    root.add(
      new THREE.Mesh(new THREE.BufferGeometry(), solid),
      new THREE.Mesh(new THREE.BufferGeometry(), ghost),
    );
    for (const theme of ['projector', 'light', 'dark', 'projector'] as const) {
      applyThemeShades(root, theme);
      expect(lin(solid.emissive), theme).toBeCloseTo(BODY_FLOOR[theme], 12);
      expect(ghost.emissive.getHex(), theme).toBe(0);
    }
    // Nothing left to do on the next frame.
    expect(applyThemeShades(root, 'projector')).toBe(0);
  });

  it('a material of a body token is a body without being marked; any other keeps its own emissive', () => {
    const tokens = BODY_TOKENS.map((t) => new THREE.MeshStandardMaterial({ color: COLORS[t] }));
    // A gimbal ring's highlight is its own (ring-gizmo.ts sets its emissive).
    const ring = new THREE.MeshStandardMaterial({ color: COLORS.i, emissive: COLORS.i });
    const root = new THREE.Group();
    for (const m of [...tokens, ring]) root.add(new THREE.Mesh(new THREE.BufferGeometry(), m));
    applyThemeShades(root, 'projector');
    for (const m of tokens) expect(lin(m.emissive)).toBeCloseTo(BODY_FLOOR.projector, 12);
    expect(ring.emissive.getHexString()).toBe(new THREE.Color(COLORS.i).getHexString());
  });

  it('the chiral F marks both its materials as a body, in any colour it is given', () => {
    const f = createChiralBody({ color: COLORS.slerp, accent: COLORS.slerp });
    applyThemeShades(f, 'projector');
    const materials = new Set<THREE.MeshStandardMaterial>();
    f.traverse((o) => {
      const m = (o as THREE.Mesh).material;
      if (m) materials.add(m as THREE.MeshStandardMaterial);
    });
    expect(materials.size).toBe(2);
    for (const m of materials) expect(lin(m.emissive)).toBeCloseTo(BODY_FLOOR.projector, 12);
  });
});
