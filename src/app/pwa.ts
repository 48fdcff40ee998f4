/**
 * The installable, offline lab: registers the service worker that the build
 * generates (`sw.js`, vite.config.ts), once the first scene is on screen. main.ts imports this module
 * lazily, 2 s after the first frame (the `qlab-ready` mark), so neither this module nor the precache's
 * download competes with the first load.
 *
 * - From `file://` (the offline single file) nothing is registered: there is no worker to register.
 * - In an embed (`embed=1`, or the page is inside a frame) nothing is registered, and the browser's
 *   install prompt is refused: a figure in course notes never offers to install itself.
 * - On the hosted page the browser does its normal thing: no prompt of ours, no reload. An update
 *   installs in the background and waits; it takes over when the lab is next opened.
 */

/** How long to wait for the first scene before registering anyway (a scene that failed to load). */
const READY_TIMEOUT_MS = 10_000;

function isEmbedded(): boolean {
  if (window.parent !== window) return true;
  if (document.documentElement.classList.contains('is-embed')) return true;
  const v = new URLSearchParams(location.search).get('embed');
  return v === '1' || v === 'true';
}

/** Resolves once the shell marks its first frame (`<html data-qlab-ready>`), or after a while. */
function firstFrame(): Promise<void> {
  const html = document.documentElement;
  if (html.dataset.qlabReady) return Promise.resolve();
  return new Promise((resolve) => {
    const done = (): void => {
      observer.disconnect();
      clearTimeout(timer);
      resolve();
    };
    const observer = new MutationObserver(() => {
      if (html.dataset.qlabReady) done();
    });
    observer.observe(html, { attributes: true, attributeFilter: ['data-qlab-ready'] });
    const timer = setTimeout(done, READY_TIMEOUT_MS);
  });
}

/** What startPwa did: also written to `<html data-qlab-pwa>`, for the browser tests and a console. */
export type PwaOutcome = 'registered' | 'embed' | 'file' | 'unsupported' | 'failed';

export async function startPwa(): Promise<PwaOutcome> {
  const outcome = await start();
  document.documentElement.dataset.qlabPwa = outcome;
  return outcome;
}

async function start(): Promise<PwaOutcome> {
  if (isEmbedded()) {
    window.addEventListener('beforeinstallprompt', (e) => e.preventDefault());
    return 'embed';
  }
  if (location.protocol === 'file:') return 'file';
  if (import.meta.env.DEV) return 'unsupported';
  if (!('serviceWorker' in navigator) || !window.isSecureContext) return 'unsupported';
  await firstFrame();
  try {
    // Relative to the page, like every asset of the build (base './'): the lab works in any folder.
    await navigator.serviceWorker.register(new URL('sw.js', location.href), { scope: './' });
    return 'registered';
  } catch {
    // No worker (a dev server, a host that refuses it): the lab works as before, online.
    return 'failed';
  }
}
