// Right and wrong Java solutions of the 14 checked functions (static methods, spliced between the
// markers of `icg harness NAME --lang java` programs by tests/unit/cli/harness-java.test.ts). The
// same solutions as the Python ones of ./harness-solutions.ts; wrong: one usual mistake each, which
// a small case shows.
import type { FunctionName } from '../../../src/check/types.ts';

type Pair = { right: string; wrong: string };

const SOLVE = (singular: string) => `static double det(double[][] m) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

static double[] solve(double[][] A, double[] b) {
    double d = det(A);
    if (Math.abs(d) < 1e-12) return ${singular};
    double[] x = new double[3];
    for (int c = 0; c < 3; c++) {
        double[][] m = new double[3][3];
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) m[i][j] = j == c ? b[i] : A[i][j];
        x[c] = det(m) / d;
    }
    return x;
}`;

const BARY = (order: string) => `static double dot(double[] u, double[] v) {
    return u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
}

static double[] barycentric(double[] A, double[] B, double[] C, double[] T) {
    double[] e1 = new double[3], e2 = new double[3], r = new double[3];
    for (int i = 0; i < 3; i++) {
        e1[i] = B[i] - A[i];
        e2[i] = C[i] - A[i];
        r[i] = T[i] - A[i];
    }
    double a = dot(e1, e1), b = dot(e1, e2), c = dot(e2, e2), p = dot(r, e1), q = dot(r, e2);
    double det = a * c - b * b;
    double t2 = (c * p - b * q) / det, t3 = (a * q - b * p) / det;
    return ${order};
}`;

const LINE = (last: string) => `static void line(int x1, int y1, int x2, int y2) {
    int dx = Math.abs(x2 - x1), dy = Math.abs(y2 - y1);
    int sx = x2 >= x1 ? 1 : -1, sy = y2 >= y1 ? 1 : -1;
    if (dx >= dy) {
        int d = 2 * dy - dx, y = y1;
        for (int i = 0; i ${last} dx; i++) {
            setPixel(x1 + sx * i, y);
            if (d > 0) { y += sy; d -= 2 * dx; }
            d += 2 * dy;
        }
    } else {
        int d = 2 * dx - dy, x = x1;
        for (int i = 0; i ${last} dy; i++) {
            setPixel(x, y1 + sy * i);
            if (d > 0) { x += sx; d -= 2 * dy; }
            d += 2 * dx;
        }
    }
}`;

const EDGES = `static double[][] edges(double[][] points) {
    int n = points.length;
    double[][] out = new double[n][];
    for (int i = 0; i < n; i++) {
        double x0 = points[i][0], y0 = points[i][1];
        double x1 = points[(i + 1) % n][0], y1 = points[(i + 1) % n][1];
        out[i] = new double[] {y0 - y1, -x0 + x1, x0 * y1 - x1 * y0};
    }
    return out;
}

static double[][] clockwise(double[][] points) {
    double s = 0;
    int n = points.length;
    for (int i = 0; i < n; i++)
        s += points[i][0] * points[(i + 1) % n][1] - points[(i + 1) % n][0] * points[i][1];
    if (s <= 0) return points;
    double[][] r = new double[n][];
    for (int i = 0; i < n; i++) r[i] = points[n - 1 - i];
    return r;
}`;

const FILL = (start: string) => `${EDGES}

static void fillPolygon(int[][] ipoints) {
    double[][] points = new double[ipoints.length][];
    for (int i = 0; i < ipoints.length; i++) points[i] = new double[] {ipoints[i][0], ipoints[i][1]};
    double[][] p = clockwise(points), e = edges(p);
    int n = p.length;
    double xmin = Double.POSITIVE_INFINITY, xmax = Double.NEGATIVE_INFINITY;
    double ymin = Double.POSITIVE_INFINITY, ymax = Double.NEGATIVE_INFINITY;
    for (double[] q : p) {
        xmin = Math.min(xmin, q[0]); xmax = Math.max(xmax, q[0]);
        ymin = Math.min(ymin, q[1]); ymax = Math.max(ymax, q[1]);
    }
    for (int y = (int) ymin; y < ymax; y++) {
        double L = xmin, D = xmax;
        for (int i = 0; i < n; i++) {
            double a = e[i][0], b = e[i][1], c = e[i][2];
            if (a == 0) continue;
            double xi = (-b * y - c) / a;
            if (p[i][1] < p[(i + 1) % n][1]) L = Math.max(L, xi);
            else D = Math.min(D, xi);
        }
        for (int x = ${start}; x < D; x++) setPixel(x, y);
    }
}`;

