/** Rate limits for the shell's writes (the URL, the host's notifications). */
/**
 * A trailing-edge throttle: calls `fn` at most once per `intervalMs`, always with the last call.
 *
 * `nowWithinMs` (optional; without it every call waits for a timer): a call that comes when that
 * little or less is left of the interval runs at once, in the caller's task, instead of from a
 * timer. For a caller that paces itself at the same interval on its own clock (a scene's frame
 * loop), its call then lands in the frame it was made in, together with what the caller changed
 * there, instead of in a timer's task later (a second layout and paint of the page). Calls still
 * come at least `intervalMs - nowWithinMs` apart.
 */
export function throttle(
  fn: () => void,
  intervalMs: number,
  nowWithinMs?: number,
): { (): void; flush(): void; cancel(): void } {
  let timer: ReturnType<typeof setTimeout> | null = null;
  let last = -Infinity;
  let pending = false;
  const run = (): void => {
    timer = null;
    pending = false;
    last = Date.now();
    fn();
  };
  const call = (): void => {
    pending = true;
    if (timer !== null) return;
    const wait = Math.max(0, last + intervalMs - Date.now());
    if (nowWithinMs !== undefined && wait <= nowWithinMs) run();
    else timer = setTimeout(run, wait);
  };
  call.flush = (): void => {
    if (timer !== null) clearTimeout(timer);
    if (pending) run();
    else timer = null;
  };
  call.cancel = (): void => {
    if (timer !== null) clearTimeout(timer);
    timer = null;
    pending = false;
  };
  return call;
}
