/**
 * The derivation panel of the `screw` scene: rigid motions as unit dual quaternions with live numbers,
 * one group of lines per presenter step (a pose and its 4x4, the product, the screw and its
 * reflections, ScLERP, σ and −σ, blending). Pure: reads the snapshot's model; TeX is built from its
 * numbers with src/kit/tex.ts, the prose comes from strings.json.
 */
import { fmt, fmtVec } from '../../kit/format';
import { colored, degTex, gathered, matTex, num, quatTex, sinTex, textTex, vecTex } from '../../kit/tex';
import type { DerivationLine } from '../../kit/types';
import type { ColorToken } from '../../render/colors';
import type { ScrewSnapshot } from './model';
import { DERIVATION as D, DERIVATION_TEX as W, filled } from './strings';

/** Rows aligned at their `&` (KaTeX's `aligned`): a formula broken where a reader would break it. */
function aligned(...rows: readonly string[]): string {
  return `\\begin{aligned}${rows.join(' \\\\ ')}\\end{aligned}`;
}

/** `name = a` and, under it, `+ ε b`: a dual quaternion on two aligned rows (optionally coloured). */
function dualRows(name: string, s: ArrayLike<number>, token?: ColorToken): string[] {
  const b = [s[4], s[5], s[6], s[7]];
  const paint = (tex: string): string => (token ? colored(token, tex) : tex);
  return [`${name} &= ${paint(quatTex(s))}`, `&\\quad + \\varepsilon\\,${paint(quatTex(b))}`];
}

function pct(share: number): string {
  return fmt(100 * share, 1, { trim: false });
}

function deg(rad: number): string {
  return fmt((rad * 180) / Math.PI, 1, { trim: false });
}

/** Steps 1 and 2: the pose, its 4x4, the product and the two orders. */
function posesLines(snap: ScrewSnapshot): DerivationLine[] {
  const { step, params } = snap;
  const { path: p, poses } = snap.model;
  const c = poses.compose;
  const a = p.sigmaA;
  const ab = a[0] * a[4] + a[1] * a[5] + a[2] * a[6] + a[3] * a[7];
  const v = (x: ArrayLike<number>): string => fmtVec(x, 2, { trim: false });
  return [
    {
      title: D.keyTitle,
      tex: `\\sigma = q + \\varepsilon\\,\\tfrac{1}{2}\\,\\mathbf{t}\\,q \\quad\\longleftrightarrow\\quad \\mathbf{x} \\mapsto R_q\\,\\mathbf{x} + \\mathbf{t}`,
      note: D.keyNote,
      highlight: step === 1,
    },
    {
      title: D.poseTitle,
      tex: aligned(
        `q_A &= ${quatTex(p.qa)}`,
        `\\mathbf{t}_A &= ${vecTex(params.ta)}`,
        `\\sigma_A &= q_A + \\varepsilon\\,\\tfrac{1}{2}\\,\\mathbf{t}_A\\,q_A`,
        ...dualRows('', p.sigmaA),
      ),
      note: filled(D.poseNote, { ab: fmt(ab, 3) }),
      highlight: step === 1,
    },
    {
      title: D.matrixTitle,
      tex: aligned(
        `M_A &= \\begin{pmatrix}1 & \\mathbf{0}^{\\mathsf T}\\\\ \\mathbf{t}_A & R_{q_A}\\end{pmatrix}`,
        `&= ${matTex(poses.matA, 4, 4)}`,
      ),
      note: D.matrixNote,
      highlight: step === 1,
    },
    {
      title: D.productTitle,
      tex: `(a + \\varepsilon b)(c + \\varepsilon d) = ac + \\varepsilon\\,(ad + bc)`,
      note: D.productNote,
      highlight: step === 2,
    },
    {
      title: D.composeTitle,
      tex: aligned(...dualRows('\\sigma_2\\sigma_1', c.ba, 'pq'), ...dualRows('\\sigma_1\\sigma_2', c.ab)),
      note: c.commute
        ? filled(D.commuteNote, { ba: v(c.baPose.translation) })
        : filled(D.composeNote, {
            ba: v(c.baPose.translation),
            ab: v(c.abPose.translation),
            gap: fmt(c.gap, 2, { trim: false }),
          }),
      highlight: step === 2,
    },
    {
      title: D.translationsTitle,
      tex: aligned(
        `\\mathbf{t}_{21} &= \\mathbf{t}_2 + R_2\\,\\mathbf{t}_1 = ${vecTex(c.baPose.translation)}`,
        `\\mathbf{t}_{12} &= \\mathbf{t}_1 + R_1\\,\\mathbf{t}_2 = ${vecTex(c.abPose.translation)}`,
      ),
      note: D.translationsNote,
      highlight: step === 2,
    },
  ];
}

