/**
 * The tokens' theme shades reach three.js (src/render/theme-shades.ts): a material built from a
 * token's value is given that token's line shade in the viewport's theme, back and forth between
 * themes, also after a scene repaints it with another token; colours that are no token's are left
 * alone; every shade of every token leads back to its own token (no two tokens' shades collide).
 */
import * as THREE from 'three';
import { LineMaterial } from 'three/examples/jsm/lines/LineMaterial.js';
import { describe, expect, it } from 'vitest';
import { COLORS, colorFor, MATERIAL_COLORS, type ColorToken, type ThemeName } from '../../src/render/colors';
import { applyThemeShades, tokenOfColor } from '../../src/render/theme-shades';

const THEMES: ThemeName[] = ['light', 'dark', 'projector'];
const TOKENS = Object.keys(COLORS) as ColorToken[];
const hex = (c: THREE.Color): string => `#${c.getHexString()}`;

describe('applyThemeShades', () => {
  it('every shade of every token leads back to that token', () => {
    for (const t of TOKENS) {
      expect(tokenOfColor(new THREE.Color(COLORS[t])), t).toBe(t);
      for (const theme of THEMES)
        expect(tokenOfColor(new THREE.Color(colorFor(t, theme, 'line'))), `${t} ${theme}`).toBe(t);
    }
    expect(tokenOfColor(new THREE.Color(MATERIAL_COLORS.metal))).toBeUndefined();
  });

  it('gives token-coloured materials their theme shade, and leaves other colours alone', () => {
    const root = new THREE.Group();
    const axisLine = new LineMaterial({ color: new THREE.Color(COLORS.axis).getHex(), linewidth: 2 });
    const nlerp = new THREE.MeshStandardMaterial({ color: COLORS.nlerp });
    const metal = new THREE.MeshStandardMaterial({ color: MATERIAL_COLORS.metal });
    const multi = [
      new THREE.MeshBasicMaterial({ color: COLORS.plane4 }),
      new THREE.MeshBasicMaterial({ color: COLORS.i }),
    ];
    root.add(new THREE.Mesh(new THREE.BufferGeometry(), nlerp));
    root.add(new THREE.Mesh(new THREE.BufferGeometry(), metal));
    root.add(new THREE.Mesh(new THREE.BufferGeometry(), multi));
    root.add(new THREE.Mesh(new THREE.BufferGeometry(), axisLine));
    root.add(new THREE.Group());

    for (const theme of ['projector', 'light', 'dark', 'projector'] as const) {
      applyThemeShades(root, theme);
      expect(hex(axisLine.color), theme).toBe(colorFor('axis', theme));
      expect(hex(nlerp.color), theme).toBe(colorFor('nlerp', theme));
      expect(hex(multi[0].color), theme).toBe(colorFor('plane4', theme));
      expect(hex(multi[1].color), theme).toBe(colorFor('i', theme));
      expect(hex(metal.color), theme).toBe(MATERIAL_COLORS.metal);
    }
    // On the projector the rotation axis' ink is light, on the light theme dark.
    expect(hex(axisLine.color)).toBe(colorFor('axis', 'projector'));
    expect(new THREE.Color(colorFor('axis', 'projector')).getHSL({ h: 0, s: 0, l: 0 }).l).toBeGreaterThan(
      0.8,
    );
    // Nothing to do on the next frame; a scene's repaint with another token is shaded on the next.
    expect(applyThemeShades(root, 'projector')).toBe(0);
    nlerp.color.set(COLORS.axis);
    expect(applyThemeShades(root, 'projector')).toBe(1);
    expect(hex(nlerp.color)).toBe(colorFor('axis', 'projector'));
    applyThemeShades(root, 'light');
    expect(hex(nlerp.color)).toBe(colorFor('axis', 'light'));
  });
});
