/**
 * The stereographic picture's meshes (src/scenes/stereographic/view-picture.ts): the plane's drawing
 * after `move` is, segment for segment, the picture's samples taken through the rotation seen from
 * the pole, p(R_q p⁻¹(ζ)) (computed here with rotate and the projections, not with the Möbius map
 * the mesh uses), kept where two neighbours both lie in the drawn disc and are closer than its
 * radius; the sphere's drawing is the lifted picture (onto the sphere over c: p⁻¹(ζ − c) in the
 * sphere's frame), and each piece's ghost is one segment; after and before in two colours.
 */
import fc from 'fast-check';
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { inverseStereographicS2, mobiusOfQuat, rotate, stereographicS2, type Quat } from '../../src/math';
import { COLORS } from '../../src/render/colors';
import { samplePicture } from '../../src/scenes/stereographic/model-picture';
import { createPictureMesh } from '../../src/scenes/stereographic/view-picture';
import { unitQuat } from '../arbitraries';

const R = 2.4;

/** The segments a mesh of segments draws now, as [ax, ay, az, bx, by, bz]. */
function drawn(mesh: THREE.Mesh): number[][] {
  const g = mesh.geometry;
  const start = g.getAttribute('instanceStart');
  const end = g.getAttribute('instanceEnd');
  // Each segment is a quad (4 vertices, 6 indices) or a capped one (8, 18).
  const capped = g.getIndex()!.count / g.getAttribute('position').count !== 1.5;
  const per = capped ? 8 : 4;
  const perIndex = capped ? 18 : 6;
  const n = mesh.layers.mask === 0 ? 0 : g.drawRange.count / perIndex;
  const out: number[][] = [];
  for (let s = 0; s < n; s++) {
    const v = per * s;
    out.push([start.getX(v), start.getY(v), start.getZ(v), end.getX(v), end.getY(v), end.getZ(v)]);
  }
  return out;
}

/** What the plane should show for q: the rule, from the rotation itself. */
function expected(q: Quat, accent: boolean): number[][] {
  const out: number[][] = [];
  for (const piece of samplePicture().filter((p) => p.accent === accent)) {
    let prev: number[] | null = null;
    for (let i = 0; i < piece.count; i++) {
      const x = inverseStereographicS2([piece.zeta[2 * i], piece.zeta[2 * i + 1]]);
      const w = stereographicS2(rotate(q, x));
      if (w === null || w[0] * w[0] + w[1] * w[1] > R * R) {
        prev = null;
        continue;
      }
      const cur = [w[0], w[1], 0];
      if (prev && Math.hypot(cur[0] - prev[0], cur[1] - prev[1]) <= R) out.push([...prev, ...cur]);
      prev = cur;
    }
  }
  return out;
}

describe('the stereographic picture meshes', () => {
  const plane = new THREE.Group();
  const sphere = new THREE.Group();
  const pic = createPictureMesh(plane, sphere);
  pic.lift([0, 0]);
  // Added in order: per batch (the grid, then the F) the ghost's mesh and the plane's.
  const [gridGhost, gridPlane, fGhost, fPlane] = plane.children as THREE.Mesh[];
  const [gridSphere, fSphere] = sphere.children as THREE.Mesh[];

  it('draws the plane as the rotation seen from the pole, p(R_q p⁻¹(ζ)), inside the disc', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        pic.move(mobiusOfQuat(q), R);
        for (const [mesh, accent] of [
          [gridPlane, false],
          [fPlane, true],
        ] as const) {
          const want = expected(q, accent);
          const got = drawn(mesh);
          expect(got.length).toBe(want.length);
          for (let s = 0; s < want.length; s++)
            for (let k = 0; k < 6; k++) expect(got[s][k]).toBeCloseTo(want[s][k], 4);
        }
      }),
      { numRuns: 25 },
    );
  });

  it('draws the sphere as the lifted picture and each ghost as its piece, end to end', () => {
    const pieces = samplePicture();
    for (const [mesh, ghost, accent] of [
      [gridSphere, gridGhost, false],
      [fSphere, fGhost, true],
    ] as const) {
      const mine = pieces.filter((p) => p.accent === accent);
      const segs = drawn(mesh);
      expect(segs.length).toBe(mine.reduce((n, p) => n + p.count - 1, 0));
      let s = 0;
      for (const p of mine)
        for (let i = 0; i + 1 < p.count; i++, s++) {
          const a = inverseStereographicS2([p.zeta[2 * i], p.zeta[2 * i + 1]]);
          const b = inverseStereographicS2([p.zeta[2 * i + 2], p.zeta[2 * i + 3]]);
          [...a, ...b].forEach((v, k) => expect(segs[s][k]).toBeCloseTo(v, 5));
        }
      const ghosts = drawn(ghost);
      expect(ghosts.length).toBe(mine.length);
      mine.forEach((p, k) => {
        const last = p.count - 1;
        const want = [p.zeta[0], p.zeta[1], 0, p.zeta[2 * last], p.zeta[2 * last + 1], 0];
        want.forEach((v, j) => expect(ghosts[k][j]).toBeCloseTo(v, 5));
      });
    }
  });
});

describe('the stereographic picture: before and after', () => {
  it('draws the picture moved (plane and sphere) in q’s colour and its ghost in the body’s grey; the sphere’s grid faint', () => {
    const plane = new THREE.Group();
    const sphere = new THREE.Group();
    createPictureMesh(plane, sphere);
    const [gridGhost, gridPlane, fGhost, fPlane] = plane.children as THREE.Mesh[];
    const [gridSphere, fSphere] = sphere.children as THREE.Mesh[];
    const color = (m: THREE.Mesh) => `#${(m.material as THREE.MeshBasicMaterial).color.getHexString()}`;
    const opacity = (m: THREE.Mesh) => (m.material as THREE.MeshBasicMaterial).opacity;
    for (const m of [gridPlane, fPlane, gridSphere, fSphere]) expect(color(m)).toBe(COLORS.q.toLowerCase());
    for (const m of [gridGhost, fGhost]) expect(color(m)).toBe(COLORS.body.toLowerCase());
    expect(opacity(gridSphere)).toBeLessThan(0.5);
    expect(opacity(gridPlane)).toBeGreaterThan(0.9);
  });

  it('lifts onto the sphere over c: each lifted point is p⁻¹(ζ − c), in the sphere’s own frame', () => {
    const plane = new THREE.Group();
    const sphere = new THREE.Group();
    const pic = createPictureMesh(plane, sphere);
    const c: [number, number] = [0.5, -0.25];
    pic.lift(c);
    const [, fSphere] = sphere.children as THREE.Mesh[];
    const stem = samplePicture().find((p) => p.accent)!;
    const segs = drawn(fSphere);
    const a = inverseStereographicS2([stem.zeta[0] - c[0], stem.zeta[1] - c[1]]);
    a.forEach((v, k) => expect(segs[0][k]).toBeCloseTo(v, 5));
  });
});
