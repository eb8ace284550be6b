// Python on the Your code panel: the starters, the runtime made a classic script, and the
// sandbox's Python runner (the one the worker runs) in Node's Pyodide, answering as JavaScript would.
import { describe, it, expect, beforeAll } from 'vitest';
import { readFileSync } from 'node:fs';
import { loadPyodide, type PyodideInterface } from 'pyodide';
import { SPECS } from '../../../src/check/index.ts';
import { keptName, starterOf } from '../../../src/app/your-code/language.ts';
import { classicRuntime } from '../../../src/app/your-code/python-bundle.ts';
import { RUNNER } from '../../../src/app/your-code/python-glue.ts';

describe('Python starters', () => {
  it('has one for each of the 14 functions: the harness part between the markers', () => {
    expect(SPECS).toHaveLength(14);
    for (const spec of SPECS) {
      const s = starterOf(spec, 'python');
      expect(s, spec.name).toMatch(new RegExp(`^def ${spec.name}\\(`, 'm'));
      expect(s).not.toContain('YOUR CODE');
      expect(starterOf(spec, 'js')).toBe(spec.starter);
    }
    expect(
      starterOf(
        SPECS.find((s) => s.name === 'line')!,
        'python',
      ),
    ).toContain('def line(x1, y1, x2, y2, setPixel):');
  });
  it('keeps Python code beside the JavaScript', () => {
    expect(keptName('line', 'python')).toBe('line.py');
    expect(keptName('line', 'js')).toBe('line');
  });
});

describe('the runtime as a classic script', () => {
  it('has no export and no import.meta left', () => {
    const asm = classicRuntime(readFileSync('node_modules/pyodide/pyodide.asm.mjs', 'utf8'));
    expect(asm).not.toMatch(/import\.meta/);
    expect(asm).not.toMatch(/export default/);
    expect(() => new Function(asm)).not.toThrow();
  });
});

describe('the Python runner', () => {
  let py: PyodideInterface;
  const load = (code: string, name: string) => JSON.parse(py.globals.get('_icg_load')(code, name) as string);
  const call = (style: string, args: unknown[], kinds: string[], limit = 1000) =>
    JSON.parse(py.globals.get('_icg_call')(style, JSON.stringify(args), limit, JSON.stringify(kinds)) as string);
  beforeAll(async () => {
    py = await loadPyodide();
    py.runPython(RUNNER);
  }, 120_000);

  it('answers as a JavaScript function would: lists, tuples, None, bools, NaN', () => {
    expect(load('def solve(A, b):\n    return (1, 2.5, -3)\n', 'solve')).toEqual({ ok: true });
    expect(
      call(
        'value',
        [
          [
            [1, 0, 0],
            [0, 1, 0],
            [0, 0, 1],
          ],
          [1, 2, 3],
        ],
        ['mat3', 'vec3'],
      ),
    ).toEqual({ kind: 'value', value: [1, 2.5, -3] });
    load('def project(eye, gaze, point):\n    return None\n', 'project');
    expect(
      call(
        'value',
        [
          [0, 0, 0],
          [1, 1, 1],
          [2, 2, 2],
        ],
        ['vec3', 'vec3', 'vec3'],
      ),
    ).toEqual({ kind: 'value', value: null });
    load('def backFacing(a, b, c, eye):\n    return True\n', 'backFacing');
    expect(
      call(
        'value',
        [
          [0, 0, 0],
          [1, 0, 0],
          [0, 1, 0],
          [0, 0, 1],
        ],
        ['vec3', 'vec3', 'vec3', 'vec3'],
      ),
    ).toEqual({ kind: 'value', value: true });
    load('def intensity(N, L, Ia, ka, Ii, kd):\n    return float("nan")\n', 'intensity');
    expect(call('value', [[0, 0, 1], [0, 0, 1], 1, 1, 1, 1], ['vec3', 'vec3', 'double', 'double', 'double', 'double'])).toEqual({
      kind: 'value',
      value: { nonFinite: 'NaN' },
    });
  });
  it('gives int parameters as int and the others as float', () => {
    load('def line(x1, y1, x2, y2, setPixel):\n    setPixel(type(x1).__name__, 0)\n', 'line');
    expect(call('pixels', [1, 2, 3, 4], ['int', 'int', 'int', 'int'])).toEqual({ kind: 'pixels', pixels: [['int', 0]] });
    load('def insidePolygon(points, x, y):\n    return type(x).__name__ + type(points[0][0]).__name__\n', 'insidePolygon');
    expect(call('value', [[[0, 0]], 1, 2], ['points2', 'double', 'double'])).toEqual({ kind: 'value', value: 'floatfloat' });
  });
  it('stops at the setPixel cap, names an error and its line, and a syntax error', () => {
    load('def line(x1, y1, x2, y2, setPixel):\n    while True:\n        setPixel(x1, y1)\n', 'line');
    expect(call('pixels', [0, 0, 1, 1], ['int', 'int', 'int', 'int'], 50)).toEqual({ kind: 'output', limit: 50 });
    load('def line(x1, y1, x2, y2, setPixel):\n    setPixel(0, 0)\n    return 1 / 0\n', 'line');
    expect(call('pixels', [0, 0, 1, 1], ['int', 'int', 'int', 'int'])).toEqual({
      kind: 'error',
      message: 'ZeroDivisionError: division by zero',
      line: 3,
    });
    expect(load('def line(x1, y1, x2, y2, setPixel)\n    pass\n', 'line')).toMatchObject({
      ok: false,
      message: expect.stringMatching(/^SyntaxError/),
      line: 1,
    });
    expect(load('x = 1\n', 'line')).toEqual({ ok: false, message: 'the code defines no function named line', line: null });
  });
});
