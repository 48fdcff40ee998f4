/**
 * Text labels that follow 3D points, drawn as an overlay after each render of the viewport. Labels
 * are DOM text (text nodes and <sub>/<sup> elements, never HTML): readable by screen readers' users
 * through the aria-live summary, crisp on a projector, and a second cue beside colour.
 *
 * The layer places them itself (no CSS2DRenderer): each frame it projects every label's anchor,
 * declutters (a label that would overlap a more important one, or a body the scene asked it to keep
 * clear of, moves to a free spot beside its anchor or hides), and writes a label's transform only
 * when its position changed. Its parts: the placement (labels-place.ts), the text with its
 * subscripts (labels-text.ts), the bodies' boxes on screen (labels-screen.ts), and the thin leader
 * line back to its anchor of a label moved further than a spot beside it (labels-leader.ts). Nothing
 * allocates per frame: records and boxes are preallocated, sizes come from a ResizeObserver (read
 * only when a label's content or font changed).
 *
 * A scene gives a label a `priority` (higher wins; equal priorities: the earlier label wins) and
 * names the bodies labels must not cover with `avoid([...objects])`.
 */
import * as THREE from 'three';
import { CSS2DObject } from 'three/examples/jsm/renderers/CSS2DRenderer.js';
import { textColor, type ThemeName } from './colors';
import { createLeader, createLeaderSvg, leaderFor, writeLeader, type Leader } from './labels-leader';
import { createPlacement, placeLabels, type Placement } from './labels-place';
import { projectObstacles, reallyVisible, type LayerSize } from './labels-screen';
import { writeLabelText } from './labels-text';
import type { Viewport } from './viewport';

/** Conventional priorities: coordinate-axis names give way to everything else. */
export const LABEL_PRIORITY = { axis: -10, normal: 0, key: 10 } as const;

export interface LabelOptions {
  /** Higher wins a contested spot (default `LABEL_PRIORITY.normal`). */
  readonly priority?: number;
}

export interface LabelLayer {
  /** Adds a label at `position` (in `parent`'s frame) and returns it; move it with `.position`. */
  add(
    parent: THREE.Object3D,
    text: string,
    color?: string,
    position?: THREE.Vector3Like,
    options?: LabelOptions,
  ): CSS2DObject;
  /** Changes a label's text (`q_s`, `n_{1}`, `x^2` are written with real subscripts and superscripts). */
  setText(label: CSS2DObject, text: string): void;
  /** Changes a label's priority. */
  setPriority(label: CSS2DObject, priority: number): void;
  /**
   * The objects (rigid bodies) no label may be drawn over: each one's box in its own frame is taken
   * once, and its screen box each frame.
   */
  avoid(objects: readonly THREE.Object3D[]): void;
  dispose(): void;
}

// ---------- The layer ----------

interface Rec {
  obj: CSS2DObject;
  el: HTMLElement;
  priority: number;
  order: number;
  w: number;
  h: number;
  /** Last written: translate x, y (px) and whether shown. */
  tx: number;
  ty: number;
  shown: boolean;
  /** Its leader line (hidden while the label sits at or beside its anchor). */
  leader: Leader;
  /** Its transform as CSS Typed OM objects, made once (null where the browser has none). */
  move: Move | null;
  /** The text last written (a scene may set the same text every frame). */
  text: string;
}

/** A label's `translate(x, y)` whose two numbers are set in place. */
interface Move {
  readonly x: CSSUnitValue;
  readonly y: CSSUnitValue;
  readonly value: CSSTransformValue;
}

/**
 * Whether this browser has CSS Typed OM (Chromium does): a moved label then gets its two numbers set
 * on objects made once, instead of a new `translate(…px,…px)` string (and the strings of its two
 * numbers) a label a frame. Elsewhere the string.
 */
const TYPED_OM =
  typeof CSSUnitValue === 'function' &&
  typeof CSSTranslate === 'function' &&
  typeof CSSTransformValue === 'function' &&
  typeof HTMLElement !== 'undefined' &&
  'attributeStyleMap' in HTMLElement.prototype;

function createMove(): Move | null {
  if (!TYPED_OM) return null;
  const x = new CSSUnitValue(0, 'px');
  const y = new CSSUnitValue(0, 'px');
  return { x, y, value: new CSSTransformValue([new CSSTranslate(x, y)]) };
}

/** Moves a label's element to (x, y) px (a position that is not a number leaves it where it is). */
function writeMove(el: HTMLElement, move: Move | null, x: number, y: number): void {
  // (A view of no size projects to NaN; the string form was ignored by CSS, Typed OM would throw.)
  if (!Number.isFinite(x) || !Number.isFinite(y)) return;
  if (!move) {
    el.style.transform = `translate(${x}px,${y}px)`;
    return;
  }
  move.x.value = x;
  move.y.value = y;
  el.attributeStyleMap.set('transform', move.value);
}

