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
