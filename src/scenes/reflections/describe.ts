/**
 * The scene's state in words: the classification's parameters for the panel's readout, its notes
 * (orientation, conditioning, an axis outside the view), and `describe` for the aria-live region.
 * Pure; numbers come from the model, written by src/kit/format.ts.
 */
import { fill, fmt, trimZeros } from '../../kit/format';
import { pow10Label } from '../../kit/plot';
import { tr, type Lang, type Snapshot } from '../../kit/types';
import { VIEW_RADIUS, type Composite, type Model } from './model';
import type { Params } from './params';
import { DESCRIBE as S, DESCRIBE_TYPES } from './strings';

const FIXED = { trim: false } as const;

/**
 * A number as plain text, as a student writes it: `digits` decimals, or scientific notation with a
 * raised exponent (1.2·10⁷) where that would need more than six figures, and for numbers below
 * `opts.below` (2.50·10⁻⁴; by default none: rounding noise such as 10⁻¹⁷ reads 0).
 */
export function plainNum(x: number, digits: number, opts: { trim?: boolean; below?: number } = {}): string {
  const a = Math.abs(x);
  const small = a < (opts.below ?? 0);
  if (x === 0 || !Number.isFinite(x) || (!small && a < 1e6 - 0.5)) return fmt(x, digits, opts);
  const [m, e] = x.toExponential(Math.max(1, digits - 1)).split('e');
  const mantissa = opts.trim === false ? m : trimZeros(m);
  return `${mantissa.replace('-', '−')}·${pow10Label(Number(e))}`;
}

function vec(v: readonly number[] | null | undefined): string {
  if (!v) return '—';
  return `(${v.map((x) => plainNum(x, 2, FIXED)).join(', ')})`;
}

/** The isometry type in words ("a screw motion"). */
export function typeName(type: string, lang: Lang): string {
  return tr(DESCRIBE_TYPES[type] ?? { en: type, es: type }, lang);
}

/** An angle in degrees with one decimal; a tiny one with two significant digits (never "0.0°"). */
function deg(rad: number): string {
  const d = (rad * 180) / Math.PI;
  if (Math.abs(d) < 0.1 && d !== 0) return `${fmt(d, Math.ceil(-Math.log10(Math.abs(d))) + 1)}°`;
  return `${fmt(d, 1, FIXED)}°`;
}

/** The classification's parameters in words, e.g. "90.0° about the axis through (0.00, 0.00, 0.00) along …". */
export function detailOf(c: Composite, lang: Lang): string {
  const i = c.info;
  const slots = {
    angle: deg(i.angleRad ?? 0),
    p: vec(i.axisPoint),
    u: vec(i.axisDirection),
    n: vec(i.plane?.normal),
    d: fmt(i.plane?.offset ?? 0, 2, FIXED),
    v: vec(i.translation),
    len: plainNum(i.slide ?? 0, 2, FIXED),
    h: plainNum(i.slide ?? 0, 2, FIXED),
  };
  const key = (
    {
      identity: 'identity',
      reflection: 'reflection',
      translation: 'translation',
      rotation: 'rotation',
      screw: 'screw',
      'glide-reflection': 'glide',
      rotoreflection: 'rotoreflection',
    } as const
  )[i.type];
  return fill(tr(S[key], lang), slots);
}

/** The readout's notes: orientation, an ill-conditioned axis, an axis outside the view. */
export function notesOf(c: Composite, lang: Lang): string[] {
  const out: string[] = [];
  if (c.determinant === -1) out.push(tr(S.noteReversing, lang));
  if (c.illConditioned) {
    out.push(
      fill(tr(S.noteIll, lang), {
        angle: deg(c.info.angleRad ?? 0),
        dist: plainNum(c.axisDistance ?? 0, 0),
      }),
    );
  }
  if (c.axisDistance !== null && c.axisDistance > VIEW_RADIUS) {
    out.push(fill(tr(S.noteFar, lang), { dist: plainNum(c.axisDistance, 0) }));
  }
  return out;
}

/** "The composite is a rotation." */
export function kindOf(c: Composite, lang: Lang): string {
  return fill(tr(S.compositeIs, lang), { type: typeName(c.info.type, lang) });
}

export function describe(snap: Snapshot<Params, Model>): string {
  return describeModel(snap.model, snap.lang);
}

/** The sentence for a model (the scene's canvas label also uses it for a drag's frames). */
export function describeModel(c: Composite, lang: Lang): string {
  const type = typeName(c.info.type, lang);
  const head =
    c.count === 1
      ? fill(tr(S.headOne, lang), { type })
      : fill(tr(S.headMany, lang), { count: c.count, type });
  return `${head} ${detailOf(c, lang)}`;
}