/** Step 3: Δ, its screw, the screw read off σ, and the reflections. */
function screwLines(snap: ScrewSnapshot): DerivationLine[] {
  const { step, lang } = snap;
  const { path: p, poses } = snap.model;
  const sc = p.screw;
  const sin = sinTex(lang);
  const planes = poses.reflections.planes;
  const kind = sc.angleRad > 0 ? 'screw' : sc.slide !== 0 ? 'translation' : 'identity';
  const pitch = Number.isFinite(sc.pitch)
    ? `${num(sc.pitch, 3)}\\ ${textTex(W.perRad, lang)}`
    : `\\infty\\ (${textTex(W.infinite, lang)})`;
  const rows = planes.map(
    (pl, i) => `\\pi_{${i + 1}}:\\ \\mathbf{x}\\cdot${vecTex(pl.normal, 3)} = ${num(pl.offset, 3)}`,
  );
  const product =
    planes.length === 4
      ? `\\Delta = \\pi_4^{\\circ}\\,\\pi_3\\,\\pi_2^{\\circ}\\,\\pi_1`
      : planes.length === 2
        ? `\\Delta = \\pi_2^{\\circ}\\,\\pi_1`
        : `\\Delta = 1`;
  return [
    {
      title: D.screwTitle,
      tex: `\\Delta = \\sigma_B\\,\\bar\\sigma_A:\\quad \\theta = ${degTex(sc.angleRad, 1)},\\quad h = ${colored('translation', num(sc.slide, 3))}`,
      note: kind === 'screw' ? D.screwNote : kind === 'translation' ? D.translationNote : D.identityNote,
      highlight: step === 3,
    },
    {
      title: D.deltaTitle,
      tex: aligned(`\\Delta &= \\sigma_B\\,\\bar\\sigma_A`, ...dualRows('', p.delta)),
      note: D.deltaNote,
      highlight: step === 3,
    },
    {
      title: D.axisTitle,
      tex: aligned(
        `\\mathbf{u} &= ${vecTex(sc.axisDirection)}`,
        `\\mathbf{p} &= ${vecTex(sc.axisPoint)}`,
        `h/\\theta &= ${pitch}`,
      ),
      note: D.axisNote,
      highlight: step === 3,
    },
    {
      title: D.readTitle,
      tex: gathered(
        `\\Delta = \\cos\\tfrac{\\hat\\theta}{2} + ${sin}\\tfrac{\\hat\\theta}{2}\\,\\hat{\\mathbf{u}}`,
        `\\hat\\theta = \\theta + \\varepsilon h,\\quad \\hat{\\mathbf{u}} = \\mathbf{u} + \\varepsilon\\,\\mathbf{p}\\times\\mathbf{u}`,
      ),
      note: D.readNote,
      highlight: step === 3,
    },
    {
      title: D.planesTitle,
      tex: gathered(...rows, `${product},\\quad \\pi_i = \\mathbf{n}_i + \\varepsilon\\,d_i`),
      note: planes.length === 4 ? D.planesNote : planes.length === 2 ? D.twoPlanesNote : D.noPlanesNote,
      highlight: step === 3,
    },
  ];
}

