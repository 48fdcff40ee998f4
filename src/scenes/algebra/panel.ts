/**
 * The algebra scene's panel (DOM only): the interactive i, j, k table, a grid of buttons row × column,
 * shown at the table's step.
 */
import { h } from '../../kit/dom';
import { tr } from '../../kit/types';
import { mul } from '../../math';
import { UNIT_STEP } from './describe';
import { UNIT_QUAT, unitName, type AlgebraSnapshot, type Unit } from './model';
import { UNITS } from './params';
import { PANEL } from './strings';

export interface PanelHandlers {
  /** A cell of the table was picked: the row's unit times the column's. */
  onPick(u1: Unit, u2: Unit): void;
}

export interface Panel {
  update(snap: AlgebraSnapshot): void;
  dispose(): void;
}

/** Mounts so far (unique ids for the table's caption). */
let mounts = 0;

export function createPanel(host: HTMLElement, snap: AlgebraSnapshot, handlers: PanelHandlers): Panel {
  let current = snap;
  const id = ++mounts;
  const caption = h('p', { class: 'algebra-table-caption', id: `algebra-table-caption-${id}` });
  const buttons: HTMLButtonElement[] = [];
  const head = h('tr', {}, h('td'), ...UNITS.map((c) => h('th', { scope: 'col', 'data-unit': c }, c)));
  const rows = UNITS.map((r) =>
    h(
      'tr',
      {},
      h('th', { scope: 'row', 'data-unit': r }, r),
      ...UNITS.map((c) => {
        const product = unitName(mul(UNIT_QUAT[r], UNIT_QUAT[c]));
        const b = h(
          'button',
          {
            type: 'button',
            'data-u1': r,
            'data-u2': c,
            'data-product': product.replace('−', ''),
            'aria-label': `${r} · ${c} = ${product}`,
          },
          product,
        );
        b.addEventListener('click', () => handlers.onPick(r, c));
        buttons.push(b);
        return h('td', {}, b);
      }),
    ),
  );
  const table = h('table', { 'aria-labelledby': caption.id }, h('thead', {}, head), h('tbody', {}, ...rows));
  const box = h('section', { class: 'algebra-table' }, caption, table);
  host.append(box);

  function paint(): void {
    caption.textContent = tr(PANEL.caption, current.lang);
    box.hidden = current.step !== UNIT_STEP;
    for (const b of buttons) {
      const on = b.dataset.u1 === current.params.u1 && b.dataset.u2 === current.params.u2;
      b.setAttribute('aria-pressed', on ? 'true' : 'false');
    }
  }
  paint();

  return {
    update(next) {
      current = next;
      paint();
    },
    dispose() {
      box.remove();
    },
  };
}
