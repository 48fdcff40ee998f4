/**
 * The embed kit, built to `dist/embed.js` (an IIFE that defines `window.QuaternionLab`, no
 * dependencies, a few kB): what an author puts in course notes instead of hand-written iframe and
 * postMessage code.
 *
 * Declarative: every `<div data-qlab="scene=slerp&qs=0.8,0.6,0,0&step=2">` on the page becomes a lazy
 * iframe (created when it nears the viewport), at a 16:10 aspect ratio, at `data-qlab-height` CSS
 * pixels, or at the content's own height (`data-qlab-height="auto"`, followed through `qlab:resize`).
 * A page of many figures stays light: a declarative frame scrolled far out of view is unloaded (its
 * last state kept, from its `qlab:state` messages) and made again, in that state, when it comes
 * near. A lab that a script holds (from `embed()`) is never unloaded.
 *
 * Programmatic: `const lab = await QuaternionLab.embed(element, { scene, params, height })`, then
 * `await lab.get()`, `await lab.set(params)`, `await lab.step(n)`, `lab.on('state', fn)` (returns an
 * unsubscribe), `lab.on('ready', fn)`, `lab.destroy()`. Requests carry ids, each answer resolves its
 * own promise, and a frame that never answers rejects with a clear error after `timeoutMs`.
 *
 * The app's URL is taken from this script's own `src` (the app and embed.js are built side by side),
 * or from `base` / `data-qlab-base`. This file imports nothing: it must stay small and standalone.
 */

/** A parameter value as the URL or a `qlab:set-state` message takes it. */
export type ParamInput = string | number | boolean | readonly number[];

export interface EmbedOptions {
  /** The scene id (`algebra`, `reflections`, `gimbal`, `double-cover`, `slerp`, `stereographic`). */
  scene?: string;
  /** The scene's parameters by their URL names, plus `step`, `lang`, `theme` if wanted. */
  params?: Readonly<Record<string, ParamInput>>;
  /** CSS pixels, any CSS length, or `'auto'` (the content's height). Default: a 16:10 box. */
  height?: number | string;
  /** Width / height when no height is given (default 1.6). */
  aspectRatio?: number;
  /** The iframe's accessible title (default "Quaternion Lab: <scene>"). */
  title?: string;
  /** Create the iframe only when the element nears the viewport (default false here, true for divs). */
  lazy?: boolean;
  /** How long a request may wait for its answer (default 10000 ms). */
  timeoutMs?: number;
  /** The app's URL (default: the folder embed.js was loaded from). */
  base?: string;
}

/** What the lab says about itself: the `qlab:state` message without its envelope. */
export interface LabState {
  scene: string;
  params: Record<string, unknown>;
  /** How many presenter steps the scene has. */
  steps: number;
  derived: Record<string, unknown>;
}

export interface Lab {
  /** The iframe (null until a lazy embed has been created). */
  readonly iframe: HTMLIFrameElement | null;
  /** Resolves once the frame has loaded its scene and takes messages. */
  readonly ready: Promise<void>;
  get(): Promise<LabState>;
  set(params: Readonly<Record<string, ParamInput>>): Promise<LabState>;
  step(n: number): Promise<LabState>;
  on(event: 'state', fn: (state: LabState) => void): () => void;
  on(event: 'ready', fn: () => void): () => void;
  destroy(): void;
}

export interface QuaternionLabApi {
  readonly version: string;
  embed(element: HTMLElement, options?: EmbedOptions): Promise<Lab>;
  /** Turns every `[data-qlab]` element under `root` that is not an embed yet into one. */
  scan(root?: ParentNode): Lab[];
}

const VERSION = '1';
const DEFAULT_TIMEOUT_MS = 10_000;
const LAZY_MARGIN = '300px';
/** A declarative frame further than this from the viewport (two screens) is unloaded. */
const UNLOAD_MARGIN = '200%';

/** Where this script came from, read while it runs (document.currentScript is null later). */
const scriptSrc = (document.currentScript as HTMLScriptElement | null)?.src ?? '';
const scriptBase = (document.currentScript as HTMLScriptElement | null)?.dataset.qlabBase ?? '';

function appBase(explicit?: string): URL {
  const raw = explicit || scriptBase || (scriptSrc ? new URL('./', scriptSrc).href : location.href);
  return new URL(raw, location.href);
}

function encode(v: ParamInput): string {
  return Array.isArray(v) ? v.join(',') : String(v);
}

/** The iframe URL for a scene and its parameters, `embed=1` always, `embedHeight=auto` when asked. */
export function frameUrl(base: URL, opts: EmbedOptions): string {
  const url = new URL(base.href);
  const q = new URLSearchParams();
  if (opts.scene) q.set('scene', opts.scene);
  for (const [k, v] of Object.entries(opts.params ?? {})) if (k !== 'embed') q.set(k, encode(v));
  q.set('embed', '1');
  if (opts.height === 'auto') q.set('embedHeight', 'auto');
  url.search = q.toString().replace(/%2C/gi, ',');
  return url.href;
}

