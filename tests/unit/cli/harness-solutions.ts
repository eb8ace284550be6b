// Right and wrong solutions of the 14 checked functions in Python and JavaScript, spliced between
// the markers of `icg harness` programs by the harness tests. Right: written another way than
// ours where the assignment allows it. Wrong: one usual mistake each, which a small case shows.
import type { FunctionName } from '../../../src/check/types.ts';

type Pair = { right: string; wrong: string };

const PY_CRAMER = `def solve(A, b):
    def det(m):
        return (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
                - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))
    d = det(A)
    if abs(d) < 1e-12:
        return None
    return [det([[b[i] if j == c else A[i][j] for j in range(3)] for i in range(3)]) / d for c in range(3)]
`;

const PY_LINE = (stepWhen: string) => `def line(x1, y1, x2, y2, setPixel):
    dx, dy = abs(x2 - x1), abs(y2 - y1)
    sx = 1 if x2 >= x1 else -1
    sy = 1 if y2 >= y1 else -1
    if dx >= dy:
        d, y = 2 * dy - dx, y1
        for i in range(dx + 1):
            setPixel(x1 + sx * i, y)
            if ${stepWhen}:
                y += sy
                d -= 2 * dx
            d += 2 * dy
    else:
        d, x = 2 * dx - dy, x1
        for i in range(dy + 1):
            setPixel(x, y1 + sy * i)
            if ${stepWhen}:
                x += sx
                d -= 2 * dy
            d += 2 * dx
`;

const PY_EDGES = `def edges(points):
    n = len(points)
    out = []
    for i in range(n):
        x0, y0 = points[i]
        x1, y1 = points[(i + 1) % n]
        out.append([y0 - y1, -x0 + x1, x0 * y1 - x1 * y0])
    return out


def clockwise(points):
    s = 0
    for i in range(len(points)):
        x0, y0 = points[i]
        x1, y1 = points[(i + 1) % len(points)]
        s += x0 * y1 - x1 * y0
    return list(reversed(points)) if s > 0 else points
`;

const PY_FILL = (start: string) => `${PY_EDGES}
import math


def fillPolygon(points, setPixel):
    p = clockwise(points)
    e = edges(p)
    n = len(p)
    xs = [q[0] for q in p]
    ys = [q[1] for q in p]
    for y in range(min(ys), max(ys)):
        L, D = min(xs), max(xs)
        for i in range(n):
            a, b, c = e[i]
            if a == 0:
                continue
            xi = (-b * y - c) / a
            if p[i][1] < p[(i + 1) % n][1]:
                L = max(L, xi)
            else:
                D = min(D, xi)
        x = ${start}
        while x < D:
            setPixel(x, y)
            x += 1
`;

const PY_PLANES = `def planes(vertices, faces):
    out = []
    for i, j, k in faces:
        x1, y1, z1 = vertices[i]
        x2, y2, z2 = vertices[j]
        x3, y3, z3 = vertices[k]
        A = (y2 - y1) * (z3 - z1) - (z2 - z1) * (y3 - y1)
        B = -(x2 - x1) * (z3 - z1) + (z2 - z1) * (x3 - x1)
        C = (x2 - x1) * (y3 - y1) - (y2 - y1) * (x3 - x1)
        out.append([A, B, C, -x1 * A - y1 * B - z1 * C])
    return out
`;

const PY_VIEW = (sinA: string, cosA: string) => `import math


def mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def viewMatrix(eye, gaze):
    T1 = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [-eye[0], -eye[1], -eye[2], 1]]
    x1, y1, z1 = gaze[0] - eye[0], gaze[1] - eye[1], gaze[2] - eye[2]
    r1 = math.sqrt(x1 * x1 + y1 * y1)
    sa = ${sinA} if r1 == 0 else y1 / r1
    ca = ${cosA} if r1 == 0 else x1 / r1
    T2 = [[ca, -sa, 0, 0], [sa, ca, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
    r2 = math.sqrt(r1 * r1 + z1 * z1)
    sb, cb = r1 / r2, z1 / r2
    T3 = [[cb, 0, sb, 0], [0, 1, 0, 0], [-sb, 0, cb, 0], [0, 0, 0, 1]]
    T4 = [[0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
    T5 = [[-1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
    return mul(mul(mul(mul(T1, T2), T3), T4), T5)
`;

