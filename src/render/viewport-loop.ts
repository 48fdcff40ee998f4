/**
 * The viewport's frame loop: it renders on demand. `requestRender()` asks for one frame (many
 * requests in one task give one frame); `animate(cb)` runs a callback every frame until it returns
 * false, and the loop stops by itself once no callback is left and no frame was asked for. Nothing
 * renders when nothing moves. Also what a lost WebGL context does to it (`handleContextLoss`).
 */

/** Called once per animation frame with the time since the previous frame; return true to go on. */
export type FrameCallback = (dtMs: number, nowMs: number) => boolean;

export interface FrameLoop {
  /** Draws one frame soon (coalesced: many calls in one task give one frame). */
  requestRender(): void;
  /** Runs `cb` every frame until it returns false; the returned function stops it early. */
  animate(cb: FrameCallback): () => void;
  /** Pauses the loop (no frame is drawn); `setPaused(false)` draws again. */
  setPaused(paused: boolean): void;
  /** Gives up the frame asked for, if any (the context is lost); the next request asks again. */
  cancelFrame(): void;
  /** Stops for good: no frame is drawn after this. */
  dispose(): void;
}

/** The longest time step a frame callback is given (a tab in the background comes back at once). */
const MAX_STEP_MS = 100;

/** A frame loop that calls `draw` once per frame, after the frame callbacks. */
export function createFrameLoop(draw: () => void): FrameLoop {
  let paused = false;
  let disposed = false;
  let rafId = 0;
  let lastFrameMs = -1;
  let renderPending = false;
  const frameCallbacks = new Set<FrameCallback>();
  // While a frame is being produced, requestRender() and animate() only mark work to do; the frame
  // asks for the next one once, at its end (two requests in one frame would double the loop).
  let inTick = false;

  function tick(nowMs: number): void {
    rafId = 0;
    if (disposed || paused) return;
    const dtMs = lastFrameMs < 0 ? 0 : Math.min(nowMs - lastFrameMs, MAX_STEP_MS);
    lastFrameMs = nowMs;
    inTick = true;
    try {
      for (const cb of frameCallbacks) if (!cb(dtMs, nowMs)) frameCallbacks.delete(cb);
      renderPending = false;
      draw();
    } finally {
      inTick = false;
    }
    if (disposed || paused) return;
    if (frameCallbacks.size > 0 || renderPending) rafId = requestAnimationFrame(tick);
    else lastFrameMs = -1;
  }

  function schedule(): void {
    if (disposed || paused || inTick || rafId !== 0) return;
    rafId = requestAnimationFrame(tick);
  }

  function cancelFrame(): void {
    if (rafId !== 0) cancelAnimationFrame(rafId);
    rafId = 0;
  }

  function requestRender(): void {
    renderPending = true;
    schedule();
  }

  return {
    requestRender,
    animate(cb) {
      frameCallbacks.add(cb);
      schedule();
      return () => {
        frameCallbacks.delete(cb);
      };
    },
    setPaused(p) {
      if (p === paused) return;
      paused = p;
      if (paused) {
        cancelFrame();
        lastFrameMs = -1;
      } else if (renderPending || frameCallbacks.size > 0) schedule();
      else requestRender();
    },
    cancelFrame,
    dispose() {
      if (disposed) return;
      disposed = true;
      cancelFrame();
      frameCallbacks.clear();
    },
  };
}

/**
 * A lost WebGL context gives up the frame asked for (and lets the browser restore the context);
 * three.js re-initialises its GL state on restore, so the loop only has to draw again. Returns the
 * function that stops listening.
 */
export function handleContextLoss(canvas: HTMLCanvasElement, loop: FrameLoop): () => void {
  const onLost = (e: Event): void => {
    e.preventDefault();
    loop.cancelFrame();
  };
  const onRestored = (): void => loop.requestRender();
  canvas.addEventListener('webglcontextlost', onLost);
  canvas.addEventListener('webglcontextrestored', onRestored);
  return () => {
    canvas.removeEventListener('webglcontextlost', onLost);
    canvas.removeEventListener('webglcontextrestored', onRestored);
  };
}