/** A `data-qlab` attribute ("scene=slerp&step=2") as options. */
export function optionsFromElement(el: HTMLElement): EmbedOptions {
  const q = new URLSearchParams(el.dataset.qlab ?? '');
  const params: Record<string, string> = {};
  let scene: string | undefined;
  q.forEach((v, k) => {
    if (k === 'scene') scene = v;
    else params[k] = v;
  });
  const h = el.dataset.qlabHeight;
  return {
    scene,
    params,
    height: h === undefined || h === '' ? undefined : /^\d+(\.\d+)?$/.test(h) ? Number(h) : h,
    title: el.dataset.qlabTitle,
    base: el.dataset.qlabBase,
    lazy: el.dataset.qlabLazy !== 'false',
  };
}

let nextId = 1;

/** A lab's iframe over its life: made (at once, or when it nears the viewport), unloaded, made again. */
interface Frame {
  readonly iframe: HTMLIFrameElement | null;
  /** Resolves once the frame's lab says `qlab:ready` (a new promise each time the frame is made). */
  readonly ready: Promise<void>;
  /** Makes the iframe now if there is none. */
  build(): void;
  /** The frame said `qlab:ready`. */
  markReady(): void;
  /** The frame told its parameters (`qlab:state`): a frame made again starts from them. */
  remember(params: Record<string, unknown>): void;
  destroy(): void;
}

function createFrame(el: HTMLElement, first: EmbedOptions, base: URL, mayUnload: () => boolean): Frame {
  let opts = first;
  let iframe: HTMLIFrameElement | null = null;
  let destroyed = false;
  let isReady = false;
  let markReady!: () => void;
  let ready = new Promise<void>((r) => (markReady = r));
  let observer: IntersectionObserver | null = null;
  let keeper: IntersectionObserver | null = null;
  let lastParams: Record<string, unknown> | null = null;

  function build(): void {
    if (iframe || destroyed) return;
    iframe = document.createElement('iframe');
    iframe.src = frameUrl(base, opts);
    iframe.title = opts.title ?? `Quaternion Lab${opts.scene ? `: ${opts.scene}` : ''}`;
    iframe.setAttribute('allow', 'fullscreen');
    iframe.setAttribute('loading', 'lazy');
    iframe.style.border = '0';
    iframe.style.width = '100%';
    iframe.style.display = 'block';
    if (typeof opts.height === 'number') iframe.style.height = `${opts.height}px`;
    else if (opts.height === 'auto') iframe.style.height = '320px';
    else if (opts.height) iframe.style.height = opts.height;
    else iframe.style.height = '100%';
    el.replaceChildren(iframe);
    el.dataset.qlabEmbedded = 'true';
  }

  /** Unloads a frame far out of view (its box kept); `watch` makes it again when it comes near. */
  function unload(): void {
    if (!iframe || !mayUnload()) return;
    el.style.minHeight = `${iframe.offsetHeight}px`;
    if (lastParams) {
      const params: Record<string, ParamInput> = {};
      for (const [k, v] of Object.entries(lastParams))
        if (typeof v === 'string' || typeof v === 'number' || typeof v === 'boolean' || Array.isArray(v))
          params[k] = v as ParamInput;
      opts = { ...opts, params };
    }
    iframe.remove();
    iframe = null;
    isReady = false;
    ready = new Promise<void>((r) => (markReady = r));
    watch();
  }

  /** Lazy frames: made when near the viewport; declarative ones also unloaded when far from it. */
  function watch(): void {
    observer = new IntersectionObserver(
      (entries) => {
        if (entries.some((en) => en.isIntersecting)) {
          observer?.disconnect();
          observer = null;
          build();
        }
      },
      { rootMargin: LAZY_MARGIN },
    );
    observer.observe(el);
  }

  // Reserve the frame's box at once, so the page does not jump when a lazy frame appears.
  if (typeof opts.height === 'number') el.style.minHeight = `${opts.height}px`;
  else if (opts.height === 'auto') el.style.minHeight = '320px';
  else if (!opts.height) el.style.aspectRatio = String(opts.aspectRatio ?? 1.6);

  if (opts.lazy && 'IntersectionObserver' in window) {
    watch();
    keeper = new IntersectionObserver(
      (entries) => {
        if (!entries[entries.length - 1].isIntersecting) unload();
      },
      { rootMargin: UNLOAD_MARGIN },
    );
    keeper.observe(el);
  } else build();

  return {
    get iframe() {
      return iframe;
    },
    get ready() {
      return ready;
    },
    build,
    markReady() {
      if (isReady) return;
      isReady = true;
      markReady();
    },
    remember(params) {
      lastParams = params;
    },
    destroy() {
      destroyed = true;
      observer?.disconnect();
      keeper?.disconnect();
      iframe?.remove();
      iframe = null;
      el.style.minHeight = '';
      el.style.aspectRatio = '';
      delete el.dataset.qlabEmbedded;
    },
  };
}

