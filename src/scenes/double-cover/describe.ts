/**
 * What the state says in words: the aria-live sentence (`describe`) and the panel's plain readouts
 * (`readoutRows`), both from the model, numbers through src/kit/format.
 */
import { fill, fmt, fmtVec } from '../../kit/format';
import { pow10Label } from '../../kit/plot';
import type { Lang } from '../../kit/types';
import { atInfinity, type DoubleCoverModel, type DoubleCoverSnapshot } from './model';
import { ptext, DESCRIBE, type PanelKey } from './strings';

/** One or two sentences for the aria-live region. */
export function describe(snap: DoubleCoverSnapshot): string {
  const m = snap.model;
  const lang = snap.lang;
  const angle = fmt(m.angleDeg);
  const parts = [fill(DESCRIBE.rotation[lang], { angle, u: fmtVec(m.u) })];
  parts.push(fill(DESCRIBE.both[lang], { q: fmtVec(m.q), mq: fmtVec(m.minusQ) }));
  const inf = atInfinity(m);
  if (inf === 'q') parts.push(DESCRIBE.qInf[lang]);
  else if (inf === '-q') parts.push(DESCRIBE.mqInf[lang]);
  else
    parts.push(
      fill(DESCRIBE.points[lang], {
        p: fmtVec(m.p ?? [0, 0, 0]),
        pm: fmtVec(m.pMinus ?? [0, 0, 0]),
        prod: fmt(m.normProduct ?? 0),
      }),
    );
  if (m.angleDeg === 720) parts.push(fill(DESCRIBE.beltFree[lang], { pct: Math.round(100 * m.untwist) }));
  else if (m.angleDeg > 0) parts.push(fill(DESCRIBE.beltStuck[lang], { angle }));
  return parts.join(' ');
}

/** The rows of the panel's table, by key: the two points over the rotation and the belt. */
export type ReadoutKey = 'rowQ' | 'rowMinusQ' | 'rowP' | 'rowPMinus' | 'rowProduct' | 'rowBelt';
export const READOUT_KEYS: readonly ReadoutKey[] = [
  'rowQ',
  'rowMinusQ',
  'rowP',
  'rowPMinus',
  'rowProduct',
  'rowBelt',
];

/** The value shown in a row of the panel's table (plain text). */
export function readout(key: ReadoutKey, m: DoubleCoverModel, lang: Lang): string {
  const t = (k: PanelKey, slots?: Readonly<Record<string, string>>): string => ptext(k, lang, slots);
  switch (key) {
    case 'rowQ':
      return fmtVec(m.q);
    case 'rowMinusQ':
      return fmtVec(m.minusQ);
    case 'rowP':
      return m.p ? fmtVec(m.p) : t('atInfinity');
    case 'rowPMinus':
      return m.pMinus ? fmtVec(m.pMinus) : t('atInfinity');
    case 'rowProduct':
      return m.normProduct === null
        ? t('productUndefined')
        : `${fmt(m.pNorm ?? 0, 4)} × ${fmt(m.pMinusNorm ?? 0, 4)} = ${fmt(m.normProduct, 12)}`;
    case 'rowBelt':
      if (m.angleDeg === 0) return t('beltFlat');
      if (m.angleDeg === 720) return t('beltFree', { pct: String(Math.round(100 * m.untwist)) });
      return t('beltTwisted', { angle: fmt(m.angleDeg, 2) });
  }
}

/**
 * A small positive number as a reader writes it, one digit after the point and a power of ten:
 * 1.1·10⁻¹⁶ (never a programmer's 1.1e-16).
 */
export function sciText(x: number): string {
  if (!(x > 0) || !Number.isFinite(x)) return fmt(x);
  let e = Math.floor(Math.log10(x));
  let mant = Math.round((x / 10 ** e) * 10) / 10;
  if (mant >= 10) {
    mant /= 10;
    e += 1;
  }
  return `${mant.toFixed(1)}·${pow10Label(e)}`;
}
