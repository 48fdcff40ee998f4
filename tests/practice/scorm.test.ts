/**
 * The SCORM 1.2 client against a real SCORM 1.2 runtime, scorm-again's Scorm12API, playing the
 * LMS in a host window two frames above the lab: the client finds it, and the score, the status and
 * the interactions the runtime would send to the LMS are the ones the student earned by answering
 * real exercises through the checker core. And: no LMS, a parent of another origin, the 7-level
 * limit, the opener, the mastery score, resuming from suspend data, the session time.
 */
import { Scorm12API } from 'scorm-again';
import { describe, expect, it } from 'vitest';
import { evaluate, instance, type AnyExercise } from '../../src/practice/exercise';
import { answerMessage, type AnswerMessage } from '../../src/practice/messages';
import { findExercise } from '../../src/practice/registry';
import {
  createScormClient,
  DEFAULT_GOAL,
  findScormApi,
  FIND_API_MAX_PARENTS,
  interactionTypeOf,
  timespan,
  type WindowLike,
} from '../../src/practice/scorm';

interface Win {
  API?: unknown;
  parent?: Win | null;
  opener?: Win | null;
}

/** top (the LMS page, holding API) ⊃ frameset ⊃ the lab. */
function frames(api: unknown, depth = 2): { lab: Win; top: Win } {
  const top: Win = { API: api };
  top.parent = top;
  let w: Win = top;
  for (let i = 0; i < depth; i++) w = { parent: w, opener: null };
  return { lab: w, top };
}

function lms(json: Record<string, unknown> = {}): Scorm12API {
  const api = new Scorm12API({ logLevel: 5, autocommit: false, lmsCommitUrl: false });
  if (Object.keys(json).length) api.loadFromJSON(json);
  return api;
}

/** What the runtime would commit to the LMS. */
function committed(api: Scorm12API): {
  raw: string;
  status: string;
  interactions: { id: string; type: string; student_response: string; result: string }[];
  suspend: string;
  exit: string;
  session: string;
} {
  type Core = { score: { raw: string }; lesson_status: string; exit: string; session_time: string };
  const c = (
    api.renderCommitCMI(true) as { cmi: { core: Core; interactions?: object; suspend_data: string } }
  ).cmi;
  return {
    raw: c.core.score.raw,
    status: c.core.lesson_status,
    interactions: Object.values(c.interactions ?? {}) as never,
    suspend: c.suspend_data,
    exit: c.core.exit,
    session: c.core.session_time,
  };
}

/** A student's attempt at exercise `id`, seed `seed`, typed as `text` or given as the right answer. */
function attempt(id: string, seed: number, how: 'right' | 'wrong', attempts = 1): AnswerMessage {
  const ex = findExercise(id) as AnyExercise;
  const data = instance(ex, seed);
  const wrong = ex.mistakes.map((m) => m.wrong(data)).find((w) => w !== null);
  const value = how === 'right' ? ex.accepted(data)[0] : wrong;
  if (value === undefined) throw new Error(`${id} seed ${seed} has no listed wrong answer`);
  const e = evaluate(ex, data, value, 'en');
  if (!e.parsed) throw new Error('did not parse');
  return answerMessage(ex.id, seed, e, { attempts, solved: e.correct, bestScore: e.score });
}

describe('finding the API', () => {
  it('looks up the parent chain at most 7 levels, then the opener', () => {
    const api = lms();
    expect(findScormApi(frames(api, 1).lab as WindowLike)).toBe(api);
    expect(findScormApi(frames(api, FIND_API_MAX_PARENTS).lab as WindowLike)).toBe(api);
    expect(findScormApi(frames(api, FIND_API_MAX_PARENTS + 1).lab as WindowLike)).toBeNull();
    const popup: Win = { parent: null, opener: frames(api, 2).lab };
    expect(findScormApi(popup as WindowLike)).toBe(api);
  });
  it('counts a parent of another origin (access throws) as not found', () => {
    const lab = {
      get parent(): WindowLike {
        throw new DOMException('Blocked a frame', 'SecurityError');
      },
    };
    expect(findScormApi(lab)).toBeNull();
    const client = createScormClient(lab);
    expect(client.start()).toBe('no-lms');
    client.record(attempt('algebra-product', 1, 'right'));
    client.finish();
    expect(client.state).toBe('no-lms');
  });
  it('with no LMS, says so and does nothing', () => {
    const client = createScormClient({ parent: null });
    expect(client.start()).toBe('no-lms');
    expect(client.error).toBeNull();
  });
});