/** A `qlab:state` message as the kit hands it on (defaults for what a frame left out). */
function labState(d: Partial<LabState>): LabState {
  return {
    scene: d.scene as string,
    params: d.params ?? {},
    steps: typeof d.steps === 'number' ? d.steps : 1,
    derived: d.derived ?? {},
  };
}

function create(el: HTMLElement, opts: EmbedOptions): Lab {
  const base = appBase(opts.base);
  const origin = base.origin;
  const timeoutMs = opts.timeoutMs ?? DEFAULT_TIMEOUT_MS;
  const stateFns = new Set<(s: LabState) => void>();
  const readyFns = new Set<() => void>();
  const pending = new Map<string, { resolve(s: LabState): void; reject(e: Error): void; timer: number }>();
  let destroyed = false;
  const frame = createFrame(el, opts, base, () => pending.size === 0 && !held.has(el));

  function onMessage(e: MessageEvent): void {
    const iframe = frame.iframe;
    if (!iframe || e.source !== iframe.contentWindow || e.origin !== origin) return;
    const d = e.data as { type?: unknown; id?: unknown; height?: unknown } | null;
    if (!d || typeof d !== 'object' || typeof d.type !== 'string') return;
    if (d.type === 'qlab:ready') {
      frame.markReady();
      for (const fn of readyFns) fn();
    } else if (d.type === 'qlab:resize' && opts.height === 'auto' && typeof d.height === 'number') {
      if (d.height > 0 && d.height < 10_000) {
        iframe.style.height = `${Math.ceil(d.height)}px`;
        el.style.minHeight = '';
      }
    } else if (d.type === 'qlab:state') {
      const state = labState(d as Partial<LabState>);
      frame.remember(state.params);
      const p = typeof d.id === 'string' ? pending.get(d.id) : undefined;
      if (p) {
        pending.delete(d.id as string);
        clearTimeout(p.timer);
        p.resolve(state);
      } else if (d.id === undefined) for (const fn of stateFns) fn(state);
    }
  }
  window.addEventListener('message', onMessage);

  function request(message: { type: string; params?: Record<string, unknown> }): Promise<LabState> {
    if (destroyed) return Promise.reject(new Error('Quaternion Lab: this embed was destroyed'));
    const id = `qlab-kit-${nextId++}`;
    return new Promise<LabState>((resolve, reject) => {
      const timer = window.setTimeout(() => {
        pending.delete(id);
        reject(
          new Error(
            `Quaternion Lab: no answer to ${message.type} within ${timeoutMs} ms ` +
              `(is ${base.href} the lab's address, and is the frame loaded?)`,
          ),
        );
      }, timeoutMs);
      pending.set(id, { resolve, reject, timer });
      frame.build();
      void frame.ready.then(() => {
        if (pending.has(id)) frame.iframe?.contentWindow?.postMessage({ ...message, id }, origin);
      });
    });
  }

  return {
    get iframe() {
      return frame.iframe;
    },
    get ready() {
      return frame.ready;
    },
    get: () => request({ type: 'qlab:get-state' }),
    set: (params) => request({ type: 'qlab:set-state', params: { ...params } }),
    step: (n) => request({ type: 'qlab:set-state', params: { step: n } }),
    on(event: 'state' | 'ready', fn: ((s: LabState) => void) | (() => void)): () => void {
      const set = (event === 'state' ? stateFns : readyFns) as Set<typeof fn>;
      set.add(fn);
      return () => {
        set.delete(fn);
      };
    },
    destroy() {
      if (destroyed) return;
      destroyed = true;
      window.removeEventListener('message', onMessage);
      for (const p of pending.values()) {
        clearTimeout(p.timer);
        p.reject(new Error('Quaternion Lab: this embed was destroyed'));
      }
      pending.clear();
      frame.destroy();
      labs.delete(el);
    },
  } as Lab;
}

const labs = new WeakMap<HTMLElement, Lab>();
/** The elements whose lab a script asked for with `embed()`: never unloaded. */
const held = new WeakSet<HTMLElement>();

function embed(element: HTMLElement, options: EmbedOptions = {}): Promise<Lab> {
  if (!(element instanceof HTMLElement))
    return Promise.reject(new TypeError('QuaternionLab.embed: the first argument must be an element'));
  held.add(element);
  const existing = labs.get(element);
  if (existing) return Promise.resolve(existing);
  const lab = create(element, { lazy: false, ...options });
  labs.set(element, lab);
  return Promise.resolve(lab);
}

function scan(root: ParentNode = document): Lab[] {
  const out: Lab[] = [];
  root.querySelectorAll<HTMLElement>('[data-qlab]').forEach((el) => {
    if (labs.has(el)) return;
    const lab = create(el, optionsFromElement(el));
    labs.set(el, lab);
    out.push(lab);
  });
  return out;
}

export const QuaternionLab: QuaternionLabApi = { version: VERSION, embed, scan };

declare global {
  interface Window {
    QuaternionLab?: QuaternionLabApi;
  }
}

if (typeof window !== 'undefined' && !window.QuaternionLab) {
  window.QuaternionLab = QuaternionLab;
  if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', () => scan());
  else scan();
}