const PLANES = (d: string) => `static double[][] planes(double[][] vertices, int[][] faces) {
    double[][] out = new double[faces.length][];
    for (int f = 0; f < faces.length; f++) {
        double[] v1 = vertices[faces[f][0]], v2 = vertices[faces[f][1]], v3 = vertices[faces[f][2]];
        double x1 = v1[0], y1 = v1[1], z1 = v1[2], x2 = v2[0], y2 = v2[1], z2 = v2[2];
        double x3 = v3[0], y3 = v3[1], z3 = v3[2];
        double A = (y2 - y1) * (z3 - z1) - (z2 - z1) * (y3 - y1);
        double B = -(x2 - x1) * (z3 - z1) + (z2 - z1) * (x3 - x1);
        double C = (x2 - x1) * (y3 - y1) - (y2 - y1) * (x3 - x1);
        out[f] = new double[] {A, B, C, ${d}};
    }
    return out;
}`;

const INSIDE_BODY = (test: string) => `${PLANES('-x1 * A - y1 * B - z1 * C')}

static boolean insideBody(double[][] vertices, int[][] faces, double[] point) {
    ${test}
}`;

const VIEW = (t5: string) => `static double[][] mul(double[][] a, double[][] b) {
    double[][] r = new double[4][4];
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            for (int k = 0; k < 4; k++) r[i][j] += a[i][k] * b[k][j];
    return r;
}

static double[][] viewMatrix(double[] eye, double[] gaze) {
    double[][] T1 = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {-eye[0], -eye[1], -eye[2], 1}};
    double x1 = gaze[0] - eye[0], y1 = gaze[1] - eye[1], z1 = gaze[2] - eye[2];
    double r1 = Math.sqrt(x1 * x1 + y1 * y1);
    double sa = r1 == 0 ? 0 : y1 / r1, ca = r1 == 0 ? 1 : x1 / r1;
    double[][] T2 = {{ca, -sa, 0, 0}, {sa, ca, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    double r2 = Math.sqrt(r1 * r1 + z1 * z1), sb = r1 / r2, cb = z1 / r2;
    double[][] T3 = {{cb, 0, sb, 0}, {0, 1, 0, 0}, {-sb, 0, cb, 0}, {0, 0, 0, 1}};
    double[][] T4 = {{0, -1, 0, 0}, {1, 0, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    double[][] T5 = {{${t5}, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    return mul(mul(mul(mul(T1, T2), T3), T4), T5);
}`;

const PROJECT = (answer: string) => `${VIEW('-1')}

static double[] project(double[] eye, double[] gaze, double[] point) {
    double[][] T = viewMatrix(eye, gaze);
    double H = Math.sqrt(Math.pow(eye[0] - gaze[0], 2) + Math.pow(eye[1] - gaze[1], 2) + Math.pow(eye[2] - gaze[2], 2));
    double[] p = {point[0], point[1], point[2], 1};
    double[] e = new double[3];
    for (int j = 0; j < 3; j++)
        for (int k = 0; k < 4; k++) e[j] += p[k] * T[k][j];
    if (!(e[2] > 0)) return null;
    return ${answer};
}`;

