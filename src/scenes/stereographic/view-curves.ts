/**
 * A curve that may leave the picture: the image of a line or circle under a Möbius map, or a fibre
 * through −1, goes off to infinity and comes back from the other side. `createBrokenCurve` draws
 * the parts of a sampled curve that lie within a bound, as up to `MAX_PIECES` polylines (a circle
 * meets the bounding circle at most twice, so an arc has at most two parts inside it, three with the
 * seam of a closed curve). Points are written in place: no allocation per update.
 */
import * as THREE from 'three';
import { createPolyline, type Polyline } from '../../render/polyline';

const MAX_PIECES = 3;

export interface BrokenCurve {
  readonly group: THREE.Group;
  /**
   * Sets the curve from `count` points (flat x, y, z in `xyz`) and which of them are drawable
   * (`ok[i]` 1). A piece also breaks where two drawable neighbours are farther apart than `jump`
   * (the curve went through infinity between two samples).
   */
  set(xyz: Float64Array, ok: Uint8Array, count: number, jump: number): void;
  setWidth(px: number): void;
  setColor(color: THREE.ColorRepresentation): void;
  dispose(): void;
}

export function createBrokenCurve(opts: {
  maxPoints: number;
  color: THREE.ColorRepresentation;
  widthPx: number;
  dashed?: boolean;
  opacity?: number;
}): BrokenCurve {
  const group = new THREE.Group();
  const pieces: Polyline[] = [];
  const buffers: Float32Array[] = [];
  for (let k = 0; k < MAX_PIECES; k++) {
    const line = createPolyline({
      color: opts.color,
      maxPoints: opts.maxPoints,
      widthPx: opts.widthPx,
      dashed: opts.dashed,
      dashSize: 0.06,
      opacity: opts.opacity,
    });
    pieces.push(line);
    buffers.push(new Float32Array(3 * opts.maxPoints));
    group.add(line.object);
  }
  return {
    group,
    set(xyz, ok, count, jump) {
      const j2 = jump * jump;
      let piece = 0;
      let n = 0;
      const flush = (): void => {
        if (piece < MAX_PIECES) {
          pieces[piece].setPoints(buffers[piece], n >= 2 ? n : 0);
          if (n >= 2) piece++;
        }
        n = 0;
      };
      for (let i = 0; i < count && piece < MAX_PIECES; i++) {
        if (!ok[i]) {
          if (n > 0) flush();
          continue;
        }
        if (n > 0) {
          const b = buffers[piece];
          const dx = xyz[3 * i] - b[3 * n - 3];
          const dy = xyz[3 * i + 1] - b[3 * n - 2];
          const dz = xyz[3 * i + 2] - b[3 * n - 1];
          if (dx * dx + dy * dy + dz * dz > j2) flush();
        }
        if (piece >= MAX_PIECES) break;
        const b = buffers[piece];
        b[3 * n] = xyz[3 * i];
        b[3 * n + 1] = xyz[3 * i + 1];
        b[3 * n + 2] = xyz[3 * i + 2];
        n++;
      }
      if (n > 0) flush();
      for (let k = piece; k < MAX_PIECES; k++) pieces[k].setPoints(buffers[k], 0);
    },
    setWidth(px) {
      for (const p of pieces) p.setWidth(px);
    },
    setColor(color) {
      for (const p of pieces) p.setColor(color);
    },
    dispose() {
      for (const p of pieces) p.dispose();
      group.removeFromParent();
    },
  };
}
