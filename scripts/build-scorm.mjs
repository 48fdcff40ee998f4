// `npm run build:scorm`: the practice lab as a SCORM 1.2 package for an LMS (Moodle, Canvas, ...):
// builds the offline single-file lab (`npm run build:offline` -> dist-offline/quaternion-lab.html)
// and writes dist-scorm/quaternion-lab-practice.zip with an imsmanifest.xml (IMS Content
// Packaging 1.1.2 with ADL's SCORM 1.2 extensions: one organization, one item, one SCO that
// launches the lab with `?mode=practice`) and the lab itself. The lab finds the LMS's API and
// reports the score and status (src/practice/scorm.ts).
//
//   node scripts/build-scorm.mjs [--no-build] [--lab FILE] [--out DIR] [--goal N] [--mastery N]
//
// --goal N: how many exercises the course asks for (cmi.launch_data `goal=N`, default 5);
// --mastery N: the mastery score 0-100 (adlcp:masteryscore: passed/failed instead of completed).
// A score computed in the browser can be forged: SCORM is for practice credit.
import { spawnSync } from 'node:child_process';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { strToU8, zipSync } from 'fflate';

const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '..');
export const LAB_NAME = 'quaternion-lab.html';
export const ZIP_NAME = 'quaternion-lab-practice.zip';

/** Text for XML content and attribute values. */
function xml(s) {
  return String(s).replace(
    /[<>&"']/g,
    (c) => ({ '<': '&lt;', '>': '&gt;', '&': '&amp;', '"': '&quot;', "'": '&apos;' })[c],
  );
}

/**
 * The SCORM 1.2 manifest.
 * @param {{ title: string, version: string, goal?: number, mastery?: number | null }} o
 */
export function manifestXml({ title, version, goal = 5, mastery = null }) {
  const masteryLine =
    mastery === null || mastery === undefined
      ? ''
      : `\n        <adlcp:masteryscore>${Number(mastery)}</adlcp:masteryscore>`;
  return `<?xml version="1.0" encoding="UTF-8"?>
<manifest identifier="quaternion-lab-practice" version="${xml(version)}"
  xmlns="http://www.imsproject.org/xsd/imscp_rootv1p1p2"
  xmlns:adlcp="http://www.adlnet.org/xsd/adlcp_rootv1p2"
  xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
  xsi:schemaLocation="http://www.imsproject.org/xsd/imscp_rootv1p1p2 imscp_rootv1p1p2.xsd http://www.imsglobal.org/xsd/imsmd_rootv1p2p1 imsmd_rootv1p2p1.xsd http://www.adlnet.org/xsd/adlcp_rootv1p2 adlcp_rootv1p2.xsd">
  <metadata>
    <schema>ADL SCORM</schema>
    <schemaversion>1.2</schemaversion>
  </metadata>
  <organizations default="qlab-org">
    <organization identifier="qlab-org">
      <title>${xml(title)}</title>
      <item identifier="qlab-item" identifierref="qlab-sco" isvisible="true" parameters="?mode=practice">
        <title>${xml(title)}</title>${masteryLine}
        <adlcp:datafromlms>goal=${Number(goal)}</adlcp:datafromlms>
      </item>
    </organization>
  </organizations>
  <resources>
    <resource identifier="qlab-sco" type="webcontent" adlcp:scormtype="sco" href="${LAB_NAME}">
      <file href="${LAB_NAME}"/>
    </resource>
  </resources>
</manifest>
`;
}

function option(args, name, fallback) {
  const i = args.indexOf(name);
  return i >= 0 && args[i + 1] !== undefined ? args[i + 1] : fallback;
}

function main(args) {
  const lab = resolve(option(args, '--lab', join(ROOT, 'dist-offline', LAB_NAME)));
  const out = resolve(option(args, '--out', join(ROOT, 'dist-scorm')));
  const goal = Number(option(args, '--goal', '5'));
  const masteryArg = option(args, '--mastery', null);
  const mastery = masteryArg === null ? null : Number(masteryArg);
  if (!Number.isInteger(goal) || goal < 1 || goal > 999)
    throw new RangeError('--goal must be an integer in [1, 999]');
  if (mastery !== null && !(Number.isFinite(mastery) && mastery >= 0 && mastery <= 100))
    throw new RangeError('--mastery must be a number in [0, 100]');
  if (!args.includes('--no-build')) {
    const r = spawnSync(
      'npx',
      ['vite', 'build', '--config', 'vite.offline.config.ts', '--logLevel', 'warn'],
      {
        cwd: ROOT,
        stdio: 'inherit',
      },
    );
    if (r.status !== 0) process.exit(r.status ?? 1);
  }
  const pkg = JSON.parse(readFileSync(join(ROOT, 'package.json'), 'utf8'));
  const manifest = manifestXml({ title: 'Quaternion Lab: practice', version: pkg.version, goal, mastery });
  // Fixed dates, so that the same lab always gives the same zip.
  const mtime = new Date('2020-01-01T00:00:00Z');
  const zip = zipSync(
    { 'imsmanifest.xml': [strToU8(manifest), { mtime }], [LAB_NAME]: [readFileSync(lab), { mtime }] },
    { level: 9 },
  );
  mkdirSync(out, { recursive: true });
  const file = join(out, ZIP_NAME);
  writeFileSync(file, zip);
  console.log(`SCORM 1.2 package: ${file}, ${(zip.byteLength / 1024 / 1024).toFixed(2)} MiB`);
}

if (process.argv[1] && import.meta.url === pathToFileURL(resolve(process.argv[1])).href)
  main(process.argv.slice(2));
