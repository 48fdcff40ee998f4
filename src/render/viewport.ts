/**
 * The three.js side of every scene: one renderer, camera, lights and OrbitControls in a host element,
 * rendering on demand. A scene asks for a frame with `requestRender()`, or runs an animation with
 * `animate(cb)`, whose loop stops by itself once every callback returns false (viewport-loop.ts).
 * Nothing renders when nothing moves. The viewport follows its host's size (ResizeObserver), frames
 * a box (viewport-glide.ts), survives a lost WebGL context (it draws again on
 * `webglcontextrestored`) and lets go of everything in `dispose()`.
 */
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { THEME_VIEW, type ThemeName } from './colors';
import { applyThemeShades } from './theme-shades';
import { updateOnlyWhenMoved } from './camera-matrices';
import { drawWithoutCulling } from './culling';
import { disposeObject } from './dispose';
import type { Box3Like } from './framing';
import { addViewLights } from './lights';
import { createFramingGlide, type FrameOptions } from './viewport-glide';
import { createFrameLoop, handleContextLoss, type FrameCallback } from './viewport-loop';

export type { FrameCallback } from './viewport-loop';
export type { FrameOptions } from './viewport-glide';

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

/** The renderer, its canvas in `host` (an image the keyboard can reach). */
function createRenderer(host: HTMLElement): THREE.WebGLRenderer {
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: false });
  renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
  const canvas = renderer.domElement;
  canvas.classList.add('qlab-canvas');
  canvas.setAttribute('role', 'img');
  canvas.tabIndex = 0;
  host.appendChild(canvas);
  return renderer;
}

/** The camera at `position` looking at the origin, the lecture's k (z) up. */
function createCamera(options: ViewportOptions): THREE.PerspectiveCamera {
  const camera = updateOnlyWhenMoved(new THREE.PerspectiveCamera(options.fovDeg ?? 45, 1, 0.05, 500));
  const [cx, cy, cz] = options.cameraPosition ?? [4.5, 3.2, 5.5];
  camera.position.set(cx, cy, cz);
  // The lecture's axes: k (z) up, as in a right-handed math drawing.
  camera.up.set(0, 0, 1);
  camera.lookAt(0, 0, 0);
  return camera;
}

export function createViewport(host: HTMLElement, options: ViewportOptions = {}): Viewport {
  const renderer = createRenderer(host);
  const canvas = renderer.domElement;
  const scene = new THREE.Scene();
  const camera = createCamera(options);
  addViewLights(scene);

  // The theme the token-coloured materials are shaded for (render/theme-shades.ts), before each draw.
  let theme: ThemeName = options.theme ?? 'light';
  let frameCount = 0;
  let disposed = false;
  const afterRender = new Set<() => void>();
  function draw(): void {
    applyThemeShades(scene, theme);
    drawWithoutCulling(scene);
    renderer.render(scene, camera);
    frameCount++;
    for (const cb of afterRender) cb();
  }
  const loop = createFrameLoop(draw);
  const requestRender = loop.requestRender;

  const controls = new OrbitControls(camera, canvas);
  controls.enableDamping = false;
  controls.enableZoom = options.wheelZoom ?? true;
  controls.addEventListener('change', () => requestRender());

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
  const stopContextWatch = handleContextLoss(canvas, loop);
  const glide = createFramingGlide(camera, controls, host, loop);

  function setTheme(next: ThemeName): void {
    theme = next;
    scene.background = new THREE.Color(THEME_VIEW[next].background);
    requestRender();
  }
  setTheme(theme);
  resize();

  return {
    renderer,
    scene,
    camera,
    controls,
    canvas,
    host,
    requestRender,
    animate: loop.animate,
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
    setPaused: loop.setPaused,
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
      glide.cancel();
      camera.position.set(view.position[0], view.position[1], view.position[2]);
      controls.target.set(view.target[0], view.target[1], view.target[2]);
      controls.update();
      requestRender();
    },
    frameBox: glide.frameBox,
    snapshot() {
      draw();
      return canvas.toDataURL('image/png');
    },
    dispose() {
      if (disposed) return;
      disposed = true;
      loop.dispose();
      afterRender.clear();
      resizeObserver.disconnect();
      stopContextWatch();
      controls.dispose();
      disposeObject(scene);
      renderer.dispose();
      renderer.forceContextLoss();
      canvas.remove();
    },
  };
}
