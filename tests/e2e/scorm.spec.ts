/**
 * SCORM 1.2 end to end in a real browser: a host page plays the LMS with scorm-again's runtime as
 * window.API, two frames above a practice SCO (built by Vite from tests/e2e/fixtures/scorm-*.html)
 * that checks typed answers with the practice core and reports them with the SCORM client. The
 * score, status and interactions the runtime records are the ones the student earned, and the SCO
 * finishes when it goes away. Then the real package (scripts/build-scorm.mjs on the offline lab):
 * its manifest and lab, the lab launched by the LMS page with mode=practice.
 */
import { spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, readdirSync, statSync } from 'node:fs';
import { extname, join, relative, resolve } from 'node:path';
import { expect, test, type BrowserContext, type FrameLocator, type Page } from '@playwright/test';
import { strFromU8, unzipSync } from 'fflate';
import { build } from 'vite';

const PORT = process.env.QLAB_PORT ?? '4173';
const OUT = resolve(`test-results/${PORT}/scorm`);
const FIXTURES = resolve('tests/e2e/fixtures');
const OFFLINE = resolve('dist-offline/quaternion-lab.html');
const ORIGIN = 'http://lms.test';
const TYPES: Record<string, string> = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css' };

const files = new Map<string, Buffer>();
function addTree(dir: string, prefix: string): void {
  for (const name of readdirSync(dir)) {
    const p = join(dir, name);
    if (statSync(p).isDirectory()) addTree(p, `${prefix}${name}/`);
    else files.set(`${prefix}${relative(dir, p)}`, readFileSync(p));
  }
}

test.beforeAll(async () => {
  test.setTimeout(180_000);
  await build({
    configFile: false,
    root: FIXTURES,
    base: './',
    logLevel: 'warn',
    build: {
      outDir: join(OUT, 'site'),
      emptyOutDir: true,
      rollupOptions: {
        input: { host: join(FIXTURES, 'scorm-host.html'), sco: join(FIXTURES, 'scorm-sco.html') },
      },
    },
  });
  addTree(join(OUT, 'site'), '');
});

async function serve(context: BrowserContext): Promise<void> {
  await context.route(`${ORIGIN}/**`, (route) => {
    const path = decodeURIComponent(new URL(route.request().url()).pathname.slice(1));
    const body = files.get(path);
    if (!body) return route.fulfill({ status: 404, body: '' });
    return route.fulfill({
      status: 200,
      body,
      contentType: TYPES[extname(path)] ?? 'application/octet-stream',
    });
  });
  await context.route(/^(?!http:\/\/lms\.test\/)(https?|wss?):/, (route) => route.abort());
}

const sco = (page: Page): FrameLocator => page.frameLocator('#player').frameLocator('iframe');
const record = (page: Page) =>
  page.evaluate(() => (window as unknown as { __lms: { record(): Record<string, unknown> } }).__lms.record());

async function answer(page: Page, id: string, seed: number, which: 'right' | 'wrong'): Promise<string> {
  const frame = sco(page);
  const texts = await frame
    .locator('body')
    .evaluate(
      (_b, [i, s]) =>
        (
          window as never as { __sco: { texts(i: string, s: number): { right: string; wrong: string } } }
        ).__sco.texts(i, s),
      [id, seed] as const,
    );
  await frame.locator('#exercise').fill(id);
  await frame.locator('#seed').fill(String(seed));
  await frame.locator('#answer').fill(which === 'right' ? texts.right : texts.wrong);
  await frame.locator('#check').click();
  await expect(frame.locator('#feedback')).toHaveText(new RegExp(`^${which}: `));
  return (await frame.locator('#feedback').textContent()) ?? '';
}