describe('against scorm-again’s Scorm12API', () => {
  it('records each exercise as an interaction, with the score and status the student earned', () => {
    const api = lms();
    const { lab } = frames(api);
    let t = 1_000_000;
    const client = createScormClient(lab as WindowLike, { goal: 4, now: () => t });
    expect(client.start()).toBe('connected');
    expect(api.LMSGetValue('cmi.core.lesson_status')).toBe('incomplete');

    const answers = [
      attempt('algebra-product', 7, 'wrong'),
      attempt('algebra-product', 7, 'right', 2),
      attempt('reflections-make-rotation', 3, 'right'),
      attempt('gimbal-order', 11, 'wrong'),
    ];
    const types = ['fill-in', 'fill-in', 'performance', 'fill-in'] as const;
    answers.forEach((a, i) => client.record(a, types[i]));
    // Three of the four asked-for exercises tried, two solved: 50, not complete yet.
    expect(committed(api)).toMatchObject({ raw: '50', status: 'incomplete' });
    client.record(attempt('slerp-qt', 5, 'right'));
    // Four tried, three solved: 75, complete (no mastery score set by the LMS).
    let c = committed(api);
    expect(c).toMatchObject({ raw: '75', status: 'completed' });
    expect(c.interactions.map((x) => [x.id, x.result])).toEqual([
      ['algebra-product_seed7', 'correct'],
      ['reflections-make-rotation_seed3', 'correct'],
      ['gimbal-order_seed11', 'wrong'],
      ['slerp-qt_seed5', 'correct'],
    ]);
    expect(c.interactions[1].type).toBe('performance');
    expect(c.interactions[0].student_response).toBe(answers[1].response);
    t += 83_500;
    client.finish();
    c = committed(api);
    expect(client.state).toBe('finished');
    // Sent as 0000:01:23.50; scorm-again keeps it in its own normal form.
    expect(c.session).toMatch(/^0{2,4}:01:23\.50?$/);
    expect(c.exit).toBe('');
    expect(api.isTerminated()).toBe(true);
    expect(client.error).toBeNull();
  });

  it('passes and fails by the LMS’s mastery score, and resumes from the suspend data', () => {
    const api = lms({ student_data: { mastery_score: '60' }, launch_data: 'goal=2' });
    const client = createScormClient(frames(api).lab as WindowLike);
    client.start();
    client.record(attempt('double-cover-other', 1, 'wrong'));
    expect(committed(api)).toMatchObject({ raw: '0', status: 'incomplete' });
    client.record(attempt('stereographic-circle', 2, 'wrong'));
    expect(committed(api)).toMatchObject({ raw: '0', status: 'failed' });
    client.record(attempt('stereographic-circle', 2, 'right', 2));
    expect(committed(api)).toMatchObject({ raw: '50', status: 'failed' });
    const suspend = committed(api).suspend;
    client.finish();
    expect(committed(api).exit).toBe('');

    // The next session: the LMS hands back the suspend data; one more right answer passes.
    const next = lms({ student_data: { mastery_score: '60' }, launch_data: 'goal=2', suspend_data: suspend });
    const again = createScormClient(frames(next, 3).lab as WindowLike);
    again.start();
    again.record(attempt('double-cover-other', 1, 'right', 2));
    expect(committed(next)).toMatchObject({ raw: '100', status: 'passed' });
    expect(again.result).toEqual({ raw: 100, status: 'passed' });
  });

  it('keeps suspend data within SCORM 1.2’s 4096 characters', () => {
    const api = lms({ launch_data: 'goal=400' });
    const client = createScormClient(frames(api).lab as WindowLike);
    client.start();
    for (let seed = 0; seed < 150; seed++) client.record(attempt('slerp-flip', seed, 'right'));
    expect(committed(api).suspend.length).toBeLessThanOrEqual(4096);
    expect(committed(api).raw).toBe(String(Math.round((100 * 150) / 400)));
    expect(JSON.parse(committed(api).suspend).v).toBe(1);
  });

  it('says how it would be graded', () => {
    expect(DEFAULT_GOAL).toBe(5);
    expect(interactionTypeOf('scene-state')).toBe('performance');
    expect(interactionTypeOf('choice')).toBe('fill-in');
    expect(timespan(3_723_450)).toBe('0001:02:03.45');
  });
});