const BEZIER = (last: string) => `static double binomial(int n, int k) {
    double r = 1;
    for (int i = 1; i <= k; i++) r = r * (n - k + i) / i;
    return r;
}

static double[] bezier(double[][] points, double t) {
    int n = points.length - 1;
    double[] out = new double[3];
    for (int i = 0; i ${last} n; i++) {
        double b = binomial(n, i) * Math.pow(t, i) * Math.pow(1 - t, n - i);
        for (int j = 0; j < 3; j++) out[j] += points[i][j] * b;
    }
    return out;
}`;

const BACK = (test: string) => `static boolean backFacing(double[] a, double[] b, double[] c, double[] eye) {
    double[] u = new double[3], v = new double[3], w = new double[3];
    for (int i = 0; i < 3; i++) {
        u[i] = b[i] - a[i];
        v[i] = c[i] - a[i];
        w[i] = eye[i] - (a[i] + b[i] + c[i]) / 3;
    }
    double[] n = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    double cos = (n[0] * w[0] + n[1] * w[1] + n[2] * w[2])
        / Math.sqrt((n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) * (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]));
    return ${test};
}`;

const INTENSITY = (clamp: string) => `static double intensity(double[] N, double[] L, double Ia, double ka, double Ii, double kd) {
    double ln = N[0] * L[0] + N[1] * L[1] + N[2] * L[2];
    double I = Ia * ka + Ii * kd * (ln > 0 ? ln : 0);
    return ${clamp};
}`;

const ESCAPE = (start: string) => `static int escape(double cRe, double cIm, double z0Re, double z0Im, double eps, int m) {
    int k = ${start};
    double x = z0Re, y = z0Im, r;
    do {
        k = k + 1;
        double t = x * x - y * y + cRe;
        y = 2 * x * y + cIm;
        x = t;
        r = Math.sqrt(x * x + y * y);
    } while (r < eps && k < m);
    return k;
}`;

const INSIDE_POLYGON = (order: string) => `${EDGES}

static boolean insidePolygon(double[][] points, double x, double y) {
    for (double[] e : edges(${order}))
        if (e[0] * x + e[1] * y + e[2] > 0) return false;
    return true;
}`;

export const JAVA: Record<FunctionName, Pair> = {
  solve: { right: SOLVE('null'), wrong: SOLVE('new double[] {0, 0, 0}') },
  barycentric: { right: BARY('new double[] {1 - t2 - t3, t2, t3}'), wrong: BARY('new double[] {1 - t2 - t3, t3, t2}') },
  line: { right: LINE('<='), wrong: LINE('<') },
  edges: { right: EDGES, wrong: EDGES.replace('x0 * y1 - x1 * y0}', 'x1 * y0 - x0 * y1}') },
  insidePolygon: { right: INSIDE_POLYGON('clockwise(points)'), wrong: INSIDE_POLYGON('points') },
  fillPolygon: { right: FILL('(int) Math.ceil(L)'), wrong: FILL('(int) Math.ceil(L) + 1') },
  planes: { right: PLANES('-x1 * A - y1 * B - z1 * C'), wrong: PLANES('x1 * A + y1 * B + z1 * C') },
  insideBody: {
    right: INSIDE_BODY(`for (double[] R : planes(vertices, faces))
        if (R[0] * point[0] + R[1] * point[1] + R[2] * point[2] + R[3] > 0) return false;
    return true;`),
    wrong: INSIDE_BODY(`for (double[] R : planes(vertices, faces))
        if (R[0] * point[0] + R[1] * point[1] + R[2] * point[2] + R[3] < 0) return true;
    return false;`),
  },
  viewMatrix: { right: VIEW('-1'), wrong: VIEW('1') },
  project: { right: PROJECT('new double[] {e[0] * H / e[2], e[1] * H / e[2]}'), wrong: PROJECT('new double[] {e[0] / e[2], e[1] / e[2]}') },
  bezier: { right: BEZIER('<='), wrong: BEZIER('<') },
  backFacing: { right: BACK('!(cos > 0)'), wrong: BACK('cos > 0') },
  intensity: { right: INTENSITY('Math.min(255, I)'), wrong: INTENSITY('I') },
  escape: { right: ESCAPE('-1'), wrong: ESCAPE('0') },
};
