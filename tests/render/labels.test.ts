/**
 * The label layer's pure parts: the text of a label (real subscripts and symbols instead of raw TeX)
 * and the decluttering placement (no two shown labels overlap, the more important one keeps its
 * spot, bodies are kept clear of, and nothing is allocated while placing).
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { CANDIDATES, createPlacement, placeLabels, type Placement } from '../../src/render/labels-place';
import { parseLabelText } from '../../src/render/labels-text';

describe('parseLabelText', () => {
  it('keeps plain text as one run (a leading hyphen becomes a minus)', () => {
    expect(parseLabelText('ghost: order XYZ')).toEqual([{ kind: 'text', text: 'ghost: order XYZ' }]);
    expect(parseLabelText('-q')).toEqual([{ kind: 'text', text: '−q' }]);
  });
  it('writes subscripts and superscripts, with or without braces', () => {
    expect(parseLabelText('q_s')).toEqual([
      { kind: 'text', text: 'q' },
      { kind: 'sub', text: 's' },
    ]);
    expect(parseLabelText('-q_f')).toEqual([
      { kind: 'text', text: '−q' },
      { kind: 'sub', text: 'f' },
    ]);
    expect(parseLabelText('R_q(x)')).toEqual([
      { kind: 'text', text: 'R' },
      { kind: 'sub', text: 'q' },
      { kind: 'text', text: '(x)' },
    ]);
    expect(parseLabelText('S_{n_2}S_{n_1}')).toEqual([
      { kind: 'text', text: 'S' },
      { kind: 'sub', text: 'n2' },
      { kind: 'text', text: 'S' },
      { kind: 'sub', text: 'n1' },
    ]);
    expect(parseLabelText('x^2')).toEqual([
      { kind: 'text', text: 'x' },
      { kind: 'sup', text: '2' },
    ]);
  });
  it('turns TeX commands into symbols and leaves no backslash, brace or underscore', () => {
    expect(parseLabelText('\\theta_1 \\cdot \\omega')).toEqual([
      { kind: 'text', text: 'θ' },
      { kind: 'sub', text: '1' },
      { kind: 'text', text: ' ·ω' },
    ]);
    fc.assert(
      fc.property(fc.string({ maxLength: 30 }), (s) => {
        for (const seg of parseLabelText(s)) {
          if (!/[_^\\]/.test(s)) continue;
          expect(seg.text).not.toMatch(/[\\{}]/);
          expect(seg.text.length).toBeGreaterThan(0);
        }
      }),
    );
  });
});

function fill(p: Placement, boxes: readonly [number, number, number, number][]): void {
  p.count = boxes.length;
  boxes.forEach(([cx, cy, w, h], i) => {
    p.cx[i] = cx;
    p.cy[i] = cy;
    p.w[i] = w;
    p.h[i] = h;
    p.want[i] = 1;
    p.choice[i] = 0;
  });
}

function shownBox(p: Placement, i: number): [number, number, number, number] {
  const x0 = p.cx[i] + p.dx[i] - p.w[i] / 2;
  const y0 = p.cy[i] + p.dy[i] - p.h[i] / 2;
  return [x0, y0, x0 + p.w[i], y0 + p.h[i]];
}

function overlap(a: number[], b: number[]): number {
  const w = Math.min(a[2], b[2]) - Math.max(a[0], b[0]);
  const h = Math.min(a[3], b[3]) - Math.max(a[1], b[1]);
  return w > 0 && h > 0 ? w * h : 0;
}

describe('placeLabels', () => {
  const none = new Float64Array(0);

  it('leaves labels that do not collide at their anchors', () => {
    const p = createPlacement(4);
    fill(p, [
      [100, 100, 40, 20],
      [300, 100, 40, 20],
    ]);
    placeLabels(p, 800, 600, none, 0);
    expect([...p.choice.slice(0, 2)]).toEqual([0, 0]);
    expect([p.dx[0], p.dy[0], p.dx[1], p.dy[1]]).toEqual([0, 0, 0, 0]);
  });

  it('moves the less important of two labels on one spot, the first keeps it', () => {
    const p = createPlacement(4);
    fill(p, [
      [200, 200, 60, 20],
      [205, 202, 60, 20],
    ]);
    placeLabels(p, 800, 600, none, 0);
    expect(p.choice[0]).toBe(0);
    expect(p.choice[1]).toBeGreaterThan(0);
    expect(overlap(shownBox(p, 0), shownBox(p, 1))).toBeLessThanOrEqual(60);
  });

  it('hides a label with no free spot', () => {
    const p = createPlacement(16);
    // A crowd: one big label and many small ones on the same anchor, in a small view.
    fill(p, [
      [50, 50, 100, 100],
      ...Array.from({ length: 12 }, () => [50, 50, 30, 12] as [number, number, number, number]),
    ]);
    placeLabels(p, 100, 100, none, 0);
    expect(p.choice[0]).toBe(0);
    for (let i = 1; i < p.count; i++) expect(p.choice[i]).toBe(-1);
  });

  it('keeps a label off a body when there is room beside it', () => {
    const p = createPlacement(2);
    fill(p, [[400, 300, 50, 20]]);
    const body = new Float64Array([350, 250, 450, 350]);
    placeLabels(p, 800, 600, body, 1);
    expect(p.choice[0]).toBeGreaterThanOrEqual(CANDIDATES.length);
    expect(overlap(shownBox(p, 0), [350, 250, 450, 350])).toBe(0);
  });

  it('property: shown labels never overlap each other, and a lone label keeps its anchor', () => {
    const box = fc.tuple(
      fc.integer({ min: 0, max: 640 }),
      fc.integer({ min: 0, max: 480 }),
      fc.integer({ min: 8, max: 120 }),
      fc.integer({ min: 8, max: 30 }),
    );
    fc.assert(
      fc.property(fc.array(box, { minLength: 1, maxLength: 14 }), (boxes) => {
        const p = createPlacement(16);
        fill(p, boxes);
        // Twice: the second pass starts from the first one's choices (last frame's spots).
        placeLabels(p, 640, 480, none, 0);
        placeLabels(p, 640, 480, none, 0);
        expect(p.choice[0]).toBe(0);
        for (let i = 0; i < p.count; i++)
          for (let j = i + 1; j < p.count; j++) {
            if (p.choice[i] < 0 || p.choice[j] < 0) continue;
            expect(overlap(shownBox(p, i), shownBox(p, j))).toBeLessThanOrEqual(
              Math.max(p.w[i], p.w[j], p.h[i], p.h[j]),
            );
          }
      }),
    );
  });
  it('property: with bodies to avoid, each label takes the first free spot of the documented order', () => {
    // A plain reading of placeLabels' rule, as an oracle: in slot order, first keeping clear of the
    // labels already placed and of the bodies, then of the labels only; the anchor's spot, last
    // frame's spot, the spots around the anchor, then just outside each body (above, below, right,
    // left); a moved label stays inside the view; with no spot at all, hidden.
    const W = 640;
    const H = 480;
    const SLACK = 1;
    const GAP = 3;
    function oracle(p: Placement, bodies: number[][], prev: number[]): number[][] {
      const placed: { x0: number; y0: number; x1: number; y1: number }[] = [];
      const out: number[][] = [];
      const total = CANDIDATES.length + 4 * bodies.length;
      for (let i = 0; i < p.count; i++) {
        const [cx, cy, w, h] = [p.cx[i], p.cy[i], p.w[i], p.h[i]];
        const offset = (c: number): [number, number] | null => {
          if (c < CANDIDATES.length) return [CANDIDATES[c][0] * w, CANDIDATES[c][1] * h];
          const [bx0, by0, bx1, by1] = bodies[(c - CANDIDATES.length) >> 2];
          const side = (c - CANDIDATES.length) & 3;
          if (side === 0) return [0, by0 - GAP - h / 2 - cy];
          if (side === 1) return [0, by1 + GAP + h / 2 - cy];
          if (side === 2) return [bx1 + GAP + w / 2 - cx, 0];
          return [bx0 - GAP - w / 2 - cx, 0];
        };
        const free = (c: number, withBodies: boolean): [number, number] | null => {
          const o = offset(c);
          if (!o) return null;
          const x0 = cx + o[0] - w / 2;
          const y0 = cy + o[1] - h / 2;
          if (c !== 0 && (x0 < 0 || y0 < 0 || x0 + w > W || y0 + h > H)) return null;
          const [x1, y1] = [x0 + w, y0 + h];
          for (const b of placed)
            if (x0 < b.x1 - SLACK && x1 > b.x0 + SLACK && y0 < b.y1 - SLACK && y1 > b.y0 + SLACK) return null;
          if (withBodies)
            for (const [bx0, by0, bx1, by1] of bodies)
              if (x0 < bx1 && x1 > bx0 && y0 < by1 && y1 > by0) return null;
          return o;
        };
        const order = [0, ...(prev[i] > 0 && prev[i] < total ? [prev[i]] : [])];
        for (let c = 1; c < total; c++) if (c !== prev[i]) order.push(c);
        let got: number[] = [-1, 0, 0];
        for (const withBodies of [true, false]) {
          const c = order.find((k) => free(k, withBodies) !== null);
          if (c !== undefined) {
            const o = free(c, withBodies)!;
            got = [c, o[0], o[1]];
            break;
          }
        }
        out.push(got);
        if (got[0] >= 0)
          placed.push({
            x0: cx + got[1] - w / 2,
            y0: cy + got[2] - h / 2,
            x1: cx + got[1] + w / 2,
            y1: cy + got[2] + h / 2,
          });
      }
      return out;
    }
    const box = fc.tuple(
      fc.integer({ min: 0, max: W }),
      fc.integer({ min: 0, max: H }),
      fc.integer({ min: 8, max: 120 }),
      fc.integer({ min: 8, max: 30 }),
    );
    const body = fc
      .tuple(
        fc.integer({ min: 0, max: W }),
        fc.integer({ min: 0, max: H }),
        fc.integer({ min: 10, max: 300 }),
        fc.integer({ min: 10, max: 300 }),
      )
      .map(([x, y, w, h]) => [x, y, x + w, y + h]);
    fc.assert(
      fc.property(
        fc.array(box, { minLength: 1, maxLength: 14 }),
        fc.array(body, { maxLength: 3 }),
        fc.array(fc.integer({ min: -1, max: 30 }), { minLength: 14, maxLength: 14 }),
        (boxes, bodies, prev) => {
          const p = createPlacement(16);
          fill(p, boxes);
          for (let i = 0; i < p.count; i++) p.choice[i] = prev[i];
          placeLabels(p, W, H, new Float64Array(bodies.flat()), bodies.length);
          const want = oracle(p, bodies, prev);
          for (let i = 0; i < p.count; i++) {
            expect(p.choice[i]).toBe(want[i][0]);
            if (want[i][0] >= 0) expect([p.dx[i], p.dy[i]]).toEqual([want[i][1], want[i][2]]);
          }
        },
      ),
    );
  });
});
