// Right and wrong C++17 solutions of the 14 checked functions, spliced between the markers of
// `icg harness NAME --lang cpp` programs by tests/unit/cli/harness-cpp.test.ts. Right: written from
// the assignment's formulas (the same ways as the Python and JavaScript ones in ./harness-solutions.ts).
// Wrong: one usual mistake each, which a small case shows.
import type { FunctionName } from '../../../src/check/types.ts';

type Pair = { right: string; wrong: string };

const CRAMER = (singular: string) => `double det3(const std::array<std::array<double, 3>, 3>& m) {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}
std::optional<std::array<double, 3>> solve(const std::array<std::array<double, 3>, 3>& A, const std::array<double, 3>& b) {
  double d = det3(A);
  if (std::fabs(d) < 1e-12) return ${singular};
  std::array<double, 3> x;
  for (int c = 0; c < 3; c++) {
    auto m = A;
    for (int i = 0; i < 3; i++) m[i][c] = b[i];
    x[c] = det3(m) / d;
  }
  return x;
}
`;

const BARY = (order: string) => `std::array<double, 3> barycentric(const Vec3& A, const Vec3& B, const Vec3& C, const Vec3& T) {
  Vec3 e1, e2, r;
  for (int i = 0; i < 3; i++) {
    e1[i] = B[i] - A[i];
    e2[i] = C[i] - A[i];
    r[i] = T[i] - A[i];
  }
  auto dot = [](const Vec3& u, const Vec3& v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; };
  double a = dot(e1, e1), b = dot(e1, e2), c = dot(e2, e2), p = dot(r, e1), q = dot(r, e2);
  double det = a * c - b * b;
  double t2 = (c * p - b * q) / det, t3 = (a * q - b * p) / det;
  return ${order};
}
`;

const LINE = (last: string) => `void line(int x1, int y1, int x2, int y2) {
  int dx = std::abs(x2 - x1), dy = std::abs(y2 - y1), sx = x2 >= x1 ? 1 : -1, sy = y2 >= y1 ? 1 : -1;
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
}
`;

const EDGES = `template <class P>
std::vector<std::array<double, 3>> edgesOf(const std::vector<P>& points) {
  std::vector<std::array<double, 3>> out;
  std::size_t n = points.size();
  for (std::size_t i = 0; i < n; i++) {
    double x0 = points[i][0], y0 = points[i][1], x1 = points[(i + 1) % n][0], y1 = points[(i + 1) % n][1];
    out.push_back({y0 - y1, -x0 + x1, x0 * y1 - x1 * y0});
  }
  return out;
}
std::vector<std::array<double, 3>> edges(const std::vector<std::array<double, 2>>& points) { return edgesOf(points); }
template <class P>
std::vector<P> clockwise(std::vector<P> points) {
  double s = 0;
  for (std::size_t i = 0; i < points.size(); i++) {
    const P& p = points[i];
    const P& q = points[(i + 1) % points.size()];
    s += double(p[0]) * q[1] - double(q[0]) * p[1];
  }
  if (s > 0) std::reverse(points.begin(), points.end());
  return points;
}
`;

const INSIDE = (order: string) => `${EDGES}
bool insidePolygon(const std::vector<std::array<double, 2>>& points, double x, double y) {
  for (const auto& e : edges(${order}))
    if (e[0] * x + e[1] * y + e[2] > 0) return false;
  return true;
}
`;

const FILL = (start: string) => `${EDGES}
void fillPolygon(const std::vector<std::array<int, 2>>& points) {
  auto p = clockwise(points);
  auto e = edgesOf(p);
  std::size_t n = p.size();
  int xmin = p[0][0], xmax = p[0][0], ymin = p[0][1], ymax = p[0][1];
  for (const auto& q : p) {
    xmin = std::min(xmin, q[0]); xmax = std::max(xmax, q[0]);
    ymin = std::min(ymin, q[1]); ymax = std::max(ymax, q[1]);
  }
  for (int y = ymin; y < ymax; y++) {
    double L = xmin, D = xmax;
    for (std::size_t i = 0; i < n; i++) {
      double a = e[i][0], b = e[i][1], c = e[i][2];
      if (a == 0) continue;
      double xi = (-b * y - c) / a;
      if (p[i][1] < p[(i + 1) % n][1]) L = std::max(L, xi);
      else D = std::min(D, xi);
    }
    for (int x = ${start}; x < D; x++) setPixel(x, y);
  }
}
`;

