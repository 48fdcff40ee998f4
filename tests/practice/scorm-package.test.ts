/**
 * The SCORM 1.2 package (scripts/build-scorm.mjs, run here on a stand-in lab so no build is
 * needed): a zip with imsmanifest.xml at its root and the lab beside it; the manifest is
 * well-formed XML with the names SCORM 1.2 LMSs look for (IMS CP 1.1.2 and ADL's adlcp 1.2
 * namespaces, schema "ADL SCORM" 1.2, one SCO launching the lab with mode=practice, the course's
 * goal as launch data); the same lab gives the same zip; bad options are refused.
 */
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { strFromU8, unzipSync } from 'fflate';
import { describe, expect, it } from 'vitest';

const SCRIPT = resolve(__dirname, '../../scripts/build-scorm.mjs');

function build(...args: string[]): { status: number | null; out: string; zip: Record<string, Uint8Array> } {
  const dir = mkdtempSync(join(tmpdir(), 'qlab-scorm-'));
  const lab = join(dir, 'lab.html');
  writeFileSync(lab, '<!doctype html><title>lab</title><p>stand-in lab');
  const out = join(dir, 'out');
  const r = spawnSync(process.execPath, [SCRIPT, '--no-build', '--lab', lab, '--out', out, ...args], {
    encoding: 'utf8',
  });
  let zip: Record<string, Uint8Array> = {};
  try {
    zip = unzipSync(readFileSync(join(out, 'quaternion-lab-practice.zip')));
  } catch {
    // no zip: the caller checks the status
  }
  return { status: r.status, out: r.stdout + r.stderr, zip };
}

interface El {
  name: string;
  attrs: Record<string, string>;
  children: El[];
  text: string;
}

/** A strict little XML reader: one root, balanced tags, quoted attributes, known entities only. */
function parseXml(src: string): El {
  let i = 0;
  const fail = (why: string): never => {
    throw new Error(`not well-formed at ${i}: ${why}`);
  };
  const text = (s: string): string => {
    if (/&(?!(lt|gt|amp|quot|apos|#\d+);)/.test(s)) fail('a bare &');
    if (/</.test(s)) fail('a < in text');
    return s;
  };
  if (src.startsWith('<?xml')) i = src.indexOf('?>') + 2;
  const ws = (): void => {
    while (/\s/.test(src[i] ?? '')) i++;
  };
  const element = (): El => {
    if (src[i] !== '<') fail('expected <');
    i++;
    const name = /^[A-Za-z_][\w:.-]*/.exec(src.slice(i))?.[0] ?? fail('a tag name');
    i += name.length;
    const attrs: Record<string, string> = {};
    for (;;) {
      ws();
      if (src.startsWith('/>', i)) {
        i += 2;
        return { name, attrs, children: [], text: '' };
      }
      if (src[i] === '>') {
        i++;
        break;
      }
      const m = /^([A-Za-z_][\w:.-]*)="([^"]*)"/.exec(src.slice(i)) ?? fail('an attribute name="value"');
      if (m[1] in attrs) fail(`attribute ${m[1]} twice`);
      attrs[m[1]] = text(m[2]);
      i += m[0].length;
    }
    const children: El[] = [];
    let content = '';
    for (;;) {
      const next = src.indexOf('<', i);
      if (next < 0) fail(`${name} is never closed`);
      content += text(src.slice(i, next));
      i = next;
      if (src.startsWith(`</${name}>`, i)) {
        i += name.length + 3;
        return { name, attrs, children, text: content.trim() };
      }
      if (src.startsWith('</', i)) fail(`</…> closes something other than ${name}`);
      children.push(element());
    }
  };
  ws();
  const root = element();
  ws();
  if (i !== src.length) fail('content after the root element');
  return root;
}
const find = (el: El, name: string): El[] =>
  el.children.flatMap((c) => (c.name === name ? [c, ...find(c, name)] : find(c, name)));

describe('the SCORM 1.2 package', () => {
  it('holds imsmanifest.xml and the lab, and the manifest names what SCORM 1.2 LMSs need', () => {
    const { status, zip, out } = build('--goal', '6');
    expect(status, out).toBe(0);
    expect(Object.keys(zip).sort()).toEqual(['imsmanifest.xml', 'quaternion-lab.html']);
    expect(strFromU8(zip['quaternion-lab.html'])).toContain('stand-in lab');
    const m = parseXml(strFromU8(zip['imsmanifest.xml']));
    expect(m.name).toBe('manifest');
    expect(m.attrs.xmlns).toBe('http://www.imsproject.org/xsd/imscp_rootv1p1p2');
    expect(m.attrs['xmlns:adlcp']).toBe('http://www.adlnet.org/xsd/adlcp_rootv1p2');
    expect(m.attrs['xsi:schemaLocation']).toContain('adlcp_rootv1p2.xsd');
    expect(m.attrs.identifier).toMatch(/^[\w-]+$/);
    expect(find(m, 'schema')[0].text).toBe('ADL SCORM');
    expect(find(m, 'schemaversion')[0].text).toBe('1.2');
    const orgs = find(m, 'organizations')[0];
    const org = find(orgs, 'organization');
    expect(org).toHaveLength(1);
    expect(orgs.attrs.default).toBe(org[0].attrs.identifier);
    const items = find(org[0], 'item');
    expect(items).toHaveLength(1);
    expect(items[0].attrs.parameters).toBe('?mode=practice');
    expect(find(items[0], 'adlcp:datafromlms')[0].text).toBe('goal=6');
    expect(find(items[0], 'adlcp:masteryscore')).toHaveLength(0);
    const res = find(m, 'resource');
    expect(res).toHaveLength(1);
    expect(res[0].attrs).toMatchObject({
      identifier: items[0].attrs.identifierref,
      type: 'webcontent',
      'adlcp:scormtype': 'sco',
      href: 'quaternion-lab.html',
    });
    expect(find(res[0], 'file').map((f) => f.attrs.href)).toEqual(['quaternion-lab.html']);
  });

  it('writes a mastery score when asked, and the same zip for the same lab', () => {
    const a = build('--mastery', '70');
    const b = build('--mastery', '70');
    expect(find(parseXml(strFromU8(a.zip['imsmanifest.xml'])), 'adlcp:masteryscore')[0].text).toBe('70');
    expect(Buffer.from(a.zip['imsmanifest.xml']).equals(Buffer.from(b.zip['imsmanifest.xml']))).toBe(true);
  });

  it('refuses bad options with a clear message', () => {
    expect(build('--goal', '0')).toMatchObject({ status: 1 });
    expect(build('--mastery', '120').out).toMatch(/--mastery must be a number in \[0, 100\]/);
  });

  it('the XML reader is strict', () => {
    expect(() => parseXml('<a><b></a>')).toThrow(/not well-formed/);
    expect(() => parseXml('<a x=1/>')).toThrow(/not well-formed/);
    expect(() => parseXml('<a>&</a>')).toThrow(/not well-formed/);
    expect(parseXml('<a x="1"><b/>t</a>')).toMatchObject({ name: 'a', attrs: { x: '1' }, text: 't' });
  });
});
