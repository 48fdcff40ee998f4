/**
 * The angle answer: `90`, `90°`, `90º`, `90 deg`, `pi/2 rad`, `π/2`, `1.5708 rad`. A bare number is
 * in the unit the statement asks for; a number with π in it is in radians (π/2 means a quarter
 * turn whatever the unit asked). Values are radians inside; the tolerance is in the asked unit, and
 * with `modulo` two angles that differ by whole turns are equal.
 */
import { normalizeInput, readNumber } from './expr';
import { defineAnswerKind, exprMessage, refuse, tolText } from './kind';
import { niceText, piText } from './nice';
import { PARSE, TOLERANCE, say } from './strings';
import { degTex, radTex } from './tex';
import type { AngleSpec } from './types';

export const ANGLE_TOLERANCE_DEG = 0.5;
export const ANGLE_TOLERANCE_RAD = 0.01;
const DEG = Math.PI / 180;
const TURN = 2 * Math.PI;

const DEG_WORDS = /(°|º|˚|(?<!\p{L})(deg|degs|degree|degrees|grado|grados))$/iu;
const RAD_WORDS = /(?<!\p{L})(rad|rads|radian|radians|radián|radianes)$/iu;

/** The tolerance in radians. */
export function angleTolRad(spec: AngleSpec): number {
  const tol = spec.tolerance ?? (spec.unit === 'deg' ? ANGLE_TOLERANCE_DEG : ANGLE_TOLERANCE_RAD);
  return spec.unit === 'deg' ? tol * DEG : tol;
}

/** a − b, reduced to (−π, π] when the spec allows whole turns. */
export function angleDiff(a: number, b: number, spec: AngleSpec): number {
  const d = a - b;
  if (!spec.modulo) return d;
  const r = d - TURN * Math.round(d / TURN);
  return r <= -Math.PI ? r + TURN : r;
}

export const ANGLE = defineAnswerKind<'angle'>({
  name: 'angle',
  parse(text, lang, spec) {
    let s = normalizeInput(typeof text === 'string' ? text : '');
    let unit: 'deg' | 'rad' | null = null;
    const deg = DEG_WORDS.exec(s);
    const rad = deg ? null : RAD_WORDS.exec(s);
    if (deg || rad) {
      unit = deg ? 'deg' : 'rad';
      s = s.slice(0, s.length - (deg ?? rad)![0].length).trim();
    } else {
      const word = /\p{L}{2,}$/u.exec(s);
      if (word && !/^(pi|π)$/i.test(word[0]))
        return refuse(say(PARSE['unit-word'], lang, { token: word[0].slice(0, 12) }));
    }
    const r = readNumber(s);
    if (!r.ok) return refuse(exprMessage(r.error, lang));
    if (!Number.isFinite(r.value)) return refuse(say(PARSE['not-finite'], lang));
    if (unit === null) unit = /π|pi/i.test(s) ? 'rad' : spec.unit;
    return { ok: true, value: unit === 'deg' ? r.value * DEG : r.value };
  },
  format(angleRad, spec) {
    return spec.unit === 'deg' ? `${niceText(angleRad / DEG)}°` : `${piText(angleRad)} rad`;
  },
  tex(angleRad, spec) {
    return spec.unit === 'deg' ? degTex(angleRad / DEG) : `${radTex(angleRad)}\\ \\mathrm{rad}`;
  },
  equal(a, b, spec) {
    return Math.abs(angleDiff(a, b, spec)) <= angleTolRad(spec) + 1e-12;
  },
  tolerance(spec, lang) {
    const tol = tolText(spec.tolerance ?? (spec.unit === 'deg' ? ANGLE_TOLERANCE_DEG : ANGLE_TOLERANCE_RAD));
    const mod = spec.modulo ? say(TOLERANCE.modulo, lang) : '';
    return say(TOLERANCE[spec.unit === 'deg' ? 'angle-deg' : 'angle-rad'], lang, { tol, mod });
  },
});
