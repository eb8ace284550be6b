// The Python 3 harness (standard library only): `python3 NAME.py` speaks the line protocol of
// ./protocol.ts with the student's function between the markers.
import type { CheckSpec, FunctionName } from '../types.ts';
import { BEGINS, ENDS, headLines, starterComment, type HarnessGenerator } from './common.ts';
import type { FunctionProtocol, ParamKind } from './protocol.ts';

/** The starter's body: does nothing useful yet, but returns the right shape. */
const STUBS: Record<FunctionName, string> = {
  solve: 'return [0, 0, 0]',
  barycentric: 'return [0, 0, 0]',
  line: 'setPixel(x1, y1)',
  edges: 'return []',
  insidePolygon: 'return False',
  fillPolygon: 'pass',
  planes: 'return []',
  insideBody: 'return False',
  viewMatrix: 'return [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]',
  project: 'return [0, 0]',
  bezier: 'return points[0]',
  backFacing: 'return False',
  intensity: 'return 0',
  escape: 'return 0',
};

/** How the harness reads one parameter from the token iterator `t`. */
const READ: Record<ParamKind, string> = {
  int: '_int(t)',
  double: '_num(t)',
  vec2: '_vec(t, 2, _num)',
  vec3: '_vec(t, 3, _num)',
  mat3: '[_vec(t, 3, _num) for _ in range(3)]',
  points2: '_list(t, 2, _num)',
  ipoints2: '_list(t, 2, _int)',
  points3: '_list(t, 3, _num)',
  faces: '_list(t, 3, _int)',
};

/** The starter's comment in Python's words. */
const pythonic = (line: string) =>
  line
    .replace(/\bnull\b/g, 'None')
    .replace(/\btrue\b/g, 'True')
    .replace(/\bfalse\b/g, 'False')
    .replace(/points\.length/g, 'len(points)');

function generate(spec: CheckSpec, proto: FunctionProtocol): string {
  const name = spec.name;
  const pixels = proto.answer === 'pixels';
  const params = proto.params.map((q) => q.name);
  const signature = `def ${name}(${[...params, ...(pixels ? ['setPixel'] : [])].join(', ')}):`;
  const comment = starterComment(spec).map((l) => `# ${pythonic(l)}`.trimEnd());
  const call = pixels ? `${name}(*args, _set_pixel)\n    return ""` : `return _answer(${JSON.stringify(proto.answer)}, ${name}(*args))`;
  return `${headLines(python, name)
    .map((l) => `# ${l}`)
    .join('\n')}
#
# icg check ${name} --exec "${python.run(name)}" holds ${name} against ours (see "icg harness --help").
# Write ${name} between the two marker lines; everything else is the harness. What you print
# goes to stderr: standard output carries the answers.
import sys
import traceback

# ---- ${BEGINS} ----
${comment.join('\n')}
${signature}
    ${STUBS[name]}
# ---- ${ENDS} ----


def _num(t):
    return float(next(t))


def _int(t):
    return int(next(t))


def _vec(t, n, read):
    return [read(t) for _ in range(n)]


def _list(t, n, read):
    return [_vec(t, n, read) for _ in range(int(next(t)))]


def _read(t):
    return (${proto.params.map((q) => READ[q.kind]).join(', ')},)


def _fmt(v):
    if v is None:
        return "null"
    if v is True or v is False:
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        return repr(v)
    try:
        return repr(float(v))
    except (TypeError, ValueError):
        raise TypeError("returned %s %.60r where a number was due" % (type(v).__name__, v)) from None


def _fmt_line(v):
    if v is None or isinstance(v, (bool, int, float)):
        return _fmt(v)
    return " ".join(_fmt(x) for x in v)


def _answer(kind, v):
    if kind == "rows" and v is not None:
        return "".join(_fmt_line(row) + "\\n" for row in v)
    return (_fmt_line(v) if kind == "vec" else _fmt(v)) + "\\n"


def _set_pixel(x, y):
    _out.write(_fmt(x) + " " + _fmt(y) + "\\n")


def _call(args):
    ${call}


def _where(e):
    frames = [f for f in traceback.extract_tb(e.__traceback__) if f.filename == __file__]
    return " (line %d)" % frames[-1].lineno if frames else ""


def _main():
    _out.write("ready\\n")
    _out.flush()
    for line in sys.stdin:
        t = iter(line.split())
        try:
            if next(t, None) != ${JSON.stringify(name)}:
                raise ValueError("this program checks ${name}, not %r" % line[:40])
            text = _call(_read(t))
        except Exception as e:
            message = ("%s: %s" % (type(e).__name__, e)).replace("\\n", " ").replace("\\r", " ")
            _out.write("error " + message + _where(e) + "\\n")
        else:
            _out.write(text)
        _out.write("end\\n")
        _out.flush()


_out = sys.stdout
sys.stdout = sys.stderr
_main()
`;
}

export const python: HarnessGenerator = {
  lang: 'python',
  file: (name) => `${name}.py`,
  build: () => null,
  run: (name) => `python3 ${name}.py`,
  generate,
};
