/**
 * Leader lines (src/render/labels-leader.ts): a label left at its anchor or on a spot beside it has
 * none; a label moved further (two rows off, or outside a body) has one, from the point of its box
 * nearest the anchor to the anchor, a small gap at each end; the line's attributes are written only
 * when they change (the layer runs this every frame).
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { CANDIDATES } from '../../src/render/labels-place';
import {
  LEADER_GAP_PX,
  LEADER_MIN_PX,
  LEADER_ROW,
  LEADER_SIDE,
  leaderFor,
  writeLeader,
  type Leader,
} from '../../src/render/labels-leader';

const out = new Float64Array(4);

describe('leaderFor', () => {
  it('draws none for a label on its anchor, whatever its size (the layer skips the call there)', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -1e4, max: 1e4, noNaN: true }),
        fc.double({ min: -1e4, max: 1e4, noNaN: true }),
        fc.double({ min: 0, max: 2000, noNaN: true }),
        fc.double({ min: 0, max: 2000, noNaN: true }),
        (cx, cy, w, h) => {
          expect(CANDIDATES[0]).toEqual([0, 0]);
          expect(leaderFor(cx, cy, 0, 0, w, h, out)).toBe(false);
        },
      ),
    );
  });
  it('draws none at the anchor or on the spots beside it, for labels of usual sizes', () => {
    const beside = CANDIDATES.filter(([, ry]) => Math.abs(ry) <= 1.05);
    expect(beside.length).toBeGreaterThan(4);
    for (const w of [12, 30, 80, 160, 240])
      for (const h of [16, 20, 28, 34])
        for (const [rx, ry] of beside)
          expect(leaderFor(100, 100, rx * w, ry * h, w, h, out), `${w}x${h} ${rx},${ry}`).toBe(false);
  });

  it('draws one from the box to the anchor when the label sits two rows away, even a wide one', () => {
    expect(leaderFor(100, 100, 0, -2.1 * 16, 240, 16, out)).toBe(true);
    const w = 40;
    const h = 20;
    expect(leaderFor(100, 100, 0, -2.1 * h, w, h, out)).toBe(true);
    // The box's bottom edge is at 100 − 2.1·20 + 10 = 68; the line runs straight down to the anchor.
    expect(out[0]).toBeCloseTo(100);
    expect(out[1]).toBeCloseTo(68 + LEADER_GAP_PX);
    expect(out[2]).toBeCloseTo(100);
    expect(out[3]).toBeCloseTo(100 - LEADER_GAP_PX);
  });

  it('property: a leader starts on the box (within the gap) and ends at the anchor (within the gap)', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -400, max: 400, noNaN: true }),
        fc.double({ min: -400, max: 400, noNaN: true }),
        fc.double({ min: 4, max: 200, noNaN: true }),
        fc.double({ min: 8, max: 40, noNaN: true }),
        (dx, dy, w, h) => {
          const cx = 500;
          const cy = 400;
          const drawn = leaderFor(cx, cy, dx, dy, w, h, out);
          const bx = cx + dx;
          const by = cy + dy;
          const gapX = Math.max(0, Math.abs(cx - bx) - w / 2);
          const gapY = Math.max(0, Math.abs(cy - by) - h / 2);
          const d = Math.hypot(gapX, gapY);
          expect(drawn).toBe(d > LEADER_MIN_PX && (gapX > LEADER_SIDE * w || gapY > LEADER_ROW * h));
          if (!drawn) return;
          expect(Math.hypot(out[2] - cx, out[3] - cy)).toBeCloseTo(LEADER_GAP_PX, 6);
          // The start is LEADER_GAP_PX outside the box, on the side that faces the anchor.
          const sx = Math.max(0, Math.abs(out[0] - bx) - w / 2);
          const sy = Math.max(0, Math.abs(out[1] - by) - h / 2);
          expect(Math.hypot(sx, sy)).toBeLessThanOrEqual(LEADER_GAP_PX + 1e-9);
          expect(Math.hypot(out[2] - out[0], out[3] - out[1])).toBeCloseTo(d - 2 * LEADER_GAP_PX, 6);
        },
      ),
    );
  });
});

describe('writeLeader', () => {
  it('writes the line only when it changes (nothing on a frame where it stays)', () => {
    const writes: string[] = [];
    const line = {
      setAttribute: (k: string, v: string) => writes.push(`${k}=${v}`),
    } as unknown as SVGLineElement;
    const l: Leader = { line, shown: false, x1: NaN, y1: NaN, x2: NaN, y2: NaN };
    out.set([1, 2, 3, 4]);
    writeLeader(l, true, out);
    expect(writes).toEqual(['visibility=visible', 'x1=1', 'y1=2', 'x2=3', 'y2=4']);
    writes.length = 0;
    writeLeader(l, true, out);
    out[3] = 4.01; // below the 0.1 px the layer rounds to
    writeLeader(l, true, out);
    expect(writes).toEqual([]);
    out[2] = 5;
    writeLeader(l, true, out);
    writeLeader(l, false, out);
    writeLeader(l, false, out);
    expect(writes).toEqual(['x2=5', 'visibility=hidden']);
  });
});
