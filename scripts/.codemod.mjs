// one-off: rewrite relative imports after moving files. args: old=new pairs (paths from repo root, no ext)
import fs from 'fs'; import path from 'path';
const ROOT = process.cwd();
const moves = new Map(process.argv.slice(2).map(a => a.split('=').map(p => path.resolve(ROOT, p))));
function walk(d){let o=[];for(const n of fs.readdirSync(d)){if(n==='node_modules'||n.startsWith('.')||n==='dist')continue;const p=path.join(d,n);if(fs.statSync(p).isDirectory())o.push(...walk(p));else if(/\.(ts|mjs|js)$/.test(p))o.push(p);}return o;}
const files = ['src','tests','bench','scripts'].flatMap(d=>walk(path.join(ROOT,d))).concat(['vite.config.ts','vite.offline.config.ts','playwright.config.ts'].map(f=>path.join(ROOT,f)).filter(fs.existsSync));
// reverse: where does a file live now, and where did it live before?
const newToOld = new Map([...moves].map(([o,n])=>[n,o]));
let changed=0;
for (const f of files) {
  const src = fs.readFileSync(f,'utf8');
  const oldDir = path.dirname(newToOld.get(f.replace(/\.(ts|mjs|js|css)$/,'')) ?? f);
  const newDir = path.dirname(f);
  const out = src.replace(/(from\s+|import\s*\(\s*|import\s+)(['"])(\.{1,2}\/[^'"]+)\2/g, (m, pre, q, spec) => {
    const extM = spec.match(/\.(ts|js|css|json)$/); const ext = extM ? extM[0] : '';
    const base = ext ? spec.slice(0, -ext.length) : spec;
    let target = path.resolve(oldDir, base);
    if (moves.has(target)) target = moves.get(target);
    let rel = path.relative(newDir, target).split(path.sep).join('/');
    if (!rel.startsWith('.')) rel = './' + rel;
    const res = rel + ext;
    return res === spec ? m : `${pre}${q}${res}${q}`;
  });
  if (out !== src) { fs.writeFileSync(f, out); changed++; }
}
console.log('changed', changed);