const PLANES = (
  d: string,
) => `std::vector<std::array<double, 4>> planes(const std::vector<Vec3>& vertices, const std::vector<std::array<int, 3>>& faces) {
  std::vector<std::array<double, 4>> out;
  for (const auto& f : faces) {
    const Vec3 &p1 = vertices.at(f[0]), &p2 = vertices.at(f[1]), &p3 = vertices.at(f[2]);
    double x1 = p1[0], y1 = p1[1], z1 = p1[2], x2 = p2[0], y2 = p2[1], z2 = p2[2], x3 = p3[0], y3 = p3[1], z3 = p3[2];
    double A = (y2 - y1) * (z3 - z1) - (z2 - z1) * (y3 - y1);
    double B = -(x2 - x1) * (z3 - z1) + (z2 - z1) * (x3 - x1);
    double C = (x2 - x1) * (y3 - y1) - (y2 - y1) * (x3 - x1);
    out.push_back({A, B, C, ${d}});
  }
  return out;
}
`;

const BODY = (test: string) => `${PLANES('-x1 * A - y1 * B - z1 * C')}
bool insideBody(const std::vector<Vec3>& vertices, const std::vector<std::array<int, 3>>& faces, const Vec3& point) {
  ${test}
}
`;

const VIEW = (t5: string) => `using M4 = std::array<std::array<double, 4>, 4>;
M4 mul(const M4& a, const M4& b) {
  M4 c{};
  for (int i = 0; i < 4; i++)
    for (int j = 0; j < 4; j++)
      for (int k = 0; k < 4; k++) c[i][j] += a[i][k] * b[k][j];
  return c;
}
std::array<std::array<double, 4>, 4> viewMatrix(const Vec3& eye, const Vec3& gaze) {
  M4 T1 = {{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {-eye[0], -eye[1], -eye[2], 1}}};
  double x1 = gaze[0] - eye[0], y1 = gaze[1] - eye[1], z1 = gaze[2] - eye[2];
  double r1 = std::sqrt(x1 * x1 + y1 * y1);
  double sa = r1 == 0 ? 0 : y1 / r1, ca = r1 == 0 ? 1 : x1 / r1;
  M4 T2 = {{{ca, -sa, 0, 0}, {sa, ca, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}};
  double r2 = std::sqrt(r1 * r1 + z1 * z1), sb = r1 / r2, cb = z1 / r2;
  M4 T3 = {{{cb, 0, sb, 0}, {0, 1, 0, 0}, {-sb, 0, cb, 0}, {0, 0, 0, 1}}};
  M4 T4 = {{{0, -1, 0, 0}, {1, 0, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}};
  M4 T5 = {{{${t5}, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}};
  return mul(mul(mul(mul(T1, T2), T3), T4), T5);
}
`;

const PROJECT = (answer: string) => `${VIEW('-1')}
std::optional<std::array<double, 2>> project(const Vec3& eye, const Vec3& gaze, const Vec3& point) {
  M4 T = viewMatrix(eye, gaze);
  double H = std::sqrt(std::pow(eye[0] - gaze[0], 2) + std::pow(eye[1] - gaze[1], 2) + std::pow(eye[2] - gaze[2], 2));
  std::array<double, 4> p = {point[0], point[1], point[2], 1};
  double e[3] = {0, 0, 0};
  for (int j = 0; j < 3; j++)
    for (int k = 0; k < 4; k++) e[j] += p[k] * T[k][j];
  if (!(e[2] > 0)) return std::nullopt;
  return std::array<double, 2>${answer};
}
`;

