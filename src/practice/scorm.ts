/**
 * A SCORM 1.2 client: the lab, launched by an LMS (Moodle, Canvas, ...) from the SCORM package,
 * finds the LMS's API object, records each exercise as an interaction, and sets the score and the
 * status. With no LMS around it does nothing and says so (`state: 'no-lms'`). The window is
 * injected (scorm-dom.ts passes the page's own), so the client is pure and tested against a real
 * SCORM 1.2 runtime (scorm-again's Scorm12API).
 *
 * Finding the API (SCORM 1.2 RTE, 3.3.6.1, ADL's `findAPI`): look for `API` in this window, then up
 * the `parent` chain, at most 7 levels; if not found, the same from `window.opener`. A parent of
 * another origin throws on access: it counts as not found.
 *
 * The score: each (exercise, seed) counts with its best score; cmi.core.score.raw is
 * round(100 · Σ best / goal), capped at 100 (min 0, max 100). `goal` is how many exercises the
 * course asks for: `goal=N` in cmi.launch_data (the manifest's adlcp:datafromlms), else the
 * option, else 5. Earlier sessions' best scores come back from cmi.suspend_data.
 *
 * The status (cmi.core.lesson_status): 'incomplete' while fewer than `goal` exercises have been
 * answered; then 'completed'. When the LMS sets a mastery score (cmi.student_data.mastery_score):
 * 'passed' as soon as raw ≥ mastery, 'failed' once `goal` exercises are answered with raw below it,
 * 'incomplete' before. The status never goes back from passed (best scores only grow).
 *
 * Each attempt: cmi.interactions.n.{id, type, student_response, result, weighting, time}; n is
 * kept per (exercise, seed) for the session (a new attempt rewrites its interaction; if the LMS
 * refuses a rewrite, the attempt is journalled as a new one). LMSCommit after each attempt;
 * LMSFinish on unload with session_time and exit ('suspend' while incomplete, so the LMS resumes).
 */
import type { AnswerMessage } from './messages';

/** The SCORM 1.2 API an LMS puts on a window as `API` (return values are "true"/"false" strings). */
export interface Scorm12Api {
  LMSInitialize(arg: string): unknown;
  LMSFinish(arg: string): unknown;
  LMSGetValue(element: string): unknown;
  LMSSetValue(element: string, value: string): unknown;
  LMSCommit(arg: string): unknown;
  LMSGetLastError(): unknown;
  LMSGetErrorString?(code: unknown): unknown;
}

/** What the client reads of a window: its `API`, `parent` and `opener`. */
export interface WindowLike {
  readonly API?: unknown;
  readonly parent?: WindowLike | null;
  readonly opener?: WindowLike | null;
}

/** How many parents up the API is looked for (SCORM 1.2 RTE's `findAPI`). */
export const FIND_API_MAX_PARENTS = 7;
export const DEFAULT_GOAL = 5;
/** SCORM 1.2 limits cmi.suspend_data to 4096 characters. */
export const SUSPEND_MAX = 4096;

const isApi = (x: unknown): x is Scorm12Api =>
  !!x &&
  typeof x === 'object' &&
  ['LMSInitialize', 'LMSFinish', 'LMSGetValue', 'LMSSetValue', 'LMSCommit', 'LMSGetLastError'].every(
    (f) => typeof (x as Record<string, unknown>)[f] === 'function',
  );

function apiIn(start: WindowLike | null | undefined): Scorm12Api | null {
  try {
    let win = start;
    for (let tries = 0; win; tries++) {
      if (isApi(win.API)) return win.API;
      const up = win.parent;
      if (!up || up === win || tries >= FIND_API_MAX_PARENTS) return null;
      win = up;
    }
  } catch {
    // a window of another origin: not found there
  }
  return null;
}

