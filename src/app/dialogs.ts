/**
 * The three dialogs (presenter keys, conventions, share / embed), loaded on first use so that their
 * code and prose stay out of the first load. Text only (`textContent`); the share fields are form
 * values, never HTML.
 */
import type { ColorToken } from '../render/colors';
import { h } from './dom';
import type { Lang, Text } from './types';

/** The dialogs' strings in both languages (a unit test checks every entry). */
export const DIALOG_TEXT = {
  close: { en: 'Close', es: 'Cerrar' },
  helpTitle: { en: 'Presenter keys', es: 'Teclas de presentación' },
  shareTitle: { en: 'Share or embed this view', es: 'Compartir o insertar esta vista' },
  shareUrl: { en: 'Link to this exact view', es: 'Enlace a esta vista exacta' },
  shareIframe: { en: 'Embed in course notes (iframe)', es: 'Insertar en apuntes (iframe)' },
  copy: { en: 'Copy', es: 'Copiar' },
  copied: { en: 'Copied', es: 'Copiado' },
  copyFailed: {
    en: 'Could not copy: select the text and copy it by hand.',
    es: 'No se pudo copiar: seleccione el texto y cópielo a mano.',
  },
  keyNext: { en: 'next step', es: 'paso siguiente' },
  keyPrev: { en: 'previous step', es: 'paso anterior' },
  keyFirstLast: { en: 'first / last step', es: 'primer / último paso' },
  keyFullscreen: { en: 'the view in fullscreen on / off', es: 'la vista a pantalla completa sí / no' },
  keyStage: {
    en: 'stage mode on / off: the view on the whole screen, the step’s key formula under it, the derivation as a drawer',
    es: 'modo escenario sí / no: la vista en toda la pantalla, la fórmula clave del paso debajo, el desarrollo como panel lateral',
  },
  keyBlank: { en: 'blank the screen / show it again', es: 'pantalla en negro / volver a mostrarla' },
  keyProjector: { en: 'projector theme on / off', es: 'tema de proyector sí / no' },
  keyHelp: { en: 'this list of keys', es: 'esta lista de teclas' },
  keyScene: { en: 'jump to scene 1–9', es: 'ir a la escena 1–9' },
  keyEscape: { en: 'close this panel', es: 'cerrar este panel' },
  keysNote: {
    en: 'Keys act while the page has focus and no text field is being edited. A presentation clicker sends PageDown and PageUp.',
    es: 'Las teclas actúan cuando la página tiene el foco y no se está editando un campo de texto. Un mando de presentación envía AvPág y RePág.',
  },
  convTitle: { en: 'Conventions used throughout', es: 'Convenciones usadas en todo el laboratorio' },
  convOrder: {
    en: 'Quaternions are written scalar first, q = (a₀, (a₁, a₂, a₃)) = a₀ + a₁i + a₂j + a₃k, in the URL too (q=a0,a1,a2,a3).',
    es: 'Los cuaterniones se escriben con la parte escalar primero, q = (a₀, (a₁, a₂, a₃)) = a₀ + a₁i + a₂j + a₃k, también en la URL (q=a0,a1,a2,a3).',
  },
  convHamilton: {
    en: 'Hamilton’s rule: i² = j² = k² = ijk = −1, so ij = k, jk = i, ki = j (and ji = −k).',
    es: 'Regla de Hamilton: i² = j² = k² = ijk = −1, así que ij = k, jk = i, ki = j (y ji = −k).',
  },
  convActive: {
    en: 'Rotations are active: a vector x is carried to q x q⁻¹ (the object moves, the axes stay).',
    es: 'Los giros son activos: un vector x se lleva a q x q⁻¹ (se mueve el objeto, los ejes quedan fijos).',
  },
  convRightHand: {
    en: 'Right-hand rule: q = (cos θ/2, sin θ/2 u) turns by θ counter-clockwise seen from the tip of u looking back at the origin. Axes are right-handed, k points up in the view.',
    es: 'Regla de la mano derecha: q = (cos θ/2, sen θ/2 u) gira θ en sentido antihorario visto desde la punta de u mirando hacia el origen. Los ejes son dextrógiros; k apunta hacia arriba en la vista.',
  },
  convMatrices: {
    en: 'Matrices act on column vectors and are written row by row as the lecture prints them. The lecture’s 4×4 form puts the homogeneous coordinate first: [[1, 0], [v, A]] acts on (1, x₁, x₂, x₃), with the translation in the first column.',
    es: 'Las matrices actúan sobre vectores columna y se escriben fila a fila como en el texto. La forma 4×4 del texto pone primero la coordenada homogénea: [[1, 0], [v, A]] actúa sobre (1, x₁, x₂, x₃), con la traslación en la primera columna.',
  },
  convEuler: {
    en: 'Euler (Tait–Bryan) angles: M = Rz(ψ)·Ry(φ)·Rx(θ), i.e. the rotation about x is applied first, then y, then z (fixed axes). Controls are labelled by axis.',
    es: 'Ángulos de Euler (Tait–Bryan): M = Rz(ψ)·Ry(φ)·Rx(θ), es decir, primero el giro en torno a x, luego y, luego z (ejes fijos). Los controles se etiquetan por eje.',
  },
  convReflections: {
    en: 'Two reflections compose as T = S₂∘S₁: plane 1 acts first.',
    es: 'Dos reflexiones se componen como T = S₂∘S₁: el plano 1 actúa primero.',
  },
  convColors: {
    en: 'Colours (from Okabe–Ito’s and Paul Tol’s palettes, made for colour-blind readers, and hues kept apart from them): one meaning per colour in every scene, the same in formulas and in the view, always with a label too:',
    es: 'Colores (de las paletas de Okabe–Ito y de Paul Tol, pensadas para lectores con daltonismo, y tonos bien separados de ellas): un significado por color en todas las escenas, el mismo en las fórmulas y en la vista, siempre con etiqueta:',
  },
  legendLabel: { en: 'Colour legend', es: 'Leyenda de colores' },
} as const satisfies Record<string, Text>;

