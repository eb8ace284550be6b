// The JavaScript harness (Node, no packages): `node NAME.js` speaks the line protocol of
// ./protocol.ts with the page's starter, as is, between the markers. It runs as a CommonJS script
// or an ES module alike (it uses only the global `process`).
import type { CheckSpec } from '../types.ts';
import { BEGINS, ENDS, headLines, type HarnessGenerator } from './common.ts';
import type { FunctionProtocol, ParamKind } from './protocol.ts';
import { OUTPUT_LIMIT } from '../sandbox-program.ts';

/** How the harness reads one parameter from the token reader `t`. */
const READ: Record<ParamKind, string> = {
  int: 't.int()',
  double: 't.num()',
  vec2: 't.vec(2, t.num)',
  vec3: 't.vec(3, t.num)',
  mat3: '[t.vec(3, t.num), t.vec(3, t.num), t.vec(3, t.num)]',
  points2: 't.list(2, t.num)',
  ipoints2: 't.list(2, t.int)',
  points3: 't.list(3, t.num)',
  faces: 't.list(3, t.int)',
};

function generate(spec: CheckSpec, proto: FunctionProtocol): string {
  const name = spec.name;
  const pixels = proto.answer === 'pixels';
  const read = `[${proto.params.map((q) => READ[q.kind]).join(', ')}]`;
  // the page's signature: intensity gets its material as one object
  const args = name === 'intensity' ? '(a) => [a[0], a[1], { Ia: a[2], ka: a[3], Ii: a[4], kd: a[5] }]' : '(a) => a';
  return `${headLines(js, name)
    .map((l) => `// ${l}`)
    .join('\n')}
//
// icg check ${name} --exec "${js.run(name)}" holds ${name} against ours (see "icg harness --help").
// Write ${name} between the two marker lines; everything else is the harness. What you print with
// console.log goes to stderr: standard output carries the answers.

// ---- ${BEGINS} ----
${spec.starter.trimEnd()}
// ---- ${ENDS} ----

// The harness, in a block of its own: its names do not meet yours.
{
${HELPERS}function handle(text) {
  const tokens = text.trim().split(/\\s+/);
  calls = 0;
  try {
    if (tokens[0] !== ${JSON.stringify(name)}) throw new Error(\`this program checks ${name}, not \${text.slice(0, 40)}\`);
    const t = reader(tokens.slice(1));
    const a = (${args})(${read});
    ${pixels ? `${name}(...a, setPixel);\n    flush();` : `out.write(answer(${JSON.stringify(proto.answer)}, ${name}(...a)));`}
  } catch (e) {
    chunk = [];
    if (e === OVER) return void out.write('overflow\\nend\\n');
    const message = (e instanceof Error ? \`\${e.name}: \${e.message}\` : \`\${String(e)}\`).replace(/[\\r\\n]+/g, ' ');
    out.write(\`error \${message}\${where(e)}\\n\`);
  }
  out.write('end\\n');
}
${LOOP}}
`;
}

/** The harness's helpers: the synchronous writer, the answer's format, setPixel with its cap, the token reader, the student's line of an error. */
const HELPERS = `// Written synchronously (waiting out a full pipe): an endless setPixel loop never gives the event
// loop back, so writes queued for it would never leave.
const fs = process.getBuiltinModule ? process.getBuiltinModule('node:fs') : require('node:fs');
const out = {
  write(text) {
    const b = Buffer.from(text);
    for (let at = 0; at < b.length; ) {
      try {
        at += fs.writeSync(1, b, at);
      } catch (e) {
        if (e.code !== 'EAGAIN') throw e;
      }
    }
  },
};
console.log = console.info = console.debug = console.error;
const fmt = (v) => {
  if (v === null || v === undefined) return 'null';
  if (typeof v === 'boolean') return String(v);
  if (typeof v === 'number') return Number.isNaN(v) ? 'nan' : Number.isFinite(v) ? String(v) : v > 0 ? 'inf' : '-inf';
  throw new TypeError(\`returned \${typeof v} \${String(JSON.stringify(v)).slice(0, 60)} where a number was due\`);
};
const fmtLine = (v) => (v !== null && typeof v === 'object' ? Array.from(v, fmt).join(' ') : fmt(v));
const answer = (kind, v) =>
  kind === 'rows' && v !== null && typeof v === 'object' ? Array.from(v, (r) => fmtLine(r) + '\\n').join('') : (kind === 'vec' ? fmtLine(v) : fmt(v)) + '\\n';
// The cap of the sandbox: past it the harness stops the function and says \`overflow\`.
const OVER = {};
let chunk = [];
let calls = 0;
const setPixel = (x, y) => {
  if (++calls > ${OUTPUT_LIMIT}) throw OVER;
  chunk.push(fmt(x) + ' ' + fmt(y) + '\\n');
  if (chunk.length >= 4096) flush();
};
const flush = () => {
  if (chunk.length) out.write(chunk.join(''));
  chunk = [];
};
function reader(tokens) {
  let i = 0;
  const next = () => {
    if (i >= tokens.length) throw new Error('the case line ended too soon');
    return tokens[i++];
  };
  const t = {
    num: () => Number(next()),
    int: () => parseInt(next(), 10),
    vec: (n, read) => Array.from({ length: n }, () => read()),
    list: (n, read) => Array.from({ length: t.int() }, () => t.vec(n, read)),
  };
  return t;
}
const where = (e) => {
  const m = e && typeof e.stack === 'string' ? /:(\\d+):\\d+\\)?$/m.exec(e.stack.split('\\n').slice(1).join('\\n')) : null;
  return m ? \` (line \${m[1]})\` : '';
};
`;

/** The program's loop: ready, then one answer per case line read. */
const LOOP = `let rest = '';
out.write('ready\\n');
process.stdin.setEncoding('utf8');
process.stdin.on('data', (text) => {
  const lines = (rest + text).split('\\n');
  rest = lines.pop();
  for (const l of lines) handle(l);
});
process.stdin.on('end', () => process.exit(0));
`;

export const js: HarnessGenerator = {
  lang: 'js',
  file: (name) => `${name}.js`,
  build: () => null,
  run: (name) => `node ${name}.js`,
  generate,
};