const PY_PROJECT = (answer: string) => `${PY_VIEW('0', '1')}

def project(eye, gaze, point):
    T = viewMatrix(eye, gaze)
    H = math.sqrt(sum((eye[i] - gaze[i]) ** 2 for i in range(3)))
    p = [point[0], point[1], point[2], 1]
    e = [sum(p[k] * T[k][j] for k in range(4)) for j in range(3)]
    if not (e[2] > 0):
        return None
    return ${answer}
`;

const PY_BEZIER = (last: string) => `import math


def bezier(points, t):
    n = len(points) - 1
    out = [0.0, 0.0, 0.0]
    for i in range(${last}):
        b = math.comb(n, i) * t ** i * (1 - t) ** (n - i)
        for j in range(3):
            out[j] += points[i][j] * b
    return out
`;

const PY_BACK = (test: string) => `import math


def backFacing(a, b, c, eye):
    u = [b[i] - a[i] for i in range(3)]
    v = [c[i] - a[i] for i in range(3)]
    n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
    m = [(a[i] + b[i] + c[i]) / 3 for i in range(3)]
    w = [eye[i] - m[i] for i in range(3)]
    d = math.sqrt(sum(x * x for x in n) * sum(x * x for x in w))
    cos = sum(n[i] * w[i] for i in range(3)) / d if d else float("nan")
    return ${test}
`;

const PY_INTENSITY = (clamp: string) => `def intensity(N, L, Ia, ka, Ii, kd):
    ln = N[0] * L[0] + N[1] * L[1] + N[2] * L[2]
    I = Ia * ka + Ii * kd * (ln if ln > 0 else 0)
    return ${clamp}
`;

const PY_ESCAPE = (start: string) => `import math


def escape(cRe, cIm, z0Re, z0Im, eps, m):
    k, x, y = ${start}, z0Re, z0Im
    while True:
        k = k + 1
        x, y = x * x - y * y + cRe, 2 * x * y + cIm
        r = math.sqrt(x * x + y * y)
        if not (r < eps and k < m):
            return k
`;

