/**
 * The three.js side of every scene: one renderer, camera, lights and OrbitControls in a host element,
 * rendering on demand. A scene asks for a frame with `requestRender()`, or runs an animation with
 * `animate(cb)`, whose loop stops by itself once every callback returns false. Nothing renders when
 * nothing moves. The viewport follows its host's size (ResizeObserver), survives a lost WebGL context
 * (it draws again on `webglcontextrestored`) and lets go of everything in `dispose()`.
 */
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { smoothstep } from '../kit/ease';
import { THEME_VIEW, type ThemeName } from './colors';
import { applyThemeShades } from './theme-shades';
import { updateOnlyWhenMoved } from './camera-matrices';
import { drawWithoutCulling } from './culling';
import { disposeObject } from './dispose';
import { boundingSphere, fitDistance, FRAME_FILL, type Box3Like } from './framing';

/** Called once per animation frame with the time since the previous frame; return true to go on. */
export type FrameCallback = (dtMs: number, nowMs: number) => boolean;

export interface ViewportOptions {
  /** Where the camera starts; it looks at the origin. */
  cameraPosition?: readonly [number, number, number];
  fovDeg?: number;
  theme?: ThemeName;
  /** When false, the wheel does not zoom (embeds until the reader clicks into the view). */
  wheelZoom?: boolean;
}

/** Where the camera is and what it looks at: what `getView` returns and `setView` restores. */
export interface ViewState {
  readonly position: readonly [number, number, number];
  readonly target: readonly [number, number, number];
}

export interface FrameOptions {
  /** Share of the view's shorter side the box's bounding sphere fills (default 0.8). */
  readonly fill?: number;
  /** Glide there over `durationMs` (default: jump). Pass false under reduced motion. */
  readonly animate?: boolean;
  readonly durationMs?: number;
  /** Look from this direction (towards the box's centre); default: the current one. */
  readonly direction?: readonly [number, number, number];
}

export interface Viewport {
  readonly renderer: THREE.WebGLRenderer;
  readonly scene: THREE.Scene;
  readonly camera: THREE.PerspectiveCamera;
  readonly controls: OrbitControls;
  readonly canvas: HTMLCanvasElement;
  /** The host element the canvas lives in. */
  readonly host: HTMLElement;
  /** Draws one frame soon (coalesced: many calls in one task give one frame). */
  requestRender(): void;
  /** Runs `cb` every frame until it returns false; the returned function stops it early. */
  animate(cb: FrameCallback): () => void;
  /** Called after each render (for overlays that follow the camera, such as CSS2D labels). */
  onAfterRender(cb: () => void): () => void;
  setTheme(theme: ThemeName): void;
  setWheelZoom(enabled: boolean): void;
  /** Pauses rendering (hidden or off-screen); `setPaused(false)` draws again. */
  setPaused(paused: boolean): void;
  /** Number of frames drawn so far (tests and benchmarks read it). */
  readonly frameCount: number;
  /** The camera's position and orbit target now. */
  getView(): ViewState;
  /** Puts the camera at `view` (and stops a framing glide in progress). */
  setView(view: ViewState): void;
  /**
   * Frames a box: the camera looks at its centre from the current direction (or `direction`), at the
   * distance where its bounding sphere fills `fill` of the shorter side; animated or at once.
   */
  frameBox(box: Box3Like, options?: FrameOptions): void;
  /** The view as it is now, as a PNG data: URL (drawn and read in one task: no kept buffer needed). */
  snapshot(): string;
  dispose(): void;
}

/** True when this browser can create a WebGL2 context. */
export function webglAvailable(): boolean {
  try {
    const c = document.createElement('canvas');
    const gl = c.getContext('webgl2');
    const ok = gl !== null;
    gl?.getExtension('WEBGL_lose_context')?.loseContext();
    return ok;
  } catch {
    return false;
  }
}

