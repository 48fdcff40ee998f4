/**
 * The SCORM client on the page: the page's own window as the place to look for the LMS's API, and
 * LMSFinish when the page goes away (pagehide, with beforeunload as a fallback; once). Returns the
 * client; with no LMS it is in the state 'no-lms' and every call is a no-op.
 */
import { createScormClient, type ScormClient, type ScormOptions, type WindowLike } from './scorm';

export function startScorm(options: ScormOptions = {}): ScormClient {
  const client = createScormClient(window as unknown as WindowLike, options);
  if (client.start() !== 'connected') return client;
  const end = (): void => {
    window.removeEventListener('pagehide', end);
    window.removeEventListener('beforeunload', end);
    client.finish();
  };
  window.addEventListener('pagehide', end);
  window.addEventListener('beforeunload', end);
  return client;
}