/** Step 4: ScLERP, the pose at t and the speeds (the lines an animation moves). */
function sclerpLines(snap: ScrewSnapshot): DerivationLine[] {
  const { step, params } = snap;
  const m = snap.model;
  const { path: p } = m;
  const s = m.sample;
  const t = num(params.t, 2);
  return [
    {
      title: filled(D.sclerpTitle, { t }),
      tex: `\\sigma(t) = \\sigma_A\\,(\\bar\\sigma_A\\,\\sigma_B)^{t} = \\Delta^{t}\\,\\sigma_A`,
      note: D.sclerpNote,
      highlight: step === 4,
    },
    {
      title: filled(D.poseAtTitle, { t }),
      get tex() {
        return aligned(
          ...dualRows('\\sigma(t)', s.sigma, 'slerp'),
          `q(t) &= ${quatTex(s.pose.rotation)}`,
          `\\mathbf{t}(t) &= ${vecTex(s.pose.translation)}`,
        );
      },
      note: D.poseAtNote,
      highlight: step === 4,
    },
    {
      title: filled(D.speedTitle, { t }),
      get tex() {
        return aligned(
          `|\\dot{\\mathbf{x}}_{\\mathrm{ScLERP}}| &= \\sqrt{(r\\theta)^2 + h^2} = ${colored('slerp', num(m.speeds.sclerp, 3))}`,
          `|\\dot{\\mathbf{x}}_{\\mathrm{SLERP+LERP}}| &= ${colored('euler', num(m.speeds.lerp, 3))}`,
        );
      },
      note: filled(D.speedNote, {
        r: fmt(p.radius, 3, { trim: false }),
        lo: fmt(p.speedRange.lerp[0], 2, { trim: false }),
        hi: fmt(p.speedRange.lerp[1], 2, { trim: false }),
        s: fmt(p.helixSpeed, 2, { trim: false }),
      }),
      highlight: step === 4,
    },
  ];
}

/** Step 5: the short way, σ_B and −σ_B (no t in them). */
function signLines(snap: ScrewSnapshot): DerivationLine[] {
  const { step, lang } = snap;
  const { path: p } = snap.model;
  const d = p.dot;
  return [
    {
      title: D.shortTitle,
      tex: gathered(
        d < 0
          ? `a_A\\cdot a_B = ${num(d, 3)} < 0 \\;\\Rightarrow\\; \\sigma_B \\to ${colored('minusQ', '-\\sigma_B')}`
          : `a_A\\cdot a_B = ${num(d, 3)} \\ge 0:\\ \\sigma_B\\ ${textTex(W.kept, lang)}`,
        `\\theta = ${degTex(p.screw.angleRad, 1)},\\qquad 2\\pi - \\theta = ${colored('minusQ', degTex(p.longAngleRad, 1))}`,
      ),
      note: filled(D.shortNote, { short: deg(p.screw.angleRad), long: deg(p.longAngleRad) }),
      highlight: step === 5,
    },
    {
      title: D.signTitle,
      tex: aligned(...dualRows('\\sigma_B', p.sigmaB), ...dualRows('-\\sigma_B', p.minusB, 'minusQ')),
      note: D.signNote,
      highlight: step === 5,
    },
  ];
}

/** Step 6: the two blends and bone 2. */
function blendLines(snap: ScrewSnapshot): DerivationLine[] {
  const { step } = snap;
  const b = snap.model.blend;
  return [
    {
      title: D.lbsTitle,
      tex: `\\mathbf{x}' = \\big((1-w)\\,M_1 + w\\,M_2\\big)\\,\\mathbf{x}`,
      note: filled(D.lbsNote, { area: pct(b.lbs.jointArea), volume: pct(b.lbs.volume) }),
      highlight: step === 6,
    },
    {
      title: D.dqsTitle,
      tex: `\\mathbf{x}' = \\sigma(\\mathbf{x}),\\quad \\sigma = \\frac{(1-w)\\,\\sigma_1 + w\\,\\sigma_2}{\\|(1-w)\\,\\sigma_1 + w\\,\\sigma_2\\|}`,
      note: filled(D.dqsNote, { area: pct(b.dqs.jointArea), volume: pct(b.dqs.volume) }),
      highlight: step === 6,
    },
    {
      title: filled(D.boneTitle, { twist: fmt(b.twistDeg, 0) }),
      tex: aligned(...dualRows('\\sigma_2', b.frame.bone2), ...dualRows('\\sigma_{w = 1/2}', b.jointSigma)),
      note: D.boneNote,
      highlight: step === 6,
    },
  ];
}

/**
 * The lines that do not move with t, kept for the poses, the twist, the step and the language they
 * were made for: an animation's live ticks build only the three ScLERP lines again.
 */
let still: { key: string; before: DerivationLine[]; after: DerivationLine[] } | null = null;

export function derivation(snap: ScrewSnapshot): DerivationLine[] {
  const key = `${snap.model.path.key}|${snap.model.blend.twistDeg}|${snap.step}|${snap.lang}`;
  if (still?.key !== key)
    still = {
      key,
      before: [...posesLines(snap), ...screwLines(snap)],
      after: [...signLines(snap), ...blendLines(snap)],
    };
  return [...still.before, ...sclerpLines(snap), ...still.after];
}
