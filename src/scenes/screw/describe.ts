/** The spoken summary of the `screw` scene (the aria-live region): the current step's claim in words, from the model. */
import { fill, fmt, fmtVec } from '../../kit/format';
import { rotationAngle } from '../../math';
import type { ScrewSnapshot } from './model';
import { BLEND_STEP } from './params';
import { DESCRIBE } from './strings';

const FIXED = { trim: false } as const;

function deg(rad: number): string {
  return fmt((rad * 180) / Math.PI, 1, FIXED);
}

/** The motion from A to B in words: a screw, a translation or the identity. */
function screwSentence(snap: ScrewSnapshot): string {
  const { lang } = snap;
  const sc = snap.model.path.screw;
  if (sc.angleRad > 0)
    return fill(DESCRIBE.screw[lang], {
      angle: deg(sc.angleRad),
      p: fmtVec(sc.axisPoint, 2, FIXED),
      u: fmtVec(sc.axisDirection, 2, FIXED),
      h: fmt(sc.slide, 2, FIXED),
      pitch: fmt(sc.pitch, 2, FIXED),
    });
  if (sc.slide !== 0)
    return fill(DESCRIBE.translation[lang], {
      h: fmt(sc.slide, 2, FIXED),
      u: fmtVec(sc.axisDirection, 2, FIXED),
    });
  return DESCRIBE.identity[lang];
}

function stepSentence(snap: ScrewSnapshot): string {
  const { lang, step, params } = snap;
  const m = snap.model;
  const p = m.path;
  switch (step) {
    case 1:
      return fill(DESCRIBE.pose[lang], {
        angle: deg(rotationAngle(p.qa)),
        t: fmtVec(p.ta, 2, FIXED),
        sigma: fmtVec(p.sigmaA, 3, FIXED),
      });
    case 2: {
      const c = m.poses.compose;
      return fill(DESCRIBE.compose[lang], {
        ba: fmtVec(c.baPose.translation, 2, FIXED),
        ab: fmtVec(c.abPose.translation, 2, FIXED),
        gap: fmt(c.gap, 2, FIXED),
      });
    }
    case 3:
      return screwSentence(snap);
    case 5:
      return fill(DESCRIBE.sign[lang], {
        dot: fmt(p.dot, 3, FIXED),
        short: deg(p.screw.angleRad),
        long: deg(p.longAngleRad),
      });
    case BLEND_STEP:
      return fill(DESCRIBE.blend[lang], {
        twist: fmt(params.twist, 0),
        lbs: fmt(100 * m.blend.lbs.jointArea, 1, FIXED),
        dqs: fmt(100 * m.blend.dqs.jointArea, 1, FIXED),
      });
    default:
      return fill(DESCRIBE.sclerp[lang], {
        t: fmt(params.t, 2, FIXED),
        r: fmt(m.helix.distance, 2, FIXED),
        speed: fmt(m.speeds.sclerp, 2, FIXED),
        lerp: fmt(m.speeds.lerp, 2, FIXED),
      });
  }
}

export function describe(snap: ScrewSnapshot): string {
  const s = stepSentence(snap);
  return snap.params.play ? `${s} ${DESCRIBE.playing[snap.lang]}` : s;
}