test('the LMS records the score and status the student earned, and the SCO finishes', async ({
  page,
  context,
}) => {
  await serve(context);
  await page.goto(`${ORIGIN}/scorm-host.html?goal=3`);
  await expect(sco(page).locator('#state')).toHaveText('connected');
  expect(await record(page)).toMatchObject({ status: 'incomplete', interactions: [] });

  const feedback = await answer(page, 'algebra-product', 4, 'wrong');
  expect(feedback).toContain('That is qp, not pq');
  await answer(page, 'algebra-product', 4, 'right');
  await answer(page, 'slerp-flip', 9, 'right');
  expect(await record(page)).toMatchObject({ raw: '67', status: 'incomplete' });
  await answer(page, 'double-cover-angle', 2, 'wrong');
  const r = await record(page);
  expect(r).toMatchObject({ raw: '67', status: 'completed', finished: 0 });
  expect(r.interactions).toEqual([
    expect.objectContaining({ id: 'algebra-product_seed4', type: 'fill-in', result: 'correct' }),
    expect.objectContaining({ id: 'slerp-flip_seed9', result: 'correct' }),
    expect.objectContaining({ id: 'double-cover-angle_seed2', result: 'wrong' }),
  ]);

  // The student leaves: the SCO's page goes away and calls LMSFinish.
  await page
    .frameLocator('#player')
    .locator('iframe')
    .evaluate((f: HTMLIFrameElement) => (f.src = 'about:blank'));
  await expect.poll(async () => (await record(page)).finished).toBe(1);
});

test('with a mastery score the LMS records passed', async ({ page, context }) => {
  await serve(context);
  await page.goto(`${ORIGIN}/scorm-host.html?goal=2&mastery=50`);
  await expect(sco(page).locator('#state')).toHaveText('connected');
  await answer(page, 'gimbal-survivor', 1, 'wrong');
  expect(await record(page)).toMatchObject({ raw: '0', status: 'incomplete' });
  await answer(page, 'stereographic-project', 3, 'right');
  expect(await record(page)).toMatchObject({ raw: '50', status: 'passed' });
});

test('opened with no LMS around, the SCO says so and keeps working', async ({ page, context }) => {
  await serve(context);
  await page.goto(`${ORIGIN}/scorm-sco.html`);
  await expect(page.locator('#state')).toHaveText('no-lms');
  await page.locator('#exercise').fill('algebra-inverse');
  await page.locator('#seed').fill('1');
  await page.locator('#answer').fill('1,2');
  await page.locator('#check').click();
  await expect(page.locator('#feedback')).toHaveText('I read 2 numbers; this answer has 4.');
});

test('the package holds a SCORM 1.2 manifest and the lab, which the LMS page launches in practice mode', async ({
  page,
  context,
}) => {
  test.setTimeout(120_000);
  expect(existsSync(OFFLINE), `${OFFLINE} is missing: run \`npm run build:offline\``).toBe(true);
  mkdirSync(OUT, { recursive: true });
  const r = spawnSync(process.execPath, ['scripts/build-scorm.mjs', '--no-build', '--out', OUT], {
    encoding: 'utf8',
  });
  expect(r.status, r.stderr).toBe(0);
  const zip = unzipSync(readFileSync(join(OUT, 'quaternion-lab-practice.zip')));
  const manifest = strFromU8(zip['imsmanifest.xml']);
  const doc = await page.evaluate((xml) => {
    const d = new DOMParser().parseFromString(xml, 'application/xml');
    return {
      error: d.getElementsByTagName('parsererror').length,
      version: d.getElementsByTagName('schemaversion')[0]?.textContent,
      scormtype: d.getElementsByTagName('resource')[0]?.getAttribute('adlcp:scormtype'),
      href: d.getElementsByTagName('resource')[0]?.getAttribute('href'),
      parameters: d.getElementsByTagName('item')[0]?.getAttribute('parameters'),
    };
  }, manifest);
  expect(doc).toEqual({
    error: 0,
    version: '1.2',
    scormtype: 'sco',
    href: 'quaternion-lab.html',
    parameters: '?mode=practice',
  });

  files.set('course/quaternion-lab.html', Buffer.from(zip['quaternion-lab.html']));
  await serve(context);
  await page.goto(
    `${ORIGIN}/scorm-host.html?sco=${encodeURIComponent(`course/${doc.href}${doc.parameters}`)}`,
  );
  await expect(sco(page).locator('html')).toHaveAttribute('data-qlab-ready', /.+/, { timeout: 60_000 });
});
