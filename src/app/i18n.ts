/**
 * The shell's interface strings in both languages. Scenes carry their own strings (`Text`); this file
 * holds only the chrome's. Every entry has both languages (a unit test checks it); strings are plain
 * text and reach the page through `textContent`, never as HTML.
 */
import { fill } from './format';
import type { Lang, Text } from './types';

export const UI = {
  appTitle: { en: 'Quaternion Lab', es: 'Laboratorio de cuaterniones' },
  appTagline: {
    en: 'Quaternions and rigid movements in 3D',
    es: 'Cuaterniones y movimientos rígidos en 3D',
  },
  scenes: { en: 'Scenes', es: 'Escenas' },
  stepOf: { en: 'Step {n} of {total}', es: 'Paso {n} de {total}' },
  prevStep: { en: 'Previous step', es: 'Paso anterior' },
  nextStep: { en: 'Next step', es: 'Paso siguiente' },
  derivation: { en: 'Derivation', es: 'Desarrollo' },
  controls: { en: 'Parameters', es: 'Parámetros' },
  readout: { en: 'Current state', es: 'Estado actual' },
  view3d: { en: '3D view', es: 'Vista 3D' },
  view3dHint: {
    en: 'Drag to orbit, right-drag or two fingers to pan, wheel or pinch to zoom.',
    es: 'Arrastre para girar, botón derecho o dos dedos para desplazar, rueda o pellizco para acercar.',
  },
  embedWheelHint: {
    en: 'Click the view to zoom with the wheel.',
    es: 'Haga clic en la vista para acercar con la rueda.',
  },
  noWebgl: {
    en: 'The 3D view is unavailable: this browser cannot create a WebGL context. The derivation and the controls still work.',
    es: 'La vista 3D no está disponible: este navegador no puede crear un contexto WebGL. El desarrollo y los controles siguen funcionando.',
  },
  contextLost: {
    en: 'The 3D view lost its graphics context; it will come back by itself.',
    es: 'La vista 3D perdió su contexto gráfico; volverá por sí sola.',
  },
  loading: { en: 'Loading…', es: 'Cargando…' },
  loadFailed: {
    en: 'This scene could not be loaded. Reload the page to try again.',
    es: 'No se pudo cargar esta escena. Recargue la página para intentarlo de nuevo.',
  },
  language: { en: 'Language', es: 'Idioma' },
  theme: { en: 'Theme', es: 'Tema' },
  themeLight: { en: 'Light', es: 'Claro' },
  themeDark: { en: 'Dark', es: 'Oscuro' },
  themeProjector: { en: 'Projector', es: 'Proyector' },
  conventions: { en: 'Conventions', es: 'Convenciones' },
  help: { en: 'Keys', es: 'Teclas' },
  share: { en: 'Share / embed', es: 'Compartir / insertar' },
  noticesLabel: { en: 'Notices', es: 'Avisos' },
  erratum: { en: 'On the printed lecture', es: 'Sobre el texto impreso' },
  stageDerivation: { en: 'Derivation', es: 'Desarrollo' },
  stageLeave: { en: 'Leave stage mode (V)', es: 'Salir del modo escenario (V)' },
  embedTabs: { en: 'Show', es: 'Mostrar' },
  embedTabView: { en: 'View', es: 'Vista' },
  embedTabDerivation: { en: 'Derivation', es: 'Desarrollo' },
  embedTabControls: { en: 'Controls', es: 'Controles' },
  blankHint: {
    en: 'Screen blanked: press B to show it again.',
    es: 'Pantalla en negro: pulse B para volver a mostrarla.',
  },
} as const satisfies Record<string, Text>;

export type UiKey = keyof typeof UI;

/** A UI string with `{name}` slots filled in (values are plain text). */
export function t(key: UiKey, lang: Lang, vars?: Readonly<Record<string, string | number>>): string {
  return fill(UI[key][lang], vars);
}

/** The language the browser prefers, among ours: Spanish for any `es-*`, English otherwise. */
export function browserLang(languages: readonly string[] | undefined): Lang {
  for (const l of languages ?? []) {
    const base = l.toLowerCase().split('-')[0];
    if (base === 'es') return 'es';
    if (base === 'en') return 'en';
  }
  return 'en';
}
