/**
 * The viewport's framing: the camera looks at a box's centre from the distance where the box's
 * bounding sphere fills a share of the view's shorter side (framing.ts), at once or gliding there
 * (the kit's smoothstep over `durationMs`, on the frame loop). The reader's own orbit ends a glide.
 */
import * as THREE from 'three';
import type { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { smoothstep } from '../kit/ease';
import { boundingSphere, fitDistance, FRAME_FILL, type Box3Like } from './framing';
import type { FrameCallback, FrameLoop } from './viewport-loop';

export interface FrameOptions {
  /** Share of the view's shorter side the box's bounding sphere fills (default 0.8). */
  readonly fill?: number;
  /** Glide there over `durationMs` (default: jump). Pass false under reduced motion. */
  readonly animate?: boolean;
  readonly durationMs?: number;
  /** Look from this direction (towards the box's centre); default: the current one. */
  readonly direction?: readonly [number, number, number];
}

export interface FramingGlide {
  /** Frames `box` (see the file's comment), animated or at once. */
  frameBox(box: Box3Like, options?: FrameOptions): void;
  /** Stops a glide in progress where it is. */
  cancel(): void;
}

/** How long a glide takes when `durationMs` is not given. */
const GLIDE_MS = 600;

export function createFramingGlide(
  camera: THREE.PerspectiveCamera,
  controls: OrbitControls,
  host: HTMLElement,
  loop: FrameLoop,
): FramingGlide {
  const from = new THREE.Vector3();
  const fromTarget = new THREE.Vector3();
  const to = new THREE.Vector3();
  const toTarget = new THREE.Vector3();
  const dir = new THREE.Vector3();
  let glide: { elapsedMs: number; durationMs: number } | null = null;
  let stopGlide: (() => void) | null = null;

  function cancel(): void {
    stopGlide?.();
    stopGlide = null;
    glide = null;
  }

  function apply(u: number): void {
    const s = smoothstep(u);
    camera.position.lerpVectors(from, to, s);
    controls.target.lerpVectors(fromTarget, toTarget, s);
    controls.update();
  }

  const step: FrameCallback = (dtMs) => {
    if (!glide) return false;
    glide.elapsedMs += dtMs;
    const u = Math.min(1, glide.elapsedMs / glide.durationMs);
    apply(u);
    if (u >= 1) {
      glide = null;
      return false;
    }
    return true;
  };

  function frameBox(box: Box3Like, opts: FrameOptions = {}): void {
    const { centre, radius } = boundingSphere(box);
    const w = Math.max(1, host.clientWidth);
    const h = Math.max(1, host.clientHeight);
    const d = fitDistance(radius, camera.fov, w / h, opts.fill ?? FRAME_FILL);
    if (opts.direction) dir.set(opts.direction[0], opts.direction[1], opts.direction[2]);
    else dir.subVectors(camera.position, controls.target);
    if (dir.lengthSq() < 1e-12) dir.set(1, 1, 1);
    dir.normalize();
    toTarget.set(centre[0], centre[1], centre[2]);
    to.copy(toTarget).addScaledVector(dir, d);
    cancel();
    from.copy(camera.position);
    fromTarget.copy(controls.target);
    const durationMs = opts.durationMs ?? GLIDE_MS;
    if (!opts.animate || durationMs <= 0) {
      apply(1);
      loop.requestRender();
      return;
    }
    glide = { elapsedMs: 0, durationMs };
    stopGlide = loop.animate(step);
  }
  controls.addEventListener('start', cancel);

  return { frameBox, cancel };
}