type Key = keyof typeof DIALOG_TEXT;

/**
 * The colour legend of the Conventions dialog: what each token means, in the legend's order (every
 * token but `bodyAccent`, a shade of the body; a unit test checks the list is complete). Here, in the
 * dialogs' chunk, not in colors.ts, so the first load does not carry it.
 */
export const COLOR_LEGEND = {
  i: { en: 'x axis, i', es: 'eje x, i' },
  j: { en: 'y axis, j', es: 'eje y, j' },
  k: { en: 'z axis, k', es: 'eje z, k' },
  q: {
    en: 'q, its vector part y, and SLERP’s two ends',
    es: 'q, su parte vectorial y, y los dos extremos de SLERP',
  },
  minusQ: { en: '−q', es: '−q' },
  p: { en: 'p, its vector part x, and q x q⁻¹', es: 'p, su parte vectorial x, y q x q⁻¹' },
  pq: { en: 'the products pq and qp', es: 'los productos pq y qp' },
  cross: { en: 'the cross product x × y', es: 'el producto vectorial x × y' },
  slerp: { en: 'SLERP', es: 'SLERP' },
  nlerp: { en: 'NLERP', es: 'NLERP' },
  euler: { en: 'Euler angles', es: 'ángulos de Euler' },
  lock: {
    en: 'the gimbal lock: aligned axes, the lost axis',
    es: 'el bloqueo de cardán: ejes alineados, el eje perdido',
  },
  plane1: { en: 'plane 1, n₁', es: 'plano 1, n₁' },
  plane2: { en: 'plane 2, n₂', es: 'plano 2, n₂' },
  plane3: { en: 'plane 3, n₃', es: 'plano 3, n₃' },
  plane4: { en: 'plane 4, n₄', es: 'plano 4, n₄' },
  translation: { en: 'a translation v', es: 'una traslación v' },
  body: { en: 'the body', es: 'el cuerpo' },
  mirrored: { en: 'a mirror image (det −1)', es: 'una imagen especular (det −1)' },
  axis: { en: 'a rotation axis u (dashed)', es: 'un eje de giro u (a trazos)' },
  circle: { en: 'a circle and its stereographic image', es: 'una circunferencia y su imagen estereográfica' },
  float64: { en: 'arithmetic in float64 (double precision)', es: 'aritmética en float64 (doble precisión)' },
  float32: { en: 'arithmetic in float32 (single precision)', es: 'aritmética en float32 (precisión simple)' },
} as const satisfies Record<Exclude<ColorToken, 'bodyAccent'>, Text>;
export type DialogKind = 'help' | 'conventions' | 'share';

export interface ShareInfo {
  url: string;
  iframe: string;
}

export interface Dialogs {
  toggle(kind: DialogKind, share?: ShareInfo): void;
  setLang(lang: Lang): void;
}

const KEYS: [string, Key][] = [
  ['→  PageDown  Space', 'keyNext'],
  ['←  PageUp', 'keyPrev'],
  ['Home  End', 'keyFirstLast'],
  ['F', 'keyFullscreen'],
  ['V', 'keyStage'],
  ['B', 'keyBlank'],
  ['P', 'keyProjector'],
  ['?', 'keyHelp'],
  ['1 – 9', 'keyScene'],
  ['Esc', 'keyEscape'],
];

const CONVENTIONS: Key[] = [
  'convOrder',
  'convHamilton',
  'convActive',
  'convRightHand',
  'convMatrices',
  'convEuler',
  'convReflections',
  'convColors',
];