/** The LMS's API object, or null (ADL's findAPI: the parent chain, then the opener's). */
export function findScormApi(win: WindowLike | null | undefined): Scorm12Api | null {
  const here = apiIn(win);
  if (here) return here;
  try {
    return apiIn(win?.opener ?? null);
  } catch {
    return null;
  }
}

export type ScormState = 'no-lms' | 'ready' | 'connected' | 'finished' | 'failed';
export type LessonStatus = 'passed' | 'failed' | 'incomplete' | 'completed';

/** The SCORM 1.2 interaction types the lab sends. */
export type InteractionType = 'fill-in' | 'performance';

/**
 * The interaction type of an answer kind: a scene state is a `performance` (its response is the
 * scene's parameters); every typed answer, a choice included, is a `fill-in` (SCORM 1.2's `choice`
 * wants single-character responses; ours are the option's name).
 */
export function interactionTypeOf(kind: string): InteractionType {
  return kind === 'scene-state' ? 'performance' : 'fill-in';
}

export interface ScormOptions {
  /** How many exercises the course asks for (overridden by `goal=N` in cmi.launch_data). */
  readonly goal?: number;
  /** Milliseconds (for session_time and interaction times); Date.now by default. */
  readonly now?: () => number;
}

export interface ScormClient {
  readonly state: ScormState;
  /** The last LMS error code or a reason, when something went wrong. */
  readonly error: string | null;
  start(): ScormState;
  record(answer: AnswerMessage, type?: InteractionType): void;
  finish(): void;
  /** The score and status as sent (raw in [0, 100]). */
  readonly result: { readonly raw: number; readonly status: LessonStatus };
}

const ok = (r: unknown): boolean => r === true || r === 'true';
const pad = (n: number, w = 2): string => String(Math.floor(n)).padStart(w, '0');
/** CMITimespan, HHHH:MM:SS.SS. */
export function timespan(ms: number): string {
  const cs = Math.round(Math.max(0, ms) / 10);
  const s = Math.floor(cs / 100);
  return `${pad(s / 3600, 4)}:${pad((s / 60) % 60)}:${pad(s % 60)}.${pad(cs % 100)}`;
}
/** CMITime, HH:MM:SS (the clock time of day). */
function clock(ms: number): string {
  const d = new Date(ms);
  return `${pad(d.getHours())}:${pad(d.getMinutes())}:${pad(d.getSeconds())}`;
}
/** An interaction id: CMIIdentifier (printable ASCII, no spaces). */
const interactionId = (a: AnswerMessage): string => `${a.exercise}_seed${a.seed}`.replace(/[^\w-]/g, '_');