const BEZIER = (last: string) => `Vec3 bezier(const std::vector<Vec3>& points, double t) {
  int n = int(points.size()) - 1;
  Vec3 out = {0, 0, 0};
  for (int i = 0; i ${last} n; i++) {
    double c = 1;
    for (int j = 1; j <= i; j++) c = c * (n - i + j) / j;
    double b = c * std::pow(t, i) * std::pow(1 - t, n - i);
    for (int j = 0; j < 3; j++) out[j] += points[i][j] * b;
  }
  return out;
}
`;

const BACK = (test: string) => `bool backFacing(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& eye) {
  Vec3 u, v, w;
  for (int i = 0; i < 3; i++) {
    u[i] = b[i] - a[i];
    v[i] = c[i] - a[i];
    w[i] = eye[i] - (a[i] + b[i] + c[i]) / 3;
  }
  Vec3 n = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  double cos = (n[0] * w[0] + n[1] * w[1] + n[2] * w[2]) /
               std::sqrt((n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) * (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]));
  return ${test};
}
`;

const INTENSITY = (clamp: string) => `double intensity(const Vec3& N, const Vec3& L, double Ia, double ka, double Ii, double kd) {
  double ln = N[0] * L[0] + N[1] * L[1] + N[2] * L[2];
  double I = Ia * ka + Ii * kd * (ln > 0 ? ln : 0);
  return ${clamp};
}
`;

const ESCAPE = (start: string) => `int escape(double cRe, double cIm, double z0Re, double z0Im, double eps, int m) {
  int k = ${start};
  double x = z0Re, y = z0Im, r;
  do {
    k = k + 1;
    double t = x * x - y * y + cRe;
    y = 2 * x * y + cIm;
    x = t;
    r = std::sqrt(x * x + y * y);
  } while (r < eps && k < m);
  return k;
}
`;

export const CPP: Record<FunctionName, Pair> = {
  solve: { right: CRAMER('std::nullopt'), wrong: CRAMER('std::array<double, 3>{0, 0, 0}') },
  barycentric: { right: BARY('{1 - t2 - t3, t2, t3}'), wrong: BARY('{1 - t2 - t3, t3, t2}') },
  line: { right: LINE('<='), wrong: LINE('<') },
  edges: { right: EDGES, wrong: EDGES.replace('x0 * y1 - x1 * y0}', 'x1 * y0 - x0 * y1}') },
  insidePolygon: { right: INSIDE('clockwise(points)'), wrong: INSIDE('points') },
  fillPolygon: { right: FILL('int(std::ceil(L))'), wrong: FILL('int(std::ceil(L)) + 1') },
  planes: { right: PLANES('-x1 * A - y1 * B - z1 * C'), wrong: PLANES('x1 * A + y1 * B + z1 * C') },
  insideBody: {
    right: BODY(`for (const auto& R : planes(vertices, faces))
    if (R[0] * point[0] + R[1] * point[1] + R[2] * point[2] + R[3] > 0) return false;
  return true;`),
    wrong: BODY(`for (const auto& R : planes(vertices, faces))
    if (R[0] * point[0] + R[1] * point[1] + R[2] * point[2] + R[3] < 0) return true;
  return false;`),
  },
  viewMatrix: { right: VIEW('-1'), wrong: VIEW('1') },
  project: { right: PROJECT('{e[0] * H / e[2], e[1] * H / e[2]}'), wrong: PROJECT('{e[0] / e[2], e[1] / e[2]}') },
  bezier: { right: BEZIER('<='), wrong: BEZIER('<') },
  backFacing: { right: BACK('!(cos > 0)'), wrong: BACK('cos > 0') },
  intensity: { right: INTENSITY('std::min(255.0, I)'), wrong: INTENSITY('I') },
  escape: { right: ESCAPE('-1'), wrong: ESCAPE('0') },
};