export const PYTHON: Record<FunctionName, Pair> = {
  solve: { right: PY_CRAMER, wrong: PY_CRAMER.replace('return None', 'return [0, 0, 0]') },
  barycentric: {
    right: `def barycentric(A, B, C, T):
    e1 = [B[i] - A[i] for i in range(3)]
    e2 = [C[i] - A[i] for i in range(3)]
    r = [T[i] - A[i] for i in range(3)]
    dot = lambda u, v: u[0] * v[0] + u[1] * v[1] + u[2] * v[2]
    a, b, c, p, q = dot(e1, e1), dot(e1, e2), dot(e2, e2), dot(r, e1), dot(r, e2)
    det = a * c - b * b
    t2 = (c * p - b * q) / det
    t3 = (a * q - b * p) / det
    return [1 - t2 - t3, t2, t3]
`,
    wrong: `def barycentric(A, B, C, T):
    # t2 and t3 swapped
    e1 = [B[i] - A[i] for i in range(3)]
    e2 = [C[i] - A[i] for i in range(3)]
    r = [T[i] - A[i] for i in range(3)]
    dot = lambda u, v: u[0] * v[0] + u[1] * v[1] + u[2] * v[2]
    a, b, c, p, q = dot(e1, e1), dot(e1, e2), dot(e2, e2), dot(r, e1), dot(r, e2)
    det = a * c - b * b
    t2 = (c * p - b * q) / det
    t3 = (a * q - b * p) / det
    return [1 - t2 - t3, t3, t2]
`,
  },
  line: { right: PY_LINE('d > 0'), wrong: PY_LINE('d > 0').replace('for i in range(dx + 1)', 'for i in range(dx)') },
  edges: { right: PY_EDGES, wrong: PY_EDGES.replace('x0 * y1 - x1 * y0', 'x1 * y0 - x0 * y1') },
  insidePolygon: {
    right: `${PY_EDGES}

def insidePolygon(points, x, y):
    return all(a * x + b * y + c <= 0 for a, b, c in edges(clockwise(points)))
`,
    wrong: `${PY_EDGES}

def insidePolygon(points, x, y):
    return all(a * x + b * y + c <= 0 for a, b, c in edges(points))
`,
  },
  fillPolygon: { right: PY_FILL('math.ceil(L)'), wrong: PY_FILL('math.ceil(L) + 1') },
  planes: { right: PY_PLANES, wrong: PY_PLANES.replace('-x1 * A - y1 * B - z1 * C', 'x1 * A + y1 * B + z1 * C') },
  insideBody: {
    right: `${PY_PLANES}

def insideBody(vertices, faces, point):
    x, y, z = point
    return all(A * x + B * y + C * z + D <= 0 for A, B, C, D in planes(vertices, faces))
`,
    wrong: `${PY_PLANES}

def insideBody(vertices, faces, point):
    x, y, z = point
    return any(A * x + B * y + C * z + D < 0 for A, B, C, D in planes(vertices, faces))
`,
  },
  viewMatrix: { right: PY_VIEW('0', '1'), wrong: PY_VIEW('0', '1').replace('T5 = [[-1, 0', 'T5 = [[1, 0') },
  project: { right: PY_PROJECT('[e[0] * H / e[2], e[1] * H / e[2]]'), wrong: PY_PROJECT('[e[0] / e[2], e[1] / e[2]]') },
  bezier: { right: PY_BEZIER('n + 1'), wrong: PY_BEZIER('n') },
  backFacing: { right: PY_BACK('not (cos > 0)'), wrong: PY_BACK('cos > 0') },
  intensity: { right: PY_INTENSITY('min(255, I)'), wrong: PY_INTENSITY('I') },
  escape: { right: PY_ESCAPE('-1'), wrong: PY_ESCAPE('0') },
};