/** The client over `win` (the page's window in scorm-dom.ts). */
export function createScormClient(win: WindowLike | null, options: ScormOptions = {}): ScormClient {
  const now = options.now ?? Date.now;
  const best = new Map<string, number>();
  const index = new Map<string, number>();
  let api: Scorm12Api | null = null;
  let state: ScormState = 'ready';
  let error: string | null = null;
  let goal = options.goal && options.goal > 0 ? Math.floor(options.goal) : DEFAULT_GOAL;
  let mastery: number | null = null;
  let status: LessonStatus = 'incomplete';
  let raw = 0;
  const started = now();

  const get = (el: string): string => {
    try {
      const v = api?.LMSGetValue(el);
      return typeof v === 'string' ? v : '';
    } catch {
      return '';
    }
  };
  const set = (el: string, v: string): boolean => {
    try {
      if (ok(api?.LMSSetValue(el, v))) return true;
      error = `LMSSetValue(${el}): error ${String(api?.LMSGetLastError())}`;
    } catch (e) {
      error = `LMSSetValue(${el}): ${(e as Error).message}`;
    }
    return false;
  };
  const compute = (): void => {
    const sum = [...best.values()].reduce((a, b) => a + b, 0);
    raw = Math.min(100, Math.round((100 * sum) / goal));
    const done = best.size >= goal;
    if (status === 'passed') return;
    if (mastery !== null) status = raw >= mastery ? 'passed' : done ? 'failed' : 'incomplete';
    else status = done || raw >= 100 ? 'completed' : 'incomplete';
  };
  const restore = (): void => {
    try {
      const s: unknown = JSON.parse(get('cmi.suspend_data') || '{}');
      const b = (s as { best?: unknown }).best;
      if (b && typeof b === 'object')
        for (const [k, v] of Object.entries(b))
          if (typeof v === 'number' && v >= 0 && v <= 1 && k.length <= 80) best.set(k, v);
    } catch {
      // no suspend data, or not ours
    }
    const g = /(?:^|[&;\s])goal=(\d{1,3})(?:$|[&;\s])/.exec(get('cmi.launch_data'));
    if (g && Number(g[1]) > 0) goal = Number(g[1]);
    const m = get('cmi.student_data.mastery_score');
    mastery = m !== '' && Number.isFinite(Number(m)) ? Number(m) : null;
    const prior = get('cmi.core.lesson_status');
    if (prior === 'passed') status = 'passed';
  };
  const suspend = (): string => {
    const entries = [...best];
    let s = '';
    // The oldest entries go first when 4096 characters are not enough (their score stays in raw).
    for (let from = 0; from <= entries.length; from++) {
      s = JSON.stringify({ v: 1, best: Object.fromEntries(entries.slice(from)) });
      if (s.length <= SUSPEND_MAX) break;
    }
    return s;
  };

  const client: ScormClient = {
    get state() {
      return state;
    },
    get error() {
      return error;
    },
    get result() {
      return { raw, status };
    },
    start() {
      if (state !== 'ready') return state;
      api = findScormApi(win);
      if (!api) return (state = 'no-lms');
      try {
        if (!ok(api.LMSInitialize(''))) {
          error = `LMSInitialize: error ${String(api.LMSGetLastError())}`;
          return (state = 'failed');
        }
      } catch (e) {
        error = `LMSInitialize: ${(e as Error).message}`;
        return (state = 'failed');
      }
      state = 'connected';
      restore();
      compute();
      if (get('cmi.core.lesson_status') === 'not attempted' || get('cmi.core.lesson_status') === '')
        set('cmi.core.lesson_status', status);
      return state;
    },
    record(answer, type = 'fill-in') {
      if (state !== 'connected' || !api) return;
      const key = interactionId(answer);
      best.set(key, Math.max(best.get(key) ?? 0, answer.score));
      let n = index.get(key);
      const fresh = n === undefined;
      if (n === undefined) n = Number(get('cmi.interactions._count')) || 0;
      const write = (i: number): boolean =>
        set(`cmi.interactions.${i}.id`, key) &&
        set(`cmi.interactions.${i}.type`, type) &&
        set(`cmi.interactions.${i}.student_response`, answer.response.slice(0, 255)) &&
        set(`cmi.interactions.${i}.result`, answer.correct ? 'correct' : 'wrong') &&
        set(`cmi.interactions.${i}.weighting`, '1') &&
        set(`cmi.interactions.${i}.time`, clock(now()));
      if (!write(n) && !fresh) {
        n = Number(get('cmi.interactions._count')) || 0;
        write(n);
      }
      index.set(key, n);
      compute();
      set('cmi.core.score.min', '0');
      set('cmi.core.score.max', '100');
      set('cmi.core.score.raw', String(raw));
      set('cmi.core.lesson_status', status);
      set('cmi.suspend_data', suspend());
      try {
        api.LMSCommit('');
      } catch {
        error = 'LMSCommit threw';
      }
    },
    finish() {
      if (state !== 'connected' || !api) return;
      set('cmi.core.session_time', timespan(now() - started));
      set('cmi.core.exit', status === 'incomplete' ? 'suspend' : '');
      try {
        api.LMSCommit('');
        api.LMSFinish('');
      } catch {
        error = 'LMSFinish threw';
      }
      state = 'finished';
    },
  };
  return client;
}