export function createViewport(host: HTMLElement, options: ViewportOptions = {}): Viewport {
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: false });
  renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
  const canvas = renderer.domElement;
  canvas.classList.add('qlab-canvas');
  canvas.setAttribute('role', 'img');
  canvas.tabIndex = 0;
  host.appendChild(canvas);

  const scene = new THREE.Scene();
  const camera = updateOnlyWhenMoved(new THREE.PerspectiveCamera(options.fovDeg ?? 45, 1, 0.05, 500));
  const [cx, cy, cz] = options.cameraPosition ?? [4.5, 3.2, 5.5];
  camera.position.set(cx, cy, cz);
  // The lecture's axes: k (z) up, as in a right-handed math drawing.
  camera.up.set(0, 0, 1);
  camera.lookAt(0, 0, 0);

  scene.add(new THREE.HemisphereLight(0xffffff, 0x444444, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 2.2);
  sun.position.set(3, -2, 6);
  scene.add(sun);
  const fill = new THREE.DirectionalLight(0xffffff, 0.6);
  fill.position.set(-4, 3, -2);
  scene.add(fill);

  const controls = new OrbitControls(camera, canvas);
  controls.enableDamping = false;
  controls.enableZoom = options.wheelZoom ?? true;
  controls.addEventListener('change', () => requestRender());

  let paused = false;
  let disposed = false;
  let rafId = 0;
  let lastFrameMs = -1;
  let frameCount = 0;
  let renderPending = false;
  const frameCallbacks = new Set<FrameCallback>();
  const afterRender = new Set<() => void>();

  function draw(): void {
    applyThemeShades(scene, theme);
    drawWithoutCulling(scene);
    renderer.render(scene, camera);
    frameCount++;
    for (const cb of afterRender) cb();
  }

  // While a frame is being produced, requestRender() and animate() only mark work to do; the frame
  // asks for the next one once, at its end (two requests in one frame would double the loop).
  let inTick = false;

  function tick(nowMs: number): void {
    rafId = 0;
    if (disposed || paused) return;
    const dtMs = lastFrameMs < 0 ? 0 : Math.min(nowMs - lastFrameMs, 100);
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

  function requestRender(): void {
    renderPending = true;
    schedule();
  }

  function resize(): void {
    const w = Math.max(1, host.clientWidth);
    const h = Math.max(1, host.clientHeight);
    renderer.setSize(w, h, false);
    canvas.style.width = '100%';
    canvas.style.height = '100%';
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    requestRender();
  }
  const resizeObserver = new ResizeObserver(resize);
  resizeObserver.observe(host);

  const onLost = (e: Event): void => {
    e.preventDefault();
    if (rafId !== 0) cancelAnimationFrame(rafId);
    rafId = 0;
  };
  // three.js re-initialises its GL state on restore; we only have to draw again.
  const onRestored = (): void => requestRender();
  canvas.addEventListener('webglcontextlost', onLost);
  canvas.addEventListener('webglcontextrestored', onRestored);

  // ---------- Framing ----------
  const _from = new THREE.Vector3();
  const _fromTarget = new THREE.Vector3();
  const _to = new THREE.Vector3();
  const _toTarget = new THREE.Vector3();
  const _dir = new THREE.Vector3();
  let glide: { elapsedMs: number; durationMs: number } | null = null;
  let stopGlide: (() => void) | null = null;

  function cancelGlide(): void {
    stopGlide?.();
    stopGlide = null;
    glide = null;
  }

  function applyGlide(u: number): void {
    const s = smoothstep(u);
    camera.position.lerpVectors(_from, _to, s);
    controls.target.lerpVectors(_fromTarget, _toTarget, s);
    controls.update();
  }

  function frameBox(box: Box3Like, opts: FrameOptions = {}): void {
    const { centre, radius } = boundingSphere(box);
    const w = Math.max(1, host.clientWidth);
    const h = Math.max(1, host.clientHeight);
    const d = fitDistance(radius, camera.fov, w / h, opts.fill ?? FRAME_FILL);
    if (opts.direction) _dir.set(opts.direction[0], opts.direction[1], opts.direction[2]);
    else _dir.subVectors(camera.position, controls.target);
    if (_dir.lengthSq() < 1e-12) _dir.set(1, 1, 1);
    _dir.normalize();
    _toTarget.set(centre[0], centre[1], centre[2]);
    _to.copy(_toTarget).addScaledVector(_dir, d);
    cancelGlide();
    _from.copy(camera.position);
    _fromTarget.copy(controls.target);
    const durationMs = opts.durationMs ?? 600;
    if (!opts.animate || durationMs <= 0) {
      applyGlide(1);
      requestRender();
      return;
    }
    glide = { elapsedMs: 0, durationMs };
    const step: FrameCallback = (dtMs) => {
      if (!glide) return false;
      glide.elapsedMs += dtMs;
      const u = Math.min(1, glide.elapsedMs / glide.durationMs);
      applyGlide(u);
      if (u >= 1) {
        glide = null;
        return false;
      }
      return true;
    };
    frameCallbacks.add(step);
    stopGlide = () => frameCallbacks.delete(step);
    schedule();
  }
  // The reader's own orbit ends a glide.
  controls.addEventListener('start', cancelGlide);

  // The theme the token-coloured materials are shaded for (render/theme-shades.ts), before each draw.
  let theme: ThemeName = options.theme ?? 'light';
  function setTheme(next: ThemeName): void {
    theme = next;
    scene.background = new THREE.Color(THEME_VIEW[next].background);
    requestRender();
  }
  setTheme(options.theme ?? 'light');
  resize();

  return {
    renderer,
    scene,
    camera,
    controls,
    canvas,
    host,
    requestRender,
    animate(cb) {
      frameCallbacks.add(cb);
      schedule();
      return () => {
        frameCallbacks.delete(cb);
      };
    },
    onAfterRender(cb) {
      afterRender.add(cb);
      return () => {
        afterRender.delete(cb);
      };
    },
    setTheme,
    setWheelZoom(enabled) {
      controls.enableZoom = enabled;
    },
    setPaused(p) {
      if (p === paused) return;
      paused = p;
      if (paused) {
        if (rafId !== 0) cancelAnimationFrame(rafId);
        rafId = 0;
        lastFrameMs = -1;
      } else if (renderPending || frameCallbacks.size > 0) schedule();
      else requestRender();
    },
    get frameCount() {
      return frameCount;
    },
    getView() {
      return {
        position: [camera.position.x, camera.position.y, camera.position.z],
        target: [controls.target.x, controls.target.y, controls.target.z],
      };
    },
    setView(view) {
      cancelGlide();
      camera.position.set(view.position[0], view.position[1], view.position[2]);
      controls.target.set(view.target[0], view.target[1], view.target[2]);
      controls.update();
      requestRender();
    },
    frameBox,
    snapshot() {
      draw();
      return canvas.toDataURL('image/png');
    },
    dispose() {
      if (disposed) return;
      disposed = true;
      if (rafId !== 0) cancelAnimationFrame(rafId);
      frameCallbacks.clear();
      afterRender.clear();
      resizeObserver.disconnect();
      canvas.removeEventListener('webglcontextlost', onLost);
      canvas.removeEventListener('webglcontextrestored', onRestored);
      controls.dispose();
      disposeObject(scene);
      renderer.dispose();
      renderer.forceContextLoss();
      canvas.remove();
    },
  };
}
