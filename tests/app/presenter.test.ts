import { describe, expect, it } from 'vitest';
import { keyAction, type KeyAction } from '../../src/app/presenter';

/** The presenter keys as the README lists them, written out one by one (not read from the table). */
const EXPECTED: readonly [string, KeyAction['type']][] = [
  ['ArrowRight', 'next'],
  ['PageDown', 'next'],
  [' ', 'next'],
  ['Spacebar', 'next'],
  ['ArrowLeft', 'prev'],
  ['PageUp', 'prev'],
  ['Home', 'first'],
  ['End', 'last'],
  ['f', 'fullscreen'],
  ['F', 'fullscreen'],
  ['b', 'blank'],
  ['B', 'blank'],
  ['.', 'blank'],
  ['p', 'projector'],
  ['P', 'projector'],
  ['?', 'help'],
  ['v', 'stage'],
  ['V', 'stage'],
];

describe('keyAction: every presenter key', () => {
  it('maps every listed key, in both cases for letters, to its action and nothing else', () => {
    for (const [key, type] of EXPECTED) expect(keyAction({ key }), key).toEqual({ type });
  });

  it('gives scenes 1 to 9 to the digit keys', () => {
    for (let d = 1; d <= 9; d++)
      expect(keyAction({ key: String(d) })).toEqual({ type: 'scene', index: d - 1 });
  });

  it('gives null to other keys, including names an object lookup would find on a prototype', () => {
    for (const key of ['0', 'x', 'Escape', 'Enter', 'Tab', 'constructor', 'toString', '__proto__', '', 'ff'])
      expect(keyAction({ key }), key).toBeNull();
  });

  it('leaves every listed key to the browser when Ctrl, Cmd or Alt is held', () => {
    for (const [key] of EXPECTED) {
      expect(keyAction({ key, ctrlKey: true })).toBeNull();
      expect(keyAction({ key, metaKey: true })).toBeNull();
      expect(keyAction({ key, altKey: true })).toBeNull();
    }
  });

  it('returns a fresh action each time (a caller may keep or change it)', () => {
    const a = keyAction({ key: 'f' });
    const b = keyAction({ key: 'f' });
    expect(a).not.toBe(b);
  });
});