export function createDialogs(root: HTMLElement, initialLang: Lang): Dialogs {
  let lang = initialLang;
  const nodes: { el: HTMLElement; key: Key; attr?: string }[] = [];
  const tx = <E extends HTMLElement>(el: E, key: Key, attr?: string): E => {
    nodes.push({ el, key, attr });
    return el;
  };

  function makeDialog(cls: string, titleKey: Key): { dialog: HTMLDialogElement; body: HTMLElement } {
    const titleId = `${cls}-title`;
    const close = h('button', { type: 'button', class: 'dialog-close' }, '×');
    tx(close, 'close', 'aria-label');
    tx(close, 'close', 'title');
    const body = h('div', { class: 'dialog-body' });
    const dialog = h(
      'dialog',
      { class: `dialog ${cls}`, 'aria-labelledby': titleId },
      h('div', { class: 'dialog-head' }, tx(h('h2', { id: titleId }), titleKey), close),
      body,
    );
    close.addEventListener('click', () => dialog.close());
    dialog.addEventListener('click', (e) => {
      if (e.target === dialog) dialog.close();
    });
    root.appendChild(dialog);
    return { dialog, body };
  }

  const help = makeDialog('help-dialog', 'helpTitle');
  const keyList = h('dl', { class: 'key-list' });
  for (const [k, key] of KEYS) keyList.append(h('dt', {}, h('kbd', {}, k)), tx(h('dd', {}), key));
  help.body.append(keyList, tx(h('p', { class: 'dialog-note' }), 'keysNote'));

  const conv = makeDialog('conventions-dialog', 'convTitle');
  const convList = h('ul', { class: 'conv-list' });
  for (const key of CONVENTIONS) convList.append(tx(h('li', {}), key));
  // The colour legend: a list of the meanings (text in the panel's ink, so it reads on the dialog's
  // ground in every theme), each after a swatch of the token's line colour (aria-hidden: the text
  // says it all). The swatches are var(--c-<token>-line), so they follow the theme.
  const legend = tx(h('ul', { class: 'color-legend' }), 'legendLabel', 'aria-label');
  const legendItems = (Object.keys(COLOR_LEGEND) as (keyof typeof COLOR_LEGEND)[]).map((token) => {
    const swatch = h('span', { class: 'color-swatch', 'aria-hidden': 'true' });
    swatch.style.setProperty('--swatch', `var(--c-${token}-line)`);
    const name = h('span', { class: 'color-name' });
    legend.append(h('li', { 'data-token': token }, swatch, name));
    return { role: COLOR_LEGEND[token], name };
  });
  conv.body.append(convList, legend);

  const share = makeDialog('share-dialog', 'shareTitle');
  const shareUrl = h('input', {
    type: 'text',
    readonly: true,
    class: 'share-field',
    id: 'share-url',
    spellcheck: 'false',
  });
  const shareIframe = h('textarea', {
    readonly: true,
    class: 'share-field',
    id: 'share-iframe',
    rows: '4',
    spellcheck: 'false',
  });
  const copyUrl = tx(h('button', { type: 'button', class: 'tool-button', 'data-copy': 'url' }), 'copy');
  const copyIframe = tx(h('button', { type: 'button', class: 'tool-button', 'data-copy': 'iframe' }), 'copy');
  const copyStatus = h('p', { class: 'dialog-note', 'aria-live': 'polite' });
  share.body.append(
    h('label', { for: 'share-url', class: 'share-label' }, tx(h('span', {}), 'shareUrl')),
    h('div', { class: 'share-row' }, shareUrl, copyUrl),
    h('label', { for: 'share-iframe', class: 'share-label' }, tx(h('span', {}), 'shareIframe')),
    h('div', { class: 'share-row' }, shareIframe, copyIframe),
    copyStatus,
  );
  const copy = async (field: HTMLInputElement | HTMLTextAreaElement): Promise<void> => {
    try {
      await navigator.clipboard.writeText(field.value);
      copyStatus.textContent = DIALOG_TEXT.copied[lang];
    } catch {
      field.select();
      copyStatus.textContent = DIALOG_TEXT.copyFailed[lang];
    }
  };
  copyUrl.addEventListener('click', () => void copy(shareUrl));
  copyIframe.addEventListener('click', () => void copy(shareIframe));

  const all = { help: help.dialog, conventions: conv.dialog, share: share.dialog };

  function setLang(l: Lang): void {
    lang = l;
    for (const { role, name } of legendItems) name.textContent = role[l];
    for (const { el, key, attr } of nodes) {
      const text = DIALOG_TEXT[key][lang];
      if (attr) el.setAttribute(attr, text);
      else el.textContent = text;
    }
  }
  setLang(lang);

  return {
    toggle(kind, info) {
      const d = all[kind];
      if (d.open) {
        d.close();
        return;
      }
      for (const other of Object.values(all)) if (other.open) other.close();
      if (kind === 'share' && info) {
        shareUrl.value = info.url;
        shareIframe.value = info.iframe;
        copyStatus.textContent = '';
      }
      d.showModal();
    },
    setLang,
  };
}