const JS_EDGES = `function edges(points) {
  return points.map(([x0, y0], i) => { const [x1, y1] = points[(i + 1) % points.length]; return [y0 - y1, -x0 + x1, x0 * y1 - x1 * y0]; });
}
function clockwise(points) {
  let s = 0;
  points.forEach(([x0, y0], i) => { const [x1, y1] = points[(i + 1) % points.length]; s += x0 * y1 - x1 * y0; });
  return s > 0 ? [...points].reverse() : points;
}`;
const JS_PLANES = `function planes(vertices, faces) {
  return faces.map(([i, j, k]) => {
    const [x1, y1, z1] = vertices[i], [x2, y2, z2] = vertices[j], [x3, y3, z3] = vertices[k];
    const A = (y2 - y1) * (z3 - z1) - (z2 - z1) * (y3 - y1);
    const B = -(x2 - x1) * (z3 - z1) + (z2 - z1) * (x3 - x1);
    const C = (x2 - x1) * (y3 - y1) - (y2 - y1) * (x3 - x1);
    return [A, B, C, -x1 * A - y1 * B - z1 * C];
  });
}`;
const JS_VIEW = `function mul(a, b) {
  return a.map((row) => [0, 1, 2, 3].map((j) => row.reduce((s, v, k) => s + v * b[k][j], 0)));
}
function viewMatrix(eye, gaze) {
  const T1 = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [-eye[0], -eye[1], -eye[2], 1]];
  const x1 = gaze[0] - eye[0], y1 = gaze[1] - eye[1], z1 = gaze[2] - eye[2];
  const r1 = Math.sqrt(x1 * x1 + y1 * y1);
  const sa = r1 === 0 ? 0 : y1 / r1, ca = r1 === 0 ? 1 : x1 / r1;
  const T2 = [[ca, -sa, 0, 0], [sa, ca, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]];
  const r2 = Math.sqrt(r1 * r1 + z1 * z1), sb = r1 / r2, cb = z1 / r2;
  const T3 = [[cb, 0, sb, 0], [0, 1, 0, 0], [-sb, 0, cb, 0], [0, 0, 0, 1]];
  const T4 = [[0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]];
  const T5 = [[-1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]];
  return mul(mul(mul(mul(T1, T2), T3), T4), T5);
}`;
const JS_PROJECT = (answer: string) => `${JS_VIEW}
function project(eye, gaze, point) {
  const T = viewMatrix(eye, gaze);
  const H = Math.hypot(eye[0] - gaze[0], eye[1] - gaze[1], eye[2] - gaze[2]);
  const p = [point[0], point[1], point[2], 1];
  const e = [0, 1, 2].map((j) => p.reduce((s, v, k) => s + v * T[k][j], 0));
  if (!(e[2] > 0)) return null;
  return ${answer};
}`;
const JS_LINE = (last: string) => `function line(x1, y1, x2, y2, setPixel) {
  const dx = Math.abs(x2 - x1), dy = Math.abs(y2 - y1), sx = x2 >= x1 ? 1 : -1, sy = y2 >= y1 ? 1 : -1;
  if (dx >= dy) { let d = 2 * dy - dx, y = y1; for (let i = 0; i ${last} dx; i++) { setPixel(x1 + sx * i, y); if (d > 0) { y += sy; d -= 2 * dx; } d += 2 * dy; } }
  else { let d = 2 * dx - dy, x = x1; for (let i = 0; i ${last} dy; i++) { setPixel(x, y1 + sy * i); if (d > 0) { x += sx; d -= 2 * dy; } d += 2 * dx; } }
}`;
const JS_FILL = (start: string) => `${JS_EDGES}
function fillPolygon(points, setPixel) {
  const p = clockwise(points), e = edges(p), n = p.length;
  const xs = p.map((q) => q[0]), ys = p.map((q) => q[1]);
  const ymax = Math.max(...ys);
  for (let y = Math.min(...ys); y < ymax; y++) {
    let L = Math.min(...xs), D = Math.max(...xs);
    for (let i = 0; i < n; i++) {
      const [a, b, c] = e[i];
      if (a === 0) continue;
      const xi = (-b * y - c) / a;
      if (p[i][1] < p[(i + 1) % n][1]) L = Math.max(L, xi); else D = Math.min(D, xi);
    }
    for (let x = ${start}; x < D; x++) setPixel(x, y);
  }
}`;
const JS_SOLVE = (singular: string) => `function solve(A, b) {
  const det = (m) => m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  const d = det(A);
  if (Math.abs(d) < 1e-12) return ${singular};
  return [0, 1, 2].map((c) => det(A.map((row, i) => row.map((v, j) => (j === c ? b[i] : v)))) / d);
}`;
const JS_BARY = (order: string) => `function barycentric(A, B, C, T) {
  const e1 = [0, 1, 2].map((i) => B[i] - A[i]), e2 = [0, 1, 2].map((i) => C[i] - A[i]), r = [0, 1, 2].map((i) => T[i] - A[i]);
  const dot = (u, v) => u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
  const a = dot(e1, e1), b = dot(e1, e2), c = dot(e2, e2), p = dot(r, e1), q = dot(r, e2);
  const det = a * c - b * b;
  const t2 = (c * p - b * q) / det, t3 = (a * q - b * p) / det;
  return ${order};
}`;
const JS_BEZIER = (last: string) => `function bezier(points, t) {
  const n = points.length - 1, out = [0, 0, 0];
  const C = (n, k) => { let r = 1; for (let i = 1; i <= k; i++) r = (r * (n - k + i)) / i; return r; };
  for (let i = 0; i ${last} n; i++) { const b = C(n, i) * t ** i * (1 - t) ** (n - i); for (let j = 0; j < 3; j++) out[j] += points[i][j] * b; }
  return out;
}`;
const JS_BACK = (test: string) => `function backFacing(a, b, c, eye) {
  const u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]], v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
  const n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
  const m = [0, 1, 2].map((i) => (a[i] + b[i] + c[i]) / 3), w = [0, 1, 2].map((i) => eye[i] - m[i]);
  const cos = (n[0] * w[0] + n[1] * w[1] + n[2] * w[2]) / Math.sqrt((n[0] ** 2 + n[1] ** 2 + n[2] ** 2) * (w[0] ** 2 + w[1] ** 2 + w[2] ** 2));
  return ${test};
}`;
const JS_INTENSITY = (clamp: string) => `function intensity(N, L, { Ia, ka, Ii, kd }) {
  const ln = N[0] * L[0] + N[1] * L[1] + N[2] * L[2];
  const I = Ia * ka + Ii * kd * (ln > 0 ? ln : 0);
  return ${clamp};
}`;
const JS_ESCAPE = (start: string) => `function escape(cRe, cIm, z0Re, z0Im, eps, m) {
  let k = ${start}, x = z0Re, y = z0Im, r;
  do { k = k + 1; const t = x * x - y * y + cRe; y = 2 * x * y + cIm; x = t; r = Math.sqrt(x * x + y * y); } while (r < eps && k < m);
  return k;
}`;