/** Every layer's labels, by object: setLabelColor finds a label's leader here. */
const recOf = new WeakMap<CSS2DObject, Rec>();

/**
 * Sets a label's colour (any CSS colour), and its leader line's with it. Scenes use this, not
 * `label.element.style.color`: the layer does not read a label's colour back every frame (reading
 * `style.color` builds a new string each time: about 6 kB a frame of the gimbal's sweep, for
 * labels whose colour never changed). A label that no layer made just gets the colour.
 */
export function setLabelColor(label: CSS2DObject, css: string): void {
  label.element.style.color = css;
  const r = recOf.get(label);
  if (r) r.leader.line.style.color = label.element.style.color;
}

const _v = new THREE.Vector3();
const _leader = new Float64Array(4);

/** Where a layer draws: by default the viewport's host and camera (a split view passes its region's). */
export interface LabelLayerOptions {
  /** The element the labels are laid over (its size is the layer's); default `viewport.host`. */
  readonly host?: HTMLElement;
  /** The camera that projects the anchors; default `viewport.camera`. */
  readonly camera?: THREE.Camera;
}

/** Each label's anchor on screen, its size and whether it is to be shown, into the placement. */
function projectAnchors(recs: readonly Rec[], place: Placement, camera: THREE.Camera, size: LayerSize): void {
  place.count = recs.length;
  for (let i = 0; i < recs.length; i++) {
    const r = recs[i];
    let want = r.el.firstChild !== null && reallyVisible(r.obj) && r.obj.layers.test(camera.layers);
    if (want) {
      _v.setFromMatrixPosition(r.obj.matrixWorld).project(camera);
      want = _v.z >= -1 && _v.z <= 1;
      place.cx[i] = (_v.x * 0.5 + 0.5) * size.width;
      place.cy[i] = (-_v.y * 0.5 + 0.5) * size.height;
    }
    place.want[i] = want ? 1 : 0;
    place.w[i] = r.w;
    place.h[i] = r.h;
  }
}

/**
 * Writes what placement chose: each label shown or hidden, moved where its position changed, and
 * its leader line drawn when it stands off its anchor.
 */
function writePlaced(recs: readonly Rec[], place: Placement): void {
  for (let i = 0; i < recs.length; i++) {
    const r = recs[i];
    const show = place.choice[i] >= 0;
    if (show !== r.shown) {
      r.el.style.visibility = show ? '' : 'hidden';
      r.shown = show;
    }
    if (!show) {
      writeLeader(r.leader, false, _leader);
      continue;
    }
    const x = Math.round((place.cx[i] + place.dx[i] - r.w / 2) * 10) / 10;
    const y = Math.round((place.cy[i] + place.dy[i] - r.h / 2) * 10) / 10;
    if (x !== r.tx || y !== r.ty) {
      writeMove(r.el, r.move, x, y);
      r.tx = x;
      r.ty = y;
    }
    // A label on its anchor (the first spot, where most labels are) never needs a leader.
    const lead =
      place.choice[i] !== 0 &&
      leaderFor(place.cx[i], place.cy[i], place.dx[i], place.dy[i], r.w, r.h, _leader);
    writeLeader(r.leader, lead, _leader);
  }
}

/** An element's label, for the size observer. */
type LabelElement = HTMLElement & { __qlabLabel?: CSS2DObject };

/**
 * Keeps `size` (the host's) and each label's own size (`w`, `h` of its record) up to date, and asks
 * for a frame when one changed: read each frame, clientWidth would force a layout whenever the page
 * changed since the last one (the live numbers of an animation do, every tick).
 */
function observeSizes(
  host: HTMLElement,
  size: LayerSize,
  byObj: ReadonlyMap<CSS2DObject, Rec>,
  changed: () => void,
): ResizeObserver {
  const sizes = new ResizeObserver((entries) => {
    for (const e of entries) {
      if (e.target === host) {
        size.width = host.clientWidth;
        size.height = host.clientHeight;
        continue;
      }
      const r = byObj.get((e.target as LabelElement).__qlabLabel!);
      if (!r) continue;
      const b = e.borderBoxSize?.[0];
      r.w = b ? b.inlineSize : (e.target as HTMLElement).offsetWidth;
      r.h = b ? b.blockSize : (e.target as HTMLElement).offsetHeight;
    }
    changed();
  });
  sizes.observe(host);
  return sizes;
}

/** The page's theme now (the root's `data-theme`). */
function pageTheme(): ThemeName {
  const t = document.documentElement.dataset.theme;
  return t === 'dark' || t === 'projector' ? t : 'light';
}

/**
 * Gives the labels coloured by a token the text shade of the page's theme (and their leaders with
 * them) whenever the theme changes.
 */
function observeTheme(recs: readonly Rec[]): MutationObserver {
  const recolor = new MutationObserver(() => {
    for (const r of recs)
      if (r.el.dataset.color)
        r.leader.line.style.color = r.el.style.color = textColor(r.el.dataset.color, pageTheme());
  });
  recolor.observe(document.documentElement, { attributes: true, attributeFilter: ['data-theme'] });
  return recolor;
}

