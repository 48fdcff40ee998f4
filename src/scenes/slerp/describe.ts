/** The spoken summary of the `slerp` scene (the aria-live region), from the snapshot's model. */
import { fill, fmt, fmtVec } from '../../kit/format';
import { showsEuler, showsNlerp, type SlerpSnapshot } from './model';
import { DESCRIBE } from './strings';

export function describe(snap: SlerpSnapshot): string {
  const { params, lang } = snap;
  const m = snap.model;
  const { arc } = m.path;
  const parts = [
    fill(DESCRIBE.main[lang], {
      t: fmt(params.t, 2, { trim: false }),
      q: fmtVec(m.sample.slerp, 3, { trim: false }),
      turn: fmt((2 * arc.theta * 180) / Math.PI, 0),
      speed: fmt(m.speeds.slerp, 2, { trim: false }),
    }),
  ];
  if (arc.flipped) parts.push(DESCRIBE.flipped[lang]);
  else if (!params.shortest && arc.dot < 0) parts.push(DESCRIBE.long[lang]);
  if (showsNlerp(params.compare)) parts.push(`NLERP ${fmt(m.speeds.nlerp, 2, { trim: false })}.`);
  if (showsEuler(params.compare)) parts.push(`Euler ${fmt(m.speeds.euler, 2, { trim: false })}.`);
  if (params.play) parts.push(DESCRIBE.playing[lang]);
  return parts.join(' ');
}