export const JAVASCRIPT: Record<FunctionName, Pair> = {
  solve: { right: JS_SOLVE('null'), wrong: JS_SOLVE('[0, 0, 0]') },
  barycentric: { right: JS_BARY('[1 - t2 - t3, t2, t3]'), wrong: JS_BARY('[1 - t2 - t3, t3, t2]') },
  line: { right: JS_LINE('<='), wrong: JS_LINE('<') },
  edges: { right: JS_EDGES, wrong: JS_EDGES.replace('x0 * y1 - x1 * y0]', 'x1 * y0 - x0 * y1]') },
  insidePolygon: {
    right: `${JS_EDGES}\nfunction insidePolygon(points, x, y) { return edges(clockwise(points)).every(([a, b, c]) => a * x + b * y + c <= 0); }`,
    wrong: `${JS_EDGES}\nfunction insidePolygon(points, x, y) { return edges(points).every(([a, b, c]) => a * x + b * y + c <= 0); }`,
  },
  fillPolygon: { right: JS_FILL('Math.ceil(L)'), wrong: JS_FILL('Math.ceil(L) + 1') },
  planes: { right: JS_PLANES, wrong: JS_PLANES.replace('-x1 * A - y1 * B - z1 * C', 'x1 * A + y1 * B + z1 * C') },
  insideBody: {
    right: `${JS_PLANES}\nfunction insideBody(v, f, [x, y, z]) { return planes(v, f).every(([A, B, C, D]) => A * x + B * y + C * z + D <= 0); }`,
    wrong: `${JS_PLANES}\nfunction insideBody(v, f, [x, y, z]) { return planes(v, f).some(([A, B, C, D]) => A * x + B * y + C * z + D < 0); }`,
  },
  viewMatrix: { right: JS_VIEW, wrong: JS_VIEW.replace('const T5 = [[-1, 0', 'const T5 = [[1, 0') },
  project: { right: JS_PROJECT('[(e[0] * H) / e[2], (e[1] * H) / e[2]]'), wrong: JS_PROJECT('[e[0] / e[2], e[1] / e[2]]') },
  bezier: { right: JS_BEZIER('<='), wrong: JS_BEZIER('<') },
  backFacing: { right: JS_BACK('!(cos > 0)'), wrong: JS_BACK('cos > 0') },
  intensity: { right: JS_INTENSITY('Math.min(255, I)'), wrong: JS_INTENSITY('I') },
  escape: { right: JS_ESCAPE('-1'), wrong: JS_ESCAPE('0') },
};