/** A label's element and its record (the leader in `leaders`), not yet observed or sorted. */
function createRec(
  parent: THREE.Object3D,
  text: string,
  color: string | undefined,
  position: THREE.Vector3Like | undefined,
  priority: number,
  order: number,
  leaders: SVGSVGElement,
): Rec {
  const div: LabelElement = document.createElement('div');
  div.className = 'qlab-label';
  writeLabelText(div, text);
  // A token's hue, in the shade that reads as text on this theme's background (4.5:1).
  if (color) {
    div.dataset.color = color;
    div.style.color = textColor(color, pageTheme());
  }
  const label = new CSS2DObject(div);
  div.style.pointerEvents = 'none';
  div.__qlabLabel = label;
  if (position) label.position.set(position.x, position.y, position.z);
  parent.add(label);
  const rec: Rec = {
    obj: label,
    el: div,
    priority,
    order,
    w: 0,
    h: 0,
    tx: NaN,
    ty: NaN,
    shown: true,
    leader: createLeader(leaders),
    move: createMove(),
    text,
  };
  rec.leader.line.style.color = div.style.color;
  return rec;
}

export function createLabelLayer(viewport: Viewport, options: LabelLayerOptions = {}): LabelLayer {
  const host = options.host ?? viewport.host;
  const layer = document.createElement('div');
  layer.className = 'qlab-labels';
  host.appendChild(layer);
  const leaders = createLeaderSvg();
  layer.appendChild(leaders);
  const recs: Rec[] = [];
  const byObj = new Map<CSS2DObject, Rec>();
  let order = 0;
  let place = createPlacement(16);
  let avoidList: readonly THREE.Object3D[] = [];
  /** Each avoided body's box in its own frame (localBounds), taken at its first frame. */
  let avoidBoxes: (THREE.Box3 | null)[] = [];
  const obstacles = { boxes: new Float64Array(16), count: 0 };
  const size: LayerSize = { width: host.clientWidth, height: host.clientHeight };
  const sizes = observeSizes(host, size, byObj, () => viewport.requestRender());

  function resort(): void {
    recs.sort((a, b) => b.priority - a.priority || a.order - b.order);
    if (place.cx.length < recs.length) {
      const old = place;
      place = createPlacement(recs.length * 2);
      place.choice.set(old.choice);
    }
    place.choice.fill(0);
  }

  /** Drops the labels a scene took off by hand (detached from their parent, or their element removed). */
  function purge(): void {
    for (let i = recs.length - 1; i >= 0; i--)
      if (!recs[i].obj.parent || !recs[i].el.isConnected) remove(recs.splice(i, 1)[0]);
    resort();
  }

  const frame = (): void => {
    for (let i = 0; i < recs.length; i++)
      if (!recs[i].obj.parent || !recs[i].el.isConnected) {
        purge();
        break;
      }
    const camera = options.camera ?? viewport.camera;
    projectObstacles(avoidList, avoidBoxes, camera, size, obstacles);
    projectAnchors(recs, place, camera, size);
    placeLabels(place, size.width, size.height, obstacles.boxes, obstacles.count);
    writePlaced(recs, place);
  };
  const stop = viewport.onAfterRender(frame);
  const recolor = observeTheme(recs);

  function remove(r: Rec): void {
    sizes.unobserve(r.el);
    r.obj.removeFromParent();
    r.el.remove();
    r.leader.line.remove();
    byObj.delete(r.obj);
    recOf.delete(r.obj);
  }

  return {
    add(parent, text, color, position, options) {
      const rec = createRec(
        parent,
        text,
        color,
        position,
        options?.priority ?? LABEL_PRIORITY.normal,
        order++,
        leaders,
      );
      layer.appendChild(rec.el);
      rec.w = rec.el.offsetWidth;
      rec.h = rec.el.offsetHeight;
      recs.push(rec);
      byObj.set(rec.obj, rec);
      recOf.set(rec.obj, rec);
      sizes.observe(rec.el);
      resort();
      viewport.requestRender();
      return rec.obj;
    },
    setText(label, text) {
      const r = byObj.get(label);
      if (r) {
        if (r.text === text) return;
        r.text = text;
      }
      writeLabelText(label.element, text);
      viewport.requestRender();
    },
    setPriority(label, priority) {
      const r = byObj.get(label);
      if (!r || r.priority === priority) return;
      r.priority = priority;
      resort();
      viewport.requestRender();
    },
    avoid(objects) {
      avoidList = objects.slice();
      avoidBoxes = avoidList.map(() => null);
      viewport.requestRender();
    },
    dispose() {
      stop();
      sizes.disconnect();
      recolor.disconnect();
      for (const r of recs) remove(r);
      recs.length = 0;
      layer.remove();
    },
  };
}
