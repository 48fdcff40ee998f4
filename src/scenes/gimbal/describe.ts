/**
 * The gimbal scene's screen-reader sentence (the shell says it after each change): the order, the
 * three angles and what they turn about, and the lock or the distance to it.
 */
import { fill, fmt } from '../../app/format';
import { tr, type Snapshot } from '../../app/types';
import { ANGLE_SYMBOLS, AXIS_NAMES, DEG, lockExpression, type GimbalModel } from './model';
import type { Params } from './params';
import { AXES_KIND, DESCRIBE as S } from './strings';

export function describe(snap: Snapshot<Params, GimbalModel>): string {
  const m = snap.model;
  const lang = snap.lang;
  const angles = [0, 1, 2]
    .map((k) =>
      fill(tr(S.angle, lang), {
        sym: ANGLE_SYMBOLS[k],
        deg: fmt(m.anglesDeg[k], 1),
        axis: AXIS_NAMES[m.seq.axes[k]],
      }),
    )
    .join(', ');
  const kind = tr(m.seq.intrinsic ? AXES_KIND.moving : AXES_KIND.fixed, lang);
  const head = fill(tr(S.head, lang), { order: m.order, kind, angles });
  if (m.gimbalLock)
    return fill(tr(S.lock, lang), {
      head,
      expr: lockExpression(m, m.lock),
      value: fmt(m.lock.combinationRad / DEG, 1),
    });
  const near = m.nearLock ? fill(tr(S.near, lang), { dist: fmt(m.lockDistanceDeg, 1) }) : '';
  return fill(tr(S.free, lang), { head, det: fmt(m.determinant, 3), near });
}
